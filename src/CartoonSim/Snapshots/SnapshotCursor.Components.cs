using System;
using System.Buffers.Binary;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using CartoonSim.World;

namespace CartoonSim.Snapshots;

/// <summary>The per-body components only some bodies hold (see <see cref="IComponentRule{T}"/>), in every pass.</summary>
internal ref partial struct SnapshotCursor
{
    /// <summary>
    /// A per-body component stored only for the bodies that hold it (<typeparamref name="TRule"/>): two sections, the
    /// held bodies' indices (increasing) and their components. <paramref name="bodies"/> is the bodies' cold state as
    /// this pass sees it (what <see cref="Array"/> returned). Validating checks that the indices are exactly the bodies
    /// the rule names (a colliding body without a collision record is malformed); reading copies the held components
    /// and releases the others' (a component no body holds is never read, so its other bytes are left as they are).
    /// </summary>
    public void Components<T, TRule>(ref T[] array, ReadOnlySpan<BodyState> bodies, SnapshotGroup group, [CallerArgumentExpression(nameof(array))] string name = "")
        where T : unmanaged
        where TRule : struct, IComponentRule<T>
    {
        int n = bodies.Length;
        int size = Unsafe.SizeOf<T>();
        if (_mode == SnapshotMode.Write && !_overflowed && _output.Length - _position >= SnapshotFormat.SectionHeaderSize + n * sizeof(int))
        {
            WriteComponents<T, TRule>(array, bodies);
            return;
        }

        if (_mode == SnapshotMode.StateHash)
        {
            HashComponents<T, TRule>(array, bodies);
            return;
        }

        if (!Reading)
        {
            // Measuring, the layout fingerprint, or a write that has run out of room (it goes on measuring).
            int held = 0;
            if (_mode != SnapshotMode.Fingerprint)
            {
                for (int i = 0; i < n; i++)
                {
                    held += TRule.Holds(in bodies[i], array, i) ? 1 : 0;
                }
            }

            SectionHeader(sizeof(int), held);
            if (_mode == SnapshotMode.Write)
            {
                // Indices in runs through a small buffer, so each run is one copy.
                Span<int> run = stackalloc int[256];
                int k = 0;
                for (int i = 0; i < n; i++)
                {
                    if (TRule.Holds(in bodies[i], array, i))
                    {
                        run[k++] = i;
                        if (k == run.Length)
                        {
                            Emit(MemoryMarshal.AsBytes(run));
                            k = 0;
                        }
                    }
                }

                Emit(MemoryMarshal.AsBytes(run[..k]));
            }
            else
            {
                _position += held * sizeof(int);
            }

            SectionHeader(size, held);
            if (_mode == SnapshotMode.Write)
            {
                // Held components gathered into runs of whole elements (the mask's tile), each run one copy.
                byte[] mask = PaddingMask<T>.Tile;
                Span<byte> gathered = stackalloc byte[mask.Length];
                int used = 0;
                for (int i = 0; i < n; i++)
                {
                    if (TRule.Holds(in bodies[i], array, i))
                    {
                        MemoryMarshal.AsBytes(new ReadOnlySpan<T>(in array[i])).CopyTo(gathered[used..]);
                        used += size;
                        if (used + size > gathered.Length)
                        {
                            EmitRun(gathered[..used], mask);
                            used = 0;
                        }
                    }
                }

                EmitRun(gathered[..used], mask);
            }
            else
            {
                _position += held * size;
            }

            return;
        }

        ReadOnlySpan<int> indices = MemoryMarshal.Cast<byte, int>(ReadSection(sizeof(int), name, out int count));
        ReadOnlySpan<byte> elements = ReadSection(size, name, out int elementCount);
        if (elementCount != count)
        {
            throw Malformed(name, $"has {elementCount} components for {count} indices");
        }

        if (_mode == SnapshotMode.Validate)
        {
            // Every listed body must hold its component, in increasing order; and for a rule by mode, the list must be as
            // long as the bodies in that mode (then no body in the mode lacks its component).
            ReadOnlySpan<T> stored = MemoryMarshal.Cast<byte, T>(elements);
            int previous = -1;
            for (int k = 0; k < count; k++)
            {
                int i = indices[k];
                if (i <= previous || i >= n)
                {
                    throw Malformed(name, $"index {k} is {i}: the indices must increase within [0, {n})");
                }

                if (!TRule.Holds(in bodies[i], stored, k))
                {
                    throw Malformed(name, $"stores a component for body slot {i}, which does not hold one (mode {bodies[i].Mode})");
                }

                previous = i;
            }

            if (TRule.Mode >= 0 ? count != ModeCount(bodies, TRule.Mode) : !TRule.ReadsComponent && count != HolderCount<T, TRule>(bodies))
            {
                int missing = FirstUnlisted<T, TRule>(bodies, indices);
                throw Malformed(name, $"stores no component for body slot {missing}, which holds one (mode {bodies[missing].Mode}, flags {(int)bodies[missing].Flags})");
            }

            return;
        }

        if (group == SnapshotGroup.None && count == 0 && array.Length < n)
        {
            // Nothing held and no room kept for it (a world that never had a driven body): nothing to write or clear.
            return;
        }

        Span<T> target = Storage(ref array, n, group);
        target[n..StaleEnd(group, n, target.Length)].Clear();
        BodyState unused = default;
        if (TRule.Releases)
        {
            for (int i = 0; i < target.Length; i++)
            {
                // Read before writing: most are not held, and a read leaves their cache lines clean.
                if (TRule.Holds(in i < n ? ref bodies[i] : ref unused, target, i))
                {
                    TRule.Release(ref target[i]);
                }
            }
        }

        for (int k = 0; k < count; k++)
        {
            Span<byte> element = MemoryMarshal.AsBytes(target.Slice(indices[k], 1));
            elements.Slice(k * size, size).CopyTo(element);
            Retarget(element, size, PaddingMask<T>.Identities);
        }
    }

    /// <summary>
    /// <see cref="Components"/> when writing with room for every index: one pass over the rule writes the indices
    /// straight into the output (the count is patched into the section header after), then the held components follow.
    /// </summary>
    private void WriteComponents<T, TRule>(T[] array, ReadOnlySpan<BodyState> bodies)
        where T : unmanaged
        where TRule : struct, IComponentRule<T>
    {
        int headerAt = _position;
        SectionHeader(sizeof(int), 0);
        Span<int> indices = MemoryMarshal.Cast<byte, int>(_output.Slice(_position, bodies.Length * sizeof(int)));
        int held = 0;
        for (int i = 0; i < bodies.Length; i++)
        {
            if (TRule.Holds(in bodies[i], array, i))
            {
                indices[held++] = i;
            }
        }

        BinaryPrimitives.WriteInt32LittleEndian(_output[(headerAt + 8)..], held);
        _position += held * sizeof(int);
        int size = Unsafe.SizeOf<T>();
        SectionHeader(size, held);
        if (held * size > _output.Length - _position)
        {
            _overflowed = true;
            _position += held * size;
            return;
        }

        // The indices were written just before the element section's header: read them back from there.
        ReadOnlySpan<int> written = MemoryMarshal.Cast<byte, int>(_output.Slice(headerAt + SnapshotFormat.SectionHeaderSize, held * sizeof(int)));
        Span<T> target = MemoryMarshal.Cast<byte, T>(_output.Slice(_position, held * size));
        for (int k = 0; k < held; k++)
        {
            target[k] = array[written[k]];
        }

        _position += held * size;
    }

    /// <summary>
    /// <see cref="Components"/> for the state hash, in one pass over the rule: the held bodies' indices and their
    /// components (padding cleared) each go through a hasher of their own, whose results are hashed after the two
    /// section headers in place of the bytes.
    /// </summary>
    private void HashComponents<T, TRule>(T[] array, ReadOnlySpan<BodyState> bodies)
        where T : unmanaged
        where TRule : struct, IComponentRule<T>
    {
        var indexHash = new StateHasher(SnapshotFormat.StateHashSeed);
        var componentHash = new StateHasher(SnapshotFormat.StateHashSeed);
        Span<int> run = stackalloc int[256];
        byte[] mask = PaddingMask<T>.Tile;
        Span<byte> gathered = stackalloc byte[mask.Length];
        int size = Unsafe.SizeOf<T>();
        int k = 0, used = 0, held = 0;
        for (int i = 0; i < bodies.Length; i++)
        {
            if (!TRule.Holds(in bodies[i], array, i))
            {
                continue;
            }

            held++;
            run[k++] = i;
            if (k == run.Length)
            {
                indexHash.Append(MemoryMarshal.AsBytes(run));
                k = 0;
            }

            MemoryMarshal.AsBytes(new ReadOnlySpan<T>(in array[i])).CopyTo(gathered[used..]);
            used += size;
            if (used + size > gathered.Length)
            {
                MaskInPlace(gathered[..used], mask);
                componentHash.Append(gathered[..used]);
                used = 0;
            }
        }

        indexHash.Append(MemoryMarshal.AsBytes(run[..k]));
        MaskInPlace(gathered[..used], mask);
        componentHash.Append(gathered[..used]);
        SectionHeader(sizeof(int), held);
        ulong indices = indexHash.Finish();
        _hash.Append(MemoryMarshal.AsBytes(new ReadOnlySpan<ulong>(in indices)));
        _position += held * sizeof(int);
        SectionHeader(size, held);
        ulong components = componentHash.Finish();
        _hash.Append(MemoryMarshal.AsBytes(new ReadOnlySpan<ulong>(in components)));
        _position += held * size;
    }

    /// <summary>How many of <paramref name="bodies"/> are in <paramref name="mode"/> (counted once per pass for every mode).</summary>
    private int ModeCount(ReadOnlySpan<BodyState> bodies, int mode)
    {
        if (!_modesCounted)
        {
            ((Span<int>)_modeCounts).Clear();
            for (int i = 0; i < bodies.Length; i++)
            {
                BodyMode m = bodies[i].Mode;
                if (m > BodyMode.Slide)
                {
                    throw new SnapshotFormatException(SnapshotFault.Malformed, $"Snapshot body slot {i} has mode {(int)m}, outside [0, {(int)BodyMode.Slide}].");
                }

                _modeCounts[(int)m]++;
            }

            _modesCounted = true;
        }

        return _modeCounts[mode];
    }

    /// <summary>How many of <paramref name="bodies"/> hold the component of a rule that reads only the body.</summary>
    private static int HolderCount<T, TRule>(ReadOnlySpan<BodyState> bodies)
        where T : unmanaged
        where TRule : struct, IComponentRule<T>
    {
        int holders = 0;
        for (int i = 0; i < bodies.Length; i++)
        {
            holders += TRule.Holds(in bodies[i], default, 0) ? 1 : 0;
        }

        return holders;
    }

    /// <summary>The first body slot that holds a component of a rule that reads only the body but that <paramref name="indices"/> (increasing) leaves out (for the message).</summary>
    private static int FirstUnlisted<T, TRule>(ReadOnlySpan<BodyState> bodies, ReadOnlySpan<int> indices)
        where T : unmanaged
        where TRule : struct, IComponentRule<T>
    {
        int k = 0;
        for (int i = 0; i < bodies.Length; i++)
        {
            if (k < indices.Length && indices[k] == i)
            {
                k++;
            }
            else if (TRule.Holds(in bodies[i], default, 0))
            {
                return i;
            }
        }

        return -1;
    }
}
