using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Rendering;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Drawing;

/// <summary>
/// Draws one running scene, shifted by <see cref="Offset"/> (so several scenes can stand side by side): bodies with
/// the core's <see cref="BodyPose.Matrix"/> on meshes made from their <c>ShapeDef</c>, boxes and hulls as outlined
/// solids, and half-spaces as ground slabs sized by <see cref="LayoutHalfSpaces"/>.
/// </summary>
public sealed class SceneView
{
    private readonly MeshCache _meshes;
    private readonly List<BodyId> _bodies;
    private readonly Dictionary<BodyId, int> _colourIndex = new();
    private readonly List<Solid> _solids = new();
    private readonly List<Slab> _slabs = new();

    /// <summary>Creates a view of <paramref name="instance"/>.</summary>
    public SceneView(MeshCache meshes, SceneInstance instance, Vector3 offset = default)
    {
        ArgumentNullException.ThrowIfNull(meshes);
        ArgumentNullException.ThrowIfNull(instance);
        _meshes = meshes;
        Instance = instance;
        Offset = offset;
        _bodies = new List<BodyId>(instance.Bodies);
        for (int i = 0; i < _bodies.Count; i++)
        {
            _colourIndex[_bodies[i]] = i;
        }

        IReadOnlyList<SceneCollider> colliders = instance.Scene.Colliders;
        for (int i = 0; i < colliders.Count; i++)
        {
            SceneCollider c = colliders[i];
            switch (c.Kind)
            {
                case ColliderKind.Box:
                    Quaternion q = Quaternion.Normalize(c.Orientation);
                    _solids.Add(new Solid(instance.Colliders[i], meshes.Box(c.HalfExtents), q, c.IsKinematic ? new Vector3(c.HalfExtents.Length()) : BoxExtent(c.HalfExtents, q)));
                    break;
                case ColliderKind.Hull:
                    float r = 0f;
                    foreach (Vector3 p in c.Points)
                    {
                        r = MathF.Max(r, p.Length());
                    }

                    _solids.Add(new Solid(instance.Colliders[i], meshes.Hull(c.Points), Quaternion.Normalize(c.Orientation), new Vector3(r)));
                    break;
                default:
                    _slabs.Add(new Slab(Vector3.Normalize(c.Normal), c.Position));
                    break;
            }
        }
    }

    /// <summary>The scene being drawn.</summary>
    public SceneInstance Instance { get; }

    /// <summary>The scene's world.</summary>
    public CartoonWorld World => Instance.World;

    /// <summary>World-space shift applied to everything this view draws.</summary>
    public Vector3 Offset { get; set; }

    /// <summary>The bodies drawn (the scene's, plus any added with <see cref="AddBody"/>).</summary>
    public IReadOnlyList<BodyId> Bodies => _bodies;

    /// <summary>Draws floors and walls (half-spaces) at all, or only the bodies and solid colliders.</summary>
    public bool DrawHalfSpaces { get; set; } = true;

    /// <summary>Colour of the body's ghosts and draws.</summary>
    public Vector3 ColourOf(BodyId body) => Palette.Body(_colourIndex.TryGetValue(body, out int i) ? i : 0);

    /// <summary>Starts drawing a body created after the scene was loaded.</summary>
    public void AddBody(BodyId body)
    {
        _colourIndex[body] = _bodies.Count;
        _bodies.Add(body);
    }

    /// <summary>Forgets the bodies added with <see cref="AddBody"/> beyond the first <paramref name="count"/>.</summary>
    public void TrimBodies(int count)
    {
        for (int i = _bodies.Count - 1; i >= count; i--)
        {
            _colourIndex.Remove(_bodies[i]);
            _bodies.RemoveAt(i);
        }
    }

    /// <summary>The mesh of a body (from its shape).</summary>
    public Mesh MeshOf(BodyId body) => _meshes.Shape(World.GetShape(body));

    /// <summary>The body's render matrix at the current time, or at <paramref name="time"/> inside the last step.</summary>
    public Matrix4x4 MatrixOf(BodyId body, double? time = null, Vector3 extraOffset = default)
    {
        BodyPose pose = time is double t ? World.GetPose(body, t) : World.GetPose(body);
        return pose.Matrix * Matrix4x4.CreateTranslation(Offset + extraOffset);
    }

    /// <summary>World-space bounds of the bodies now (deformed extents).</summary>
    public Bounds3 BodyBounds(double? time = null, Vector3 extraOffset = default)
    {
        Bounds3 b = Bounds3.Empty;
        foreach (BodyId body in _bodies)
        {
            BodyPose pose = time is double t ? World.GetPose(body, t) : World.GetPose(body);
            Vector3 scale = pose.Scale;
            float grow = MathF.Max(scale.X, MathF.Max(scale.Y, scale.Z));
            b = b.Include(pose.Center + Offset + extraOffset, MeshCache.BoundingRadius(World.GetShape(body)) * grow);
        }

        return b;
    }

    /// <summary>World-space bounds of the box and hull colliders.</summary>
    public Bounds3 SolidBounds()
    {
        Bounds3 b = Bounds3.Empty;
        foreach (Solid s in _solids)
        {
            Vector3 p = World.GetColliderPosition(s.Id) + Offset;
            b = b.Union(new Bounds3(p - s.Extent, p + s.Extent));
        }

        return b;
    }

    /// <summary>
    /// Sizes the half-space slabs to <paramref name="content"/> (world space, with the offset applied) grown by
    /// <paramref name="margin"/>, clipped at every axis-aligned half-space (so a floor ends at the walls and the
    /// walls stand on the floor). Returns the region the slabs span, grown by their thickness: what to frame.
    /// </summary>
    public Bounds3 LayoutHalfSpaces(Bounds3 content, float margin)
    {
        Bounds3 region = content.Union(SolidBounds()).AtLeast(1f).Expand(margin);
        Vector3 min = region.Min, max = region.Max;
        foreach (Slab s in _slabs)
        {
            Vector3 p = s.Point + Offset;
            for (int axis = 0; axis < 3; axis++)
            {
                float n = Component(s.Normal, axis);
                if (n > 0.999f)
                {
                    SetComponent(ref min, axis, Component(p, axis));
                    SetComponent(ref max, axis, MathF.Max(Component(max, axis), Component(p, axis) + margin));
                }
                else if (n < -0.999f)
                {
                    SetComponent(ref max, axis, Component(p, axis));
                    SetComponent(ref min, axis, MathF.Min(Component(min, axis), Component(p, axis) - margin));
                }
            }
        }

        region = new Bounds3(min, max);
        float thickness = Math.Clamp(0.03f * MathF.Max(region.Size.X, MathF.Max(region.Size.Y, region.Size.Z)), 0.12f, 1f);
        Vector3 center = region.Center;
        for (int i = 0; i < _slabs.Count; i++)
        {
            Slab s = _slabs[i];
            Vector3 n = s.Normal;
            Vector3 p = s.Point + Offset;
            Vector3 up = MathF.Abs(n.Y) > 0.9f ? -Vector3.UnitZ : Vector3.UnitY;
            Vector3 v = Vector3.Normalize(up - (Vector3.Dot(up, n) * n));
            Vector3 u = Vector3.Cross(v, n);
            Vector3 c = center - (Vector3.Dot(center - p, n) * n);
            float hu = 0f, hv = 0f;
            for (int k = 0; k < 8; k++)
            {
                Vector3 d = region.Corner(k) - c;
                hu = MathF.Max(hu, MathF.Abs(Vector3.Dot(d, u)));
                hv = MathF.Max(hv, MathF.Abs(Vector3.Dot(d, v)));
            }

            hu += thickness;
            hv += thickness;
            float ht = thickness * 0.5f;
            Vector3 at = c - (n * ht);
            _slabs[i] = s with
            {
                World = new Matrix4x4(
                    u.X * hu, u.Y * hu, u.Z * hu, 0,
                    v.X * hv, v.Y * hv, v.Z * hv, 0,
                    n.X * ht, n.Y * ht, n.Z * ht, 0,
                    at.X, at.Y, at.Z, 1),
                Laid = true,
            };
        }

        return _slabs.Count > 0 ? region.Expand(thickness) : region;
    }

    /// <summary>Queues the colliders. Half-spaces the camera looks at from their solid side are drawn faint.</summary>
    public void DrawColliders(ToonRenderer toon, Camera camera)
    {
        ArgumentNullException.ThrowIfNull(toon);
        ArgumentNullException.ThrowIfNull(camera);
        if (DrawHalfSpaces)
        {
            foreach (Slab s in _slabs)
            {
                if (!s.Laid)
                {
                    continue;
                }

                Vector3 p = s.Point + Offset;
                bool behind = camera.Orthographic
                    ? Vector3.Dot(camera.Target - camera.Position, s.Normal) > 0.05f
                    : Vector3.Dot(camera.Position - p, s.Normal) < 0f;
                if (behind)
                {
                    toon.Draw(_meshes.UnitBox, s.World, Palette.Ground, new DrawStyle { Alpha = 0.18f, Outline = false, Highlight = false });
                }
                else
                {
                    toon.DrawGround(_meshes.UnitBox, s.World, Palette.Ground, 1f);
                }
            }
        }

        foreach (Solid s in _solids)
        {
            Matrix4x4 world = Matrix4x4.CreateFromQuaternion(s.Orientation) * Matrix4x4.CreateTranslation(World.GetColliderPosition(s.Id) + Offset);
            toon.Draw(s.Mesh, world, Palette.Solid);
        }
    }

    /// <summary>Queues every body at its current pose, or at <paramref name="time"/> inside the last step.</summary>
    public void DrawBodies(ToonRenderer toon, double? time = null)
    {
        ArgumentNullException.ThrowIfNull(toon);
        foreach (BodyId body in _bodies)
        {
            toon.Draw(MeshOf(body), MatrixOf(body, time), ColourOf(body));
        }
    }

    /// <summary>The poses of every body at <paramref name="time"/> (null = now), for a strobe snapshot.</summary>
    public StrobePose[] Snapshot(double? time = null, Vector3 extraOffset = default)
    {
        var poses = new StrobePose[_bodies.Count];
        for (int i = 0; i < poses.Length; i++)
        {
            poses[i] = new StrobePose(MeshOf(_bodies[i]), MatrixOf(_bodies[i], time, extraOffset), ColourOf(_bodies[i]));
        }

        return poses;
    }

    private static float Component(Vector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

    private static void SetComponent(ref Vector3 v, int axis, float value)
    {
        if (axis == 0)
        {
            v.X = value;
        }
        else if (axis == 1)
        {
            v.Y = value;
        }
        else
        {
            v.Z = value;
        }
    }

    /// <summary>Half size of the world box around a box of <paramref name="half"/> extents turned by <paramref name="q"/>.</summary>
    private static Vector3 BoxExtent(Vector3 half, Quaternion q)
    {
        Matrix4x4 r = Matrix4x4.CreateFromQuaternion(q);
        return new Vector3(
            (MathF.Abs(r.M11) * half.X) + (MathF.Abs(r.M21) * half.Y) + (MathF.Abs(r.M31) * half.Z),
            (MathF.Abs(r.M12) * half.X) + (MathF.Abs(r.M22) * half.Y) + (MathF.Abs(r.M32) * half.Z),
            (MathF.Abs(r.M13) * half.X) + (MathF.Abs(r.M23) * half.Y) + (MathF.Abs(r.M33) * half.Z));
    }

    /// <summary>A box or hull collider to draw; <see cref="Extent"/> is the half size of a world box that holds it (a sphere's for hulls and moving boxes, which turn).</summary>
    private readonly record struct Solid(ColliderId Id, Mesh Mesh, Quaternion Orientation, Vector3 Extent);

    private readonly record struct Slab(Vector3 Normal, Vector3 Point)
    {
        public Matrix4x4 World { get; init; }

        public bool Laid { get; init; }
    }
}
