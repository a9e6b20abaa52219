using System;
using System.Collections.Generic;
using GodotTransform3D = Godot.Transform3D;

namespace CartoonSim.Godot;

/// <summary>
/// (body, target) pairs whose targets receive each body's interpolated transform through a setter. The Node3D
/// version is <see cref="CartoonNodes"/>; this generic core holds all the logic and runs without the Godot runtime.
/// </summary>
/// <typeparam name="TTarget">What receives a transform (a node, or anything in tests).</typeparam>
public class CartoonBinding<TTarget>
    where TTarget : class
{
    private readonly Action<TTarget, GodotTransform3D> _set;
    private readonly List<BodyId> _bodies = new();
    private readonly List<TTarget> _targets = new();
    private GodotTransform3D[] _transforms = new GodotTransform3D[8];

    /// <summary>Creates an empty binding for <paramref name="world"/> that writes transforms with <paramref name="set"/>.</summary>
    public CartoonBinding(CartoonWorld world, Action<TTarget, GodotTransform3D> set)
    {
        ArgumentNullException.ThrowIfNull(world);
        ArgumentNullException.ThrowIfNull(set);
        World = world;
        _set = set;
    }

    /// <summary>The world the bodies belong to.</summary>
    public CartoonWorld World { get; }

    /// <summary>Number of pairs.</summary>
    public int Count => _bodies.Count;

    /// <summary>The transforms written by the last <see cref="Apply"/>, in pair order.</summary>
    public ReadOnlySpan<GodotTransform3D> Transforms => new(_transforms, 0, _bodies.Count);

    /// <summary>Pairs <paramref name="body"/> with <paramref name="target"/> (a body may drive several targets).</summary>
    /// <exception cref="ArgumentException"><paramref name="body"/> is not a live body of <see cref="World"/>.</exception>
    public void Add(BodyId body, TTarget target)
    {
        ArgumentNullException.ThrowIfNull(target);
        if (!World.IsValid(body))
        {
            throw new ArgumentException($"{body} is not a live body of this world.", nameof(body));
        }

        if (_bodies.Count == _transforms.Length)
        {
            Array.Resize(ref _transforms, _transforms.Length * 2);
        }

        _transforms[_bodies.Count] = World.GetPose(body).ToGodotTransform();
        _bodies.Add(body);
        _targets.Add(target);
    }

    /// <summary>Removes every pair of <paramref name="body"/>.</summary>
    /// <returns>The number of pairs removed.</returns>
    public int Remove(BodyId body)
    {
        int removed = 0;
        for (int i = _bodies.Count - 1; i >= 0; i--)
        {
            if (_bodies[i] == body)
            {
                int last = _bodies.Count - 1;
                _bodies[i] = _bodies[last];
                _targets[i] = _targets[last];
                _transforms[i] = _transforms[last];
                _bodies.RemoveAt(last);
                _targets.RemoveAt(last);
                removed++;
            }
        }

        return removed;
    }

    /// <summary>
    /// Computes each body's transform at <paramref name="alpha"/> (clamped to [0, 1]) of the way through the last step
    /// and writes it into its target. Bodies destroyed in the world are skipped (their targets keep their transform).
    /// </summary>
    public void Apply(float alpha)
    {
        double time = World.TimeAt(alpha);
        for (int i = 0; i < _bodies.Count; i++)
        {
            BodyId body = _bodies[i];
            if (World.IsValid(body))
            {
                _transforms[i] = World.GetPose(body, time).ToGodotTransform();
                _set(_targets[i], _transforms[i]);
            }
        }
    }
}
