using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A world with the defs of its colliders kept beside their handles, so the penetration of any body into any collider
/// can be measured from public poses by <see cref="Gauge"/>.
/// </summary>
internal sealed class Scene
{
    private readonly List<(ColliderId Id, ColliderDef Def)> _colliders = new();

    public Scene(WorldDef def) => World = new CartoonWorld(def);

    public Scene()
        : this(new WorldDef())
    {
    }

    public CartoonWorld World { get; }

    public IReadOnlyList<(ColliderId Id, ColliderDef Def)> Colliders => _colliders;

    public ColliderId Add(ColliderDef def)
    {
        ColliderId id = World.AddCollider(def);
        _colliders.Add((id, def));
        return id;
    }

    public BodyId Body(BodyDef def) => World.CreateBody(def);

    /// <summary>The collider's current pose (the only place that reads a collider's pose, so an older core can be adapted here).</summary>
    public ColliderPose PoseOf(ColliderId id) => World.GetColliderPose(id);

    /// <summary>Signed distance from <paramref name="body"/> to collider <paramref name="index"/> (in add order).</summary>
    public double Gap(BodyId body, int index)
    {
        (ColliderId id, ColliderDef def) = _colliders[index];
        return Gauge.Gap(World.GetPose(body), World.GetShape(body), def, PoseOf(id));
    }

    /// <summary>The smallest signed distance from <paramref name="body"/> to any collider, and which one.</summary>
    public double MinGap(BodyId body, out int which)
    {
        double min = double.PositiveInfinity;
        which = -1;
        for (int k = 0; k < _colliders.Count; k++)
        {
            double gap = Gap(body, k);
            if (gap < min)
            {
                min = gap;
                which = k;
            }
        }

        return min;
    }

    public double MinGap(BodyId body) => MinGap(body, out _);

    /// <summary>Steps <paramref name="steps"/> times and returns the smallest gap of <paramref name="body"/> seen after any step.</summary>
    public double StepAndWatch(BodyId body, float dt, int steps, Action<int>? afterStep = null)
    {
        double min = double.PositiveInfinity;
        for (int k = 0; k < steps; k++)
        {
            World.Step(dt);
            min = Math.Min(min, MinGap(body));
            afterStep?.Invoke(k);
        }

        return min;
    }

    /// <summary>A closed box of four walls, a floor and a ceiling (half-spaces facing inwards) around the origin.</summary>
    public void AddClosedBox(Vector3 halfSize)
    {
        Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -halfSize.Y, 0f)));
        Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, halfSize.Y, 0f)));
        Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-halfSize.X, 0f, 0f)));
        Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(halfSize.X, 0f, 0f)));
        Add(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -halfSize.Z)));
        Add(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, halfSize.Z)));
    }

    /// <summary>Counts this step's events of <paramref name="kind"/> for <paramref name="body"/>.</summary>
    public int Count(BodyId body, CartoonEventKind kind)
    {
        int n = 0;
        foreach (CartoonEvent e in World.Events)
        {
            if (e.Body == body && e.Kind == kind)
            {
                n++;
            }
        }

        return n;
    }
}
