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
    private readonly List<(HostContacts Contacts, Action<HostContacts> Feed)> _hosts = new();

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
        for (int k = _hosts.Count - 1; k >= 0; k--)
        {
            if (_hosts[k].Contacts.Body == body)
            {
                _hosts.RemoveAt(k);
            }
        }

        return true;
    }

    /// <summary>
    /// Driven mode: tracks driven body <paramref name="body"/> (as <see cref="Add"/>) and feeds it from the game's own
    /// physics before every step: <paramref name="feed"/> reports the host body's contacts with
    /// <see cref="HostContacts.Touch"/> (a new one is an impact) and ends with <see cref="HostContacts.Drive"/> (its
    /// position, velocity and orientation). <see cref="CartoonWorldComponent"/> calls <see cref="DriveHosts"/> before each
    /// world step; code that steps the world itself calls it before <see cref="CartoonWorld.Step"/>.
    /// </summary>
    /// <returns>What the callback is given (one per body).</returns>
    /// <exception cref="ArgumentException"><paramref name="body"/> is not a live driven body of <see cref="World"/>, or already has a feed.</exception>
    public HostContacts AddDriven(BodyId body, Action<HostContacts> feed)
    {
        ArgumentNullException.ThrowIfNull(feed);
        var contacts = new HostContacts(World, body);
        foreach (var (c, _) in _hosts)
        {
            if (c.Body == body)
            {
                throw new ArgumentException($"{body} already has a feed.", nameof(body));
            }
        }

        Add(body);
        _hosts.Add((contacts, feed));
        return contacts;
    }

    /// <summary>Calls the feed of every driven body added with <see cref="AddDriven"/> that is still alive, in the order they were added.</summary>
    public void DriveHosts()
    {
        for (int i = 0; i < _hosts.Count; i++)
        {
            (HostContacts contacts, Action<HostContacts> feed) = _hosts[i];
            if (World.IsValid(contacts.Body))
            {
                feed(contacts);
            }
        }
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
