using System;
using System.Collections.Generic;
using XnaMatrix = Microsoft.Xna.Framework.Matrix;

namespace CartoonSim.MonoGame;

/// <summary>
/// The bodies a MonoGame game draws, each with its interpolated XNA world matrix. Call <see cref="Interpolate"/>
/// once per frame after stepping, then draw each body's rest-shape mesh with <see cref="GetWorldMatrix(BodyId)"/>.
/// </summary>
public sealed class CartoonBodies
{
    private readonly List<BodyId> _bodies = new();
    private readonly Dictionary<BodyId, int> _index = new();
    private XnaMatrix[] _matrices = new XnaMatrix[8];

    /// <summary>Creates an empty set for <paramref name="world"/>.</summary>
    public CartoonBodies(CartoonWorld world)
    {
        ArgumentNullException.ThrowIfNull(world);
        World = world;
    }

    /// <summary>The world the bodies belong to.</summary>
    public CartoonWorld World { get; }

    /// <summary>Number of tracked bodies.</summary>
    public int Count => _bodies.Count;

    /// <summary>The tracked body at <paramref name="index"/> (insertion order, compacted on removal).</summary>
    public BodyId this[int index] => _bodies[index];

    /// <summary>Tracks <paramref name="body"/>; its matrix is its current pose until the next <see cref="Interpolate"/>.</summary>
    /// <returns>False if it was already tracked.</returns>
    /// <exception cref="ArgumentException"><paramref name="body"/> is not a live body of <see cref="World"/>.</exception>
    public bool Add(BodyId body)
    {
        if (!World.IsValid(body))
        {
            throw new ArgumentException($"{body} is not a live body of this world.", nameof(body));
        }

        if (_index.ContainsKey(body))
        {
            return false;
        }

        if (_bodies.Count == _matrices.Length)
        {
            Array.Resize(ref _matrices, _matrices.Length * 2);
        }

        _index.Add(body, _bodies.Count);
        _matrices[_bodies.Count] = World.GetPose(body).ToXnaMatrix();
        _bodies.Add(body);
        return true;
    }

    /// <summary>Stops tracking <paramref name="body"/> (the last body takes its slot).</summary>
    /// <returns>False if it was not tracked.</returns>
    public bool Remove(BodyId body)
    {
        if (!_index.Remove(body, out int i))
        {
            return false;
        }

        int last = _bodies.Count - 1;
        if (i != last)
        {
            _bodies[i] = _bodies[last];
            _matrices[i] = _matrices[last];
            _index[_bodies[i]] = i;
        }

        _bodies.RemoveAt(last);
        return true;
    }

    /// <summary>True when <paramref name="body"/> is tracked.</summary>
    public bool Contains(BodyId body) => _index.ContainsKey(body);

    /// <summary>
    /// Writes every tracked body's pose at <paramref name="alpha"/> (clamped to [0, 1]) of the way through the last
    /// step into its matrix. Bodies destroyed in the world keep their last matrix until removed.
    /// </summary>
    public void Interpolate(float alpha) => InterpolateAt(World.TimeAt(alpha));

    /// <summary>Writes every tracked body's pose at world <paramref name="time"/> (inside the last step) into its matrix.</summary>
    public void InterpolateAt(double time)
    {
        for (int i = 0; i < _bodies.Count; i++)
        {
            BodyId body = _bodies[i];
            if (World.IsValid(body))
            {
                _matrices[i] = World.GetPose(body, time).ToXnaMatrix();
            }
        }
    }

    /// <summary>The world matrix written for <paramref name="body"/> by the last <see cref="Interpolate"/> (or <see cref="Add"/>).</summary>
    /// <exception cref="KeyNotFoundException"><paramref name="body"/> is not tracked.</exception>
    public XnaMatrix GetWorldMatrix(BodyId body) =>
        _index.TryGetValue(body, out int i) ? _matrices[i] : throw new KeyNotFoundException($"{body} is not tracked.");

    /// <summary>The world matrices of the tracked bodies, in the order of the indexer (for instanced drawing).</summary>
    public ReadOnlySpan<XnaMatrix> WorldMatrices => new(_matrices, 0, _bodies.Count);
}
