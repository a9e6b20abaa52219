using System;
using System.Buffers.Binary;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using CartoonSim.Geometry;
using CartoonSim.Shapes;

namespace CartoonSim.Snapshots;

/// <summary>
/// One pass over a world's state in a given <see cref="SnapshotMode"/>. The world lists its state once
/// (CartoonWorld.Snapshot.cs, <c>VisitState</c>), calling one method per stored field or array; the same list measures,
/// writes, hashes, validates and reads, so a field is added to every pass by one line. Every field is one section:
/// values and arrays of blittable types are copied as their in-memory bytes (little-endian, the struct layout of this
/// build, which the fingerprint pins); shapes are written as records because a hull is a reference; a per-body
/// component only some bodies hold is two sections, the holders' indices and their components.
/// </summary>
internal ref partial struct SnapshotCursor
{
    private readonly SnapshotMode _mode;
    private readonly Span<byte> _output;
    private readonly ReadOnlySpan<byte> _input;
    private int _position;
    private int _tag;
    private StateHasher _hash;
    private GroupTable _counts;
    private GroupTable _capacities;
    private GroupTable _previousCounts;
    private GroupTable _modeCounts;
    private bool _modesCounted;
    private readonly bool _adoptIdentity;
    private int _fromWorld;
    private int _toWorld;
    private bool _overflowed;

    private SnapshotCursor(SnapshotMode mode, Span<byte> output, ReadOnlySpan<byte> input, ulong seed, bool adoptIdentity = false)
    {
        _adoptIdentity = adoptIdentity;
        _fromWorld = 0;
        _toWorld = 0;
        _overflowed = false;
        _mode = mode;
        _output = output;
        _input = input;
        _position = 0;
        _tag = 0;
        _hash = new StateHasher(seed);
        _counts = default;
        _capacities = default;
        ((Span<int>)_counts).Fill(-1);
        ((Span<int>)_capacities).Fill(-1);
        _previousCounts = default;
        _modeCounts = default;
        _modesCounted = false;
        ((Span<int>)_previousCounts).Fill(-1);
    }

    /// <summary>A pass that measures the body.</summary>
    public static SnapshotCursor Measure() => new(SnapshotMode.Measure, default, default, 0);

    /// <summary>
    /// A pass that writes the body into <paramref name="body"/>. When it does not fit, the pass goes on measuring
    /// (<see cref="Overflowed"/>, <see cref="Position"/> is the size needed). The checksum is not computed on the way:
    /// the caller hashes the written body in one piece.
    /// </summary>
    public static SnapshotCursor Write(Span<byte> body) => new(SnapshotMode.Write, body, default, 0);

    /// <summary>A pass that hashes the state (capacities left out).</summary>
    public static SnapshotCursor StateHash() => new(SnapshotMode.StateHash, default, default, SnapshotFormat.StateHashSeed);

    /// <summary>A pass that hashes the layout of every section.</summary>
    public static SnapshotCursor Fingerprint() => new(SnapshotMode.Fingerprint, default, default, SnapshotFormat.FingerprintSeed);

    /// <summary>A pass that checks <paramref name="body"/> without changing anything.</summary>
    public static SnapshotCursor Validate(ReadOnlySpan<byte> body) => new(SnapshotMode.Validate, default, body, 0);

    /// <summary>
    /// A pass that reads a validated <paramref name="body"/> into the world. With <paramref name="adoptIdentity"/> the world
    /// takes the snapshot's identity (its handles are the original's); otherwise it keeps its own and every handle read is
    /// retargeted to it.
    /// </summary>
    public static SnapshotCursor Read(ReadOnlySpan<byte> body, bool adoptIdentity) => new(SnapshotMode.Read, default, body, 0, adoptIdentity);

    /// <summary>Bytes measured, written or read so far.</summary>
    public readonly int Position => _position;

    /// <summary>True when a write pass ran out of room (nothing after that point was written).</summary>
    public readonly bool Overflowed => _overflowed;

    /// <summary>The hash of what was hashed so far (state hash or fingerprint by mode).</summary>
    public readonly ulong Hash => _hash.Finish();

    private readonly bool Reading => _mode >= SnapshotMode.Validate;

    /// <summary>A setting fixed at the world's creation: written, and on restore required to equal the target's.</summary>
    public void Fixed(int value, string name)
    {
        if (!Reading)
        {
            Value(ref value, name);
            return;
        }

        int read = ReadFixed(name);
        if (read != value)
        {
            throw new SnapshotFormatException(SnapshotFault.IncompatibleWorld, $"The snapshot's {name} is {read}; the target world's is {value}. Restore into a world created with the same {name} (or use CartoonWorld.FromSnapshot).");
        }
    }

    /// <summary>Reads a <see cref="Fixed"/> setting's value (validating its section).</summary>
    public int ReadFixed(string name)
    {
        ReadOnlySpan<byte> bytes = ReadSection(sizeof(int), name, out int count);
        if (count != 1)
        {
            throw Malformed(name, $"has {count} elements, expected 1");
        }

        return BinaryPrimitives.ReadInt32LittleEndian(bytes);
    }

    /// <summary>The world's identity (the world field of its handles): stored and restored, left out of the state hash.</summary>
    public void Identity(ref int value, [CallerArgumentExpression(nameof(value))] string name = "")
    {
        if (_mode == SnapshotMode.StateHash)
        {
            return;
        }

        if (_mode != SnapshotMode.Read)
        {
            Value(ref value, name);
            return;
        }

        int kept = value;
        Value(ref value, name);
        _fromWorld = value;
        if (!_adoptIdentity)
        {
            value = kept;
        }

        _toWorld = value;
    }

    /// <summary>One blittable value.</summary>
    public void Value<T>(ref T value, [CallerArgumentExpression(nameof(value))] string name = "")
        where T : unmanaged
    {
        if (!Reading)
        {
            Section<T>(1, MemoryMarshal.AsBytes(new ReadOnlySpan<T>(in value)));
            return;
        }

        ReadOnlySpan<byte> bytes = ReadSection(Unsafe.SizeOf<T>(), name, out int count);
        if (count != 1)
        {
            throw Malformed(name, $"has {count} elements, expected 1");
        }

        if (_mode == SnapshotMode.Read)
        {
            value = MemoryMarshal.Read<T>(bytes);
        }
    }

    /// <summary>True in a validating pass: the value checks (<see cref="SnapshotValues"/>) run only then, on the snapshot's own elements.</summary>
    public readonly bool Validating => _mode == SnapshotMode.Validate;

    /// <summary>
    /// One value that must lie in [<paramref name="min"/>, <paramref name="max"/>] (checked when validating). Returns the
    /// value as this pass sees it: the snapshot's when validating (which changes nothing), otherwise the field's.
    /// </summary>
    public T Bounded<T>(ref T value, T min, T max, [CallerArgumentExpression(nameof(value))] string name = "")
        where T : unmanaged, INumber<T>
    {
        Value(ref value, name);
        if (_mode != SnapshotMode.Validate)
        {
            return value;
        }

        T read = MemoryMarshal.Read<T>(_input[(_position - Unsafe.SizeOf<T>())..]);
        SnapshotValues.Scalar(double.CreateTruncating(read), double.CreateTruncating(min), double.CreateTruncating(max), name);
        // NaN is not in any range (a double NaN stays NaN above); an integer outside it fails there too.
        return read;
    }

    /// <summary>The last section's single value as a validating pass sees it (the snapshot's; <see cref="Value"/> changes nothing then).</summary>
    public readonly T Last<T>()
        where T : unmanaged => MemoryMarshal.Read<T>(_input[(_position - Unsafe.SizeOf<T>())..]);

    /// <summary>A count that sizes the arrays of <paramref name="group"/>.</summary>
    public void Count(ref int value, SnapshotGroup group, [CallerArgumentExpression(nameof(value))] string name = "")
    {
        if (_mode == SnapshotMode.Read)
        {
            _previousCounts[(int)group] = value;
        }

        Value(ref value, name);
        if (!Reading)
        {
            return;
        }

        int read = _mode == SnapshotMode.Read ? value : BinaryPrimitives.ReadInt32LittleEndian(_input[(_position - sizeof(int))..]);
        int capacity = _capacities[(int)group];
        if (read < 0 || (capacity >= 0 && read > capacity))
        {
            throw Malformed(name, $"is {read}, outside [0, {(capacity >= 0 ? capacity : int.MaxValue)}]");
        }

        _counts[(int)group] = read;
    }

    /// <summary>The length of <paramref name="group"/>'s slot storage: stored (the restored world reserves at least as much) but left out of the state hash.</summary>
    public void Capacity(int capacity, SnapshotGroup group, [CallerArgumentExpression(nameof(capacity))] string name = "")
    {
        if (_mode == SnapshotMode.StateHash)
        {
            return;
        }

        if (!Reading)
        {
            Value(ref capacity, name);
            return;
        }

        int read = 0;
        Value(ref read, name);
        read = BinaryPrimitives.ReadInt32LittleEndian(_input[(_position - sizeof(int))..]);
        if (read < 1 || read > MaxCapacity)
        {
            throw Malformed(name, $"is {read}, outside [1, {MaxCapacity}]");
        }

        _capacities[(int)group] = read;
    }

    /// <summary>
    /// The first <paramref name="count"/> elements of <paramref name="array"/>; reading replaces them and clears the rest.
    /// Returns the elements as this pass sees them: the world's (after reading them, when reading), or the snapshot's
    /// own when validating, so a later section can be checked against them (<see cref="Components"/>).
    /// </summary>
    public ReadOnlySpan<T> Array<T>(ref T[] array, int count, SnapshotGroup group, [CallerArgumentExpression(nameof(array))] string name = "")
        where T : unmanaged
    {
        if (!Reading)
        {
            Section<T>(count, MemoryMarshal.AsBytes(array.AsSpan(0, count)));
            return array.AsSpan(0, count);
        }

        ReadOnlySpan<byte> bytes = ReadSection(Unsafe.SizeOf<T>(), name, out int n);
        CheckGroupCount(group, n, name);
        if (_mode != SnapshotMode.Read)
        {
            return MemoryMarshal.Cast<byte, T>(bytes);
        }

        Span<T> target = Storage(ref array, n, group);
        bytes.CopyTo(MemoryMarshal.AsBytes(target[..n]));
        target[n..StaleEnd(group, n, target.Length)].Clear();
        Retarget(MemoryMarshal.AsBytes(target[..n]), Unsafe.SizeOf<T>(), PaddingMask<T>.Identities);
        return target[..n];
    }

    /// <summary>
    /// The first <paramref name="count"/> shapes of <paramref name="shapes"/>: one record each, then the parts of every
    /// hull among them, concatenated. Reading rebuilds each shape bit for bit; a hull already held by the target slot (or
    /// by the shape restored just before) is reused when its parts are equal, so restoring into the same scene allocates
    /// nothing.
    /// </summary>
    public void Shapes(ref ShapeDef[] shapes, int count, SnapshotGroup group, [CallerArgumentExpression(nameof(shapes))] string name = "")
    {
        if (!Reading)
        {
            WriteShapes(shapes.AsSpan(0, count));
            return;
        }

        ReadOnlySpan<byte> recordBytes = ReadSection(Unsafe.SizeOf<ShapeRecord>(), name, out int n);
        CheckGroupCount(group, n, name);
        ReadOnlySpan<ShapeRecord> records = MemoryMarshal.Cast<byte, ShapeRecord>(recordBytes);
        long vertexTotal = 0, triangleTotal = 0, planeTotal = 0, adjacencyTotal = 0;
        for (int k = 0; k < n; k++)
        {
            if (_mode == SnapshotMode.Validate)
            {
                CheckRecord(records[k], k, name);
            }

            vertexTotal += records[k].Vertices;
            triangleTotal += records[k].TriangleIndices;
            planeTotal += records[k].Planes;
            adjacencyTotal += records[k].Adjacency;
        }

        long starts = 0;
        for (int k = 0; k < n; k++)
        {
            starts += records[k].Kind == (int)ShapeKind.Hull ? records[k].Vertices + 1 : 0;
        }

        ReadOnlySpan<Vector3> vertices = MemoryMarshal.Cast<byte, Vector3>(ReadParts(Unsafe.SizeOf<Vector3>(), vertexTotal, name, "hull vertices"));
        ReadOnlySpan<int> triangles = MemoryMarshal.Cast<byte, int>(ReadParts(sizeof(int), triangleTotal, name, "hull triangles"));
        ReadOnlySpan<Plane> planes = MemoryMarshal.Cast<byte, Plane>(ReadParts(Unsafe.SizeOf<Plane>(), planeTotal, name, "hull planes"));
        ReadOnlySpan<int> adjacencyStarts = MemoryMarshal.Cast<byte, int>(ReadParts(sizeof(int), starts, name, "hull adjacency starts"));
        ReadOnlySpan<int> adjacency = MemoryMarshal.Cast<byte, int>(ReadParts(sizeof(int), adjacencyTotal, name, "hull adjacency"));
        Span<ShapeDef> target = _mode == SnapshotMode.Read ? Storage(ref shapes, n, group) : default;
        ConvexHull? previous = null;
        for (int k = 0; k < n; k++)
        {
            ShapeRecord r = records[k];
            if (r.Kind != (int)ShapeKind.Hull)
            {
                // A slot that already holds this very shape (rollback: nearly all of them) is left alone.
                if (_mode == SnapshotMode.Read && !SameRecord(ShapeRecord.From(target[k]), r))
                {
                    target[k] = r.ToShape();
                }

                continue;
            }

            var parts = new HullParts(
                vertices[..r.Vertices], triangles[..r.TriangleIndices], planes[..r.Planes], adjacencyStarts[..(r.Vertices + 1)], adjacency[..r.Adjacency]);
            vertices = vertices[r.Vertices..];
            triangles = triangles[r.TriangleIndices..];
            planes = planes[r.Planes..];
            adjacencyStarts = adjacencyStarts[(r.Vertices + 1)..];
            adjacency = adjacency[r.Adjacency..];
            if (_mode == SnapshotMode.Validate)
            {
                if (!parts.IsConsistent())
                {
                    throw Malformed(name, $"element {k} is a hull whose parts are inconsistent (an index out of range)");
                }

                continue;
            }

            ConvexHull? held = target[k].Kind == ShapeKind.Hull ? target[k].Hull : null;
            ConvexHull hull = held is not null && held.HasParts(parts) ? held
                : previous is not null && previous.HasParts(parts) ? previous
                : ConvexHull.FromParts(parts);
            previous = hull;
            target[k] = ShapeDef.FromHull(hull);
        }

        if (_mode != SnapshotMode.Read)
        {
            return;
        }

        target[n..StaleEnd(group, n, target.Length)].Clear();
    }

    /// <summary>Rewrites the world field of every handle in <paramref name="elements"/> from the snapshot's world to the target's (null handles, world 0, stay null).</summary>
    private readonly void Retarget(Span<byte> elements, int size, int[] identities)
    {
        if (_fromWorld == _toWorld || identities.Length == 0)
        {
            return;
        }

        for (int e = 0; e + size <= elements.Length; e += size)
        {
            foreach (int at in identities)
            {
                Span<byte> field = elements.Slice(e + at, sizeof(int));
                if (MemoryMarshal.Read<int>(field) == _fromWorld)
                {
                    MemoryMarshal.Write(field, in _toWorld);
                }
            }
        }
    }

    /// <summary>Checks that the whole body was read.</summary>
    public readonly void End()
    {
        if (Reading && _position != _input.Length)
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"The snapshot body has {_input.Length - _position} bytes after its last section (section {_tag}).");
        }
    }

    /// <summary>Largest accepted slot capacity: the world grows past its initial capacity by doubling.</summary>
    private const int MaxCapacity = 1 << 28;

    private void WriteShapes(ReadOnlySpan<ShapeDef> shapes)
    {
        int vertices = 0, triangles = 0, planes = 0, starts = 0, adjacency = 0, hulls = 0;
        int recordSize = Unsafe.SizeOf<ShapeRecord>();
        SectionHeader(recordSize, shapes.Length);
        // Records gathered in runs, so each run is one copy (and one hash append).
        Span<ShapeRecord> run = stackalloc ShapeRecord[64];
        int used = 0;
        for (int k = 0; k < shapes.Length; k++)
        {
            ShapeRecord r = ShapeRecord.From(shapes[k]);
            run[used++] = r;
            if (used == run.Length || k == shapes.Length - 1)
            {
                Emit(MemoryMarshal.AsBytes(run[..used]));
                used = 0;
            }

            vertices += r.Vertices;
            triangles += r.TriangleIndices;
            planes += r.Planes;
            starts += r.Kind == (int)ShapeKind.Hull ? r.Vertices + 1 : 0;
            adjacency += r.Adjacency;
            hulls += r.Kind == (int)ShapeKind.Hull ? 1 : 0;
        }

        SectionHeader(Unsafe.SizeOf<Vector3>(), vertices);
        for (int k = 0; k < shapes.Length && hulls > 0; k++)
        {
            if (shapes[k].Kind == ShapeKind.Hull && shapes[k].Hull is { } hull)
            {
                Emit(MemoryMarshal.AsBytes(hull.Vertices));
            }
        }

        SectionHeader(sizeof(int), triangles);
        for (int k = 0; k < shapes.Length && hulls > 0; k++)
        {
            if (shapes[k].Kind == ShapeKind.Hull && shapes[k].Hull is { } hull)
            {
                Emit(MemoryMarshal.AsBytes(hull.TriangleIndices));
            }
        }

        SectionHeader(Unsafe.SizeOf<Plane>(), planes);
        for (int k = 0; k < shapes.Length && hulls > 0; k++)
        {
            if (shapes[k].Kind == ShapeKind.Hull && shapes[k].Hull is { } hull)
            {
                Emit(MemoryMarshal.AsBytes(hull.FacePlanes));
            }
        }

        SectionHeader(sizeof(int), starts);
        for (int k = 0; k < shapes.Length && hulls > 0; k++)
        {
            if (shapes[k].Kind == ShapeKind.Hull && shapes[k].Hull is { } hull)
            {
                Emit(MemoryMarshal.AsBytes(hull.AdjacencyStarts));
            }
        }

        SectionHeader(sizeof(int), adjacency);
        for (int k = 0; k < shapes.Length && hulls > 0; k++)
        {
            if (shapes[k].Kind == ShapeKind.Hull && shapes[k].Hull is { } hull)
            {
                Emit(MemoryMarshal.AsBytes(hull.Adjacency));
            }
        }
    }

    private void Section<T>(int count, scoped ReadOnlySpan<byte> bytes)
        where T : unmanaged
    {
        SectionHeader(Unsafe.SizeOf<T>(), count);
        if (_mode == SnapshotMode.StateHash && PaddingMask<T>.HasPadding)
        {
            HashMasked(bytes, PaddingMask<T>.Tile);
            return;
        }

        Emit(bytes);
    }

    /// <summary>Emits a run of whole elements gathered in <paramref name="run"/>, its padding cleared first when hashing the state.</summary>
    private void EmitRun(scoped Span<byte> run, byte[] mask)
    {
        if (_mode == SnapshotMode.StateHash)
        {
            MaskInPlace(run, mask);
        }

        Emit(run);
    }

    /// <summary>Clears the padding of <paramref name="run"/> (whole elements, at most the tile) with the tiled <paramref name="mask"/>.</summary>
    private static void MaskInPlace(Span<byte> run, byte[] mask)
    {
        ref byte to = ref MemoryMarshal.GetReference(run);
        ref byte keep = ref MemoryMarshal.GetArrayDataReference(mask);
        int b = 0;
        for (; b + Vector256<byte>.Count <= run.Length; b += Vector256<byte>.Count)
        {
            (Vector256.LoadUnsafe(ref to, (nuint)b) & Vector256.LoadUnsafe(ref keep, (nuint)b)).StoreUnsafe(ref to, (nuint)b);
        }

        for (; b < run.Length; b++)
        {
            run[b] &= mask[b];
        }
    }

    /// <summary>Hashes <paramref name="bytes"/> (whole elements) with their padding cleared by the tiled <paramref name="mask"/>.</summary>
    private void HashMasked(scoped ReadOnlySpan<byte> bytes, byte[] mask)
    {
        Span<byte> buffer = stackalloc byte[mask.Length];
        while (bytes.Length > 0)
        {
            int n = Math.Min(mask.Length, bytes.Length);
            ref byte from = ref MemoryMarshal.GetReference(bytes);
            ref byte keep = ref MemoryMarshal.GetArrayDataReference(mask);
            ref byte to = ref MemoryMarshal.GetReference(buffer);
            int b = 0;
            for (; b + Vector256<byte>.Count <= n; b += Vector256<byte>.Count)
            {
                (Vector256.LoadUnsafe(ref from, (nuint)b) & Vector256.LoadUnsafe(ref keep, (nuint)b)).StoreUnsafe(ref to, (nuint)b);
            }

            for (; b < n; b++)
            {
                buffer[b] = (byte)(bytes[b] & mask[b]);
            }

            _hash.Append(buffer[..n]);
            _position += n;
            bytes = bytes[n..];
        }
    }

    private void SectionHeader(int elementSize, int count)
    {
        _tag++;
        if (_mode == SnapshotMode.Fingerprint)
        {
            Span<int> layout = [_tag, elementSize];
            _hash.Append(MemoryMarshal.AsBytes(layout));
            return;
        }

        Span<int> header = [_tag, elementSize, count];
        Emit(MemoryMarshal.AsBytes(header));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void Emit(scoped ReadOnlySpan<byte> bytes)
    {
        switch (_mode)
        {
            case SnapshotMode.Write:
                if (bytes.Length <= _output.Length - _position)
                {
                    bytes.CopyTo(_output[_position..]);
                }
                else
                {
                    _overflowed = true;
                }

                break;
            case SnapshotMode.StateHash:
                _hash.Append(bytes);
                break;
        }

        _position += bytes.Length;
    }

    /// <summary>Reads the next section header, checks its tag and element size, and returns its bytes.</summary>
    private ReadOnlySpan<byte> ReadSection(int elementSize, string name, out int count)
    {
        _tag++;
        if (_input.Length - _position < SnapshotFormat.SectionHeaderSize)
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"The snapshot body ends before section {_tag} ({name}).");
        }

        ReadOnlySpan<byte> header = _input[_position..];
        int tag = BinaryPrimitives.ReadInt32LittleEndian(header);
        int size = BinaryPrimitives.ReadInt32LittleEndian(header[4..]);
        count = BinaryPrimitives.ReadInt32LittleEndian(header[8..]);
        if (tag != _tag)
        {
            throw Malformed(name, $"has tag {tag}, expected {_tag}");
        }

        if (size != elementSize)
        {
            throw Malformed(name, $"has element size {size}, expected {elementSize}");
        }

        long bytes = (long)count * size;
        if (count < 0 || bytes > _input.Length - _position - SnapshotFormat.SectionHeaderSize)
        {
            throw Malformed(name, $"gives {count} elements of {size} bytes, more than the {_input.Length - _position - SnapshotFormat.SectionHeaderSize} bytes left");
        }

        _position += SnapshotFormat.SectionHeaderSize;
        ReadOnlySpan<byte> data = _input.Slice(_position, (int)bytes);
        _position += (int)bytes;
        return data;
    }

    private ReadOnlySpan<byte> ReadParts(int elementSize, long expected, string name, string part)
    {
        ReadOnlySpan<byte> bytes = ReadSection(elementSize, name, out int count);
        if (count != expected)
        {
            throw Malformed(name, $"has {count} {part}, its records give {expected}");
        }

        return bytes;
    }

    private readonly void CheckGroupCount(SnapshotGroup group, int count, string name)
    {
        int expected = _counts[(int)group];
        if (group != SnapshotGroup.None && expected >= 0 && count != expected)
        {
            throw Malformed(name, $"has {count} elements, its group's count is {expected}");
        }
    }

    /// <summary>
    /// Where the elements a restore must clear after the <paramref name="count"/> it read end: up to the count the
    /// target had before (slots past a high-water mark are zero in every world: storage starts zeroed, new slots are
    /// taken at the mark, and a restore clears what it gives back), or the whole array for a section without a count.
    /// Past a list's count (events, reports) nothing is read, so clearing up to the old count is enough there too.
    /// </summary>
    private readonly int StaleEnd(SnapshotGroup group, int count, int length)
    {
        int previous = _previousCounts[(int)group];
        return group == SnapshotGroup.None || previous < 0 ? length : Math.Clamp(previous, count, length);
    }

    /// <summary>The target array for <paramref name="count"/> restored elements: resized (exactly for the tree, to at least the group's capacity for slots).</summary>
    private readonly Span<T> Storage<T>(ref T[] array, int count, SnapshotGroup group)
    {
        if (group == SnapshotGroup.TreeNodes)
        {
            if (array.Length != count)
            {
                System.Array.Resize(ref array, count);
            }

            return array;
        }

        int need = Math.Max(count, _capacities[(int)group]);
        if (array.Length < need)
        {
            System.Array.Resize(ref array, need);
        }

        return array;
    }

    private readonly void CheckRecord(in ShapeRecord r, int index, string name)
    {
        bool ok = r.Kind switch
        {
            -1 => true,
            (int)ShapeKind.Sphere => Positive(r.Radius),
            (int)ShapeKind.Box => Positive(r.HalfExtents.X) && Positive(r.HalfExtents.Y) && Positive(r.HalfExtents.Z),
            (int)ShapeKind.Cylinder => Positive(r.Radius) && Positive(r.HalfLength) && (r.Sides == 0 || (r.Sides >= 3 && r.Sides <= 256)),
            (int)ShapeKind.Hull => r.Vertices >= 4 && r.TriangleIndices >= 12 && r.TriangleIndices % 3 == 0 && r.Planes >= 4 && r.Adjacency >= 0,
            _ => false,
        };
        if (!ok)
        {
            throw Malformed(name, $"element {index} is not a valid shape (kind {r.Kind})");
        }

        if (r.Kind != (int)ShapeKind.Hull && (r.Vertices | r.TriangleIndices | r.Planes | r.Adjacency) != 0)
        {
            throw Malformed(name, $"element {index} is not a hull but gives hull parts");
        }
    }

    private static bool SameRecord(in ShapeRecord a, in ShapeRecord b) =>
        MemoryMarshal.AsBytes(new ReadOnlySpan<ShapeRecord>(in a)).SequenceEqual(MemoryMarshal.AsBytes(new ReadOnlySpan<ShapeRecord>(in b)));

    private static bool Positive(float x) => x > 0f && float.IsFinite(x);

    private readonly SnapshotFormatException Malformed(string name, string what) =>
        new(SnapshotFault.Malformed, $"Snapshot section {_tag} ({name}) {what}.");

    /// <summary>One small int per <see cref="SnapshotGroup"/>.</summary>
    [InlineArray(16)]
    private struct GroupTable
    {
        private int _element;
    }
}
