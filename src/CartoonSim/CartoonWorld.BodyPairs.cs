using System;

namespace CartoonSim;

/// <summary>
/// Which pairs of cartoon bodies may collide: both bodies' <see cref="CollisionFilter"/>s must accept each other
/// (<see cref="CollisionFilter.ShouldCollide"/>), and the game may switch single pairs off. The opt-outs are kept as a
/// sorted list of slot pairs (looked up by binary search only when the broadphase finds the pair).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Opted-out pairs as (lower slot &lt;&lt; 32 | higher slot), ascending.</summary>
    private long[] _pairOptOuts = new long[4];
    private int _pairOptOutCount;

    /// <summary>
    /// Switches collisions between bodies <paramref name="a"/> and <paramref name="b"/> on or off (on by default; the
    /// bodies' filters still apply). The setting lasts until either body is destroyed.
    /// </summary>
    /// <exception cref="ArgumentException">A handle is null, stale or of another world, or both name the same body; the world is unchanged.</exception>
    public void SetCollisionEnabled(BodyId a, BodyId b, bool enabled)
    {
        ThrowIfStepping(nameof(SetCollisionEnabled));
        NoteReachChange();
        int i = Resolve(a, nameof(a));
        int j = Resolve(b, nameof(b));
        if (i == j)
        {
            throw new ArgumentException($"b ({b}) is the same body as a: a body never collides with itself.", nameof(b));
        }

        long key = PairKey(i, j);
        int at = Array.BinarySearch(_pairOptOuts, 0, _pairOptOutCount, key);
        if (enabled)
        {
            if (at >= 0)
            {
                Array.Copy(_pairOptOuts, at + 1, _pairOptOuts, at, _pairOptOutCount - at - 1);
                _pairOptOutCount--;
            }

            return;
        }

        if (at >= 0)
        {
            return;
        }

        if (_pairOptOutCount == _pairOptOuts.Length)
        {
            Array.Resize(ref _pairOptOuts, _pairOptOuts.Length * 2);
        }

        at = ~at;
        Array.Copy(_pairOptOuts, at, _pairOptOuts, at + 1, _pairOptOutCount - at);
        _pairOptOuts[at] = key;
        _pairOptOutCount++;
    }

    /// <summary>
    /// True when bodies <paramref name="a"/> and <paramref name="b"/> may collide: their filters accept each other and the
    /// pair was not switched off with <see cref="SetCollisionEnabled"/>.
    /// </summary>
    /// <exception cref="ArgumentException">A handle is null, stale or of another world, or both name the same body.</exception>
    public bool IsCollisionEnabled(BodyId a, BodyId b)
    {
        int i = Resolve(a, nameof(a));
        int j = Resolve(b, nameof(b));
        if (i == j)
        {
            throw new ArgumentException($"b ({b}) is the same body as a: a body never collides with itself.", nameof(b));
        }

        return BodiesTouch(i, j);
    }

    /// <summary>True when bodies in slots <paramref name="i"/> and <paramref name="j"/> may collide (filters and opt-outs).</summary>
    private bool BodiesTouch(int i, int j) =>
        CollisionFilter.ShouldCollide(_body[i].Filter, _body[j].Filter) &&
        (_pairOptOutCount == 0 || Array.BinarySearch(_pairOptOuts, 0, _pairOptOutCount, PairKey(i, j)) < 0);

    private static long PairKey(int i, int j) => i < j ? ((long)i << 32) | (uint)j : ((long)j << 32) | (uint)i;

    /// <summary>Forgets the opt-outs of slot <paramref name="index"/> (its body is being destroyed).</summary>
    private void DropPairOptOuts(int index)
    {
        int kept = 0;
        for (int k = 0; k < _pairOptOutCount; k++)
        {
            long key = _pairOptOuts[k];
            if ((int)(key >> 32) != index && (int)(uint)key != index)
            {
                _pairOptOuts[kept++] = key;
            }
        }

        _pairOptOutCount = kept;
    }
}
