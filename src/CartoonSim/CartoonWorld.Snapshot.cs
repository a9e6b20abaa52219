using System;
using System.Buffers;
using CartoonSim.Snapshots;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Snapshots of the running world (docs/snapshot-format.md): the complete state, written into the caller's buffer
/// without allocating, restored bit for bit, and hashed. Continuing a restored world gives exactly the poses and events
/// the original gives, on the same build and CPU.
/// </summary>
public sealed partial class CartoonWorld
{
    private static ulong s_fingerprint;

    /// <summary>
    /// Lists every field of the world's state, once: each call is one section of the snapshot, and the same list
    /// measures, writes, hashes, validates and reads it. A new field of the state is one more line here (and a new struct
    /// field in an array listed here needs nothing: arrays are copied as their bytes, and the fingerprint changes). A
    /// per-body component only some bodies hold is a <c>Components</c> line with a rule (Snapshots/ComponentRules.cs)
    /// naming its holders; it must be a component no code reads for a body that does not hold it.
    /// </summary>
    private void VisitState(ref SnapshotCursor s)
    {
        // Settings fixed at creation (must match the target world).
        s.Fixed((int)_deformation, "Deformation");
        s.Fixed(_maxEventsPerBodyPerStep, "MaxEventsPerBodyPerStep");

        // World scalars.
        s.Identity(ref _worldId);
        s.Value(ref _gravity);
        if (s.Validating)
        {
            SnapshotValues.Scalar(s.Last<System.Numerics.Vector3>(), nameof(_gravity));
        }

        s.Bounded(ref _time, 0d, double.MaxValue);
        s.Bounded(ref _previousTime, 0d, double.MaxValue);
        s.Bounded(ref _stepCount, 0L, long.MaxValue);
        s.Bounded(ref _stepStart, 0d, double.MaxValue);
        s.Bounded(ref _stepDt, 0f, float.MaxValue);
        s.Value(ref _kinematicMoving);
        s.Value(ref _colliderEpoch);
        s.Value(ref _bodyContacts);

        // Bodies: slots, the structure-of-arrays state, the components.
        s.Capacity(_bodySlots.Length, SnapshotGroup.Bodies);
        s.Count(ref _bodyHighWater, SnapshotGroup.Bodies);
        int bodyFree = s.Bounded(ref _bodyFree, -1, int.MaxValue);
        int bodyCount = s.Bounded(ref _bodyCount, 0, int.MaxValue);
        int n = _bodyHighWater;
        ReadOnlySpan<Slot> bodySlots = s.Array(ref _bodySlots, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> ox = s.Array(ref _ox, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> oy = s.Array(ref _oy, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> oz = s.Array(ref _oz, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> ovx = s.Array(ref _ovx, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> ovy = s.Array(ref _ovy, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> ovz = s.Array(ref _ovz, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> ot = s.Array(ref _ot, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> cx = s.Array(ref _cx, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> cy = s.Array(ref _cy, n, SnapshotGroup.Bodies);
        ReadOnlySpan<double> cz = s.Array(ref _cz, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> vx = s.Array(ref _vx, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> vy = s.Array(ref _vy, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> vz = s.Array(ref _vz, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> qx = s.Array(ref _qx, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> qy = s.Array(ref _qy, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> qz = s.Array(ref _qz, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> qw = s.Array(ref _qw, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> stretch = s.Array(ref _stretch, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> sign = s.Array(ref _sign, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> maxStretch = s.Array(ref _maxStretch, n, SnapshotGroup.Bodies);
        ReadOnlySpan<float> stretchRate = s.Array(ref _stretchRate, n, SnapshotGroup.Bodies);
        s.Array(ref _clearUntil, n, SnapshotGroup.Bodies);
        ReadOnlySpan<BodyState> bodies = s.Array(ref _body, n, SnapshotGroup.Bodies);
        if (s.Validating)
        {
            // The snapshot's own values, before anything is read (docs/snapshot-format.md, "What Restore rejects").
            SnapshotValues.Slots(bodySlots, bodyFree, bodyCount, nameof(_bodySlots), "body");
            SnapshotValues.Finite(ox, bodySlots, nameof(_ox));
            SnapshotValues.Finite(oy, bodySlots, nameof(_oy));
            SnapshotValues.Finite(oz, bodySlots, nameof(_oz));
            SnapshotValues.Finite(ovx, bodySlots, nameof(_ovx));
            SnapshotValues.Finite(ovy, bodySlots, nameof(_ovy));
            SnapshotValues.Finite(ovz, bodySlots, nameof(_ovz));
            SnapshotValues.Finite(ot, bodySlots, nameof(_ot));
            SnapshotValues.Finite(cx, bodySlots, nameof(_cx));
            SnapshotValues.Finite(cy, bodySlots, nameof(_cy));
            SnapshotValues.Finite(cz, bodySlots, nameof(_cz));
            SnapshotValues.Finite(vx, bodySlots, nameof(_vx));
            SnapshotValues.Finite(vy, bodySlots, nameof(_vy));
            SnapshotValues.Finite(vz, bodySlots, nameof(_vz));
            SnapshotValues.Unit(qx, qy, qz, qw, bodySlots, "_qx.._qw (orientation)");
            SnapshotValues.InRange(stretch, bodySlots, CartoonStyle.MinSquashLimit, CartoonStyle.MaxStretchLimit, nameof(_stretch));
            SnapshotValues.Signs(sign, bodySlots, nameof(_sign));
            SnapshotValues.InRange(maxStretch, bodySlots, 0f, CartoonStyle.MaxStretchLimit, nameof(_maxStretch));
            SnapshotValues.InRange(stretchRate, bodySlots, 0f, 1000f, nameof(_stretchRate));
            // Field names in the messages: _body.Mass, _body.Style.Restitution, _colliders.Position...
            SnapshotValues.Bodies(bodies, bodySlots);
        }

        s.Shapes(ref _shape, n, SnapshotGroup.Bodies);
        // Mode components: stored only for the bodies that hold them (a free body has no collision, rest or slide
        // record); the bodies' cold state, just visited, says which.
        s.Components<CollisionState, InCollision>(ref _collision, bodies, SnapshotGroup.Bodies);
        s.Components<PendingContacts, Queued>(ref _pending, bodies, SnapshotGroup.Bodies);
        s.Components<RestState, AtRest>(ref _rest, bodies, SnapshotGroup.Bodies);
        s.Components<LiftState, Lifted>(ref _lift, bodies, SnapshotGroup.Bodies);
        s.Components<RelaxState, Relaxing>(ref _relax, bodies, SnapshotGroup.Bodies);
        s.Components<SlideState, Sliding>(ref _slide, bodies, SnapshotGroup.Bodies);
        s.Array(ref _previous, n, SnapshotGroup.Bodies);
        // Driven components, stored for driven bodies only; the host's state and the shape rotations are arrays of their own.
        s.Components<DrivenState, Driven<DrivenState>>(ref _driven, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostX, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostY, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostZ, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostVx, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostVy, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostVz, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostQx, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostQy, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostQz, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _hostQw, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _shapeQx, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _shapeQy, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _shapeQz, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _shapeQw, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _previousShapeQx, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _previousShapeQy, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _previousShapeQz, bodies, SnapshotGroup.None);
        s.Components<float, Driven<float>>(ref _previousShapeQw, bodies, SnapshotGroup.None);
        s.Components<byte, Driven<byte>>(ref _drivenFlight, bodies, SnapshotGroup.None);

        // Body pairs switched off by the game (the broadphase's order and islands are rebuilt every step and never
        // change a result: islands and their pairs are laid out in slot order; the island loop's queue, pair results
        // and held support frames, CartoonWorld.SupportFrameJump.cs, are reset as each island starts and hold nothing
        // between steps).
        s.Count(ref _pairOptOutCount, SnapshotGroup.BodyPairs);
        s.Array(ref _pairOptOuts, _pairOptOutCount, SnapshotGroup.BodyPairs);

        // Colliders: slots, state and shapes, the kinematic and half-space lists, the broadphase tree.
        s.Capacity(_colliderSlots.Length, SnapshotGroup.Colliders);
        s.Count(ref _colliderHighWater, SnapshotGroup.Colliders);
        int colliderFree = s.Bounded(ref _colliderFree, -1, int.MaxValue);
        int colliderCount = s.Bounded(ref _colliderCount, 0, int.MaxValue);
        int m = _colliderHighWater;
        ReadOnlySpan<Slot> colliderSlots = s.Array(ref _colliderSlots, m, SnapshotGroup.Colliders);
        ReadOnlySpan<ColliderState> colliders = s.Array(ref _colliders, m, SnapshotGroup.Colliders);
        if (s.Validating)
        {
            SnapshotValues.Slots(colliderSlots, colliderFree, colliderCount, nameof(_colliderSlots), "collider");
            SnapshotValues.Colliders(colliders, colliderSlots);
        }

        s.Shapes(ref _colliderShape, m, SnapshotGroup.Colliders);
        s.Count(ref _kinematicCount, SnapshotGroup.Kinematics);
        s.Array(ref _kinematic, _kinematicCount, SnapshotGroup.Kinematics);
        s.Count(ref _halfSpaceCount, SnapshotGroup.HalfSpaces);
        s.Array(ref _halfSpaces, _halfSpaceCount, SnapshotGroup.HalfSpaces);
        _tree.VisitState(ref s);

        // What waits for the next step, and what the last step reported.
        _reports.VisitState(ref s);
        s.Count(ref _lateCount, SnapshotGroup.LateEvents);
        s.Array(ref _lateEvents, _lateCount, SnapshotGroup.LateEvents);
        s.Count(ref _eventCount, SnapshotGroup.Events);
        s.Array(ref _events, _eventCount, SnapshotGroup.Events);
        s.End();
    }

    /// <summary>Bytes <see cref="WriteSnapshot(Span{byte})"/> needs for the world as it is now (allocates nothing).</summary>
    public int GetSnapshotSize()
    {
        ThrowIfStepping(nameof(GetSnapshotSize));
        ThrowIfBigEndian();
        var s = SnapshotCursor.Measure();
        VisitState(ref s);
        return SnapshotFormat.HeaderSize + s.Position;
    }

    /// <summary>
    /// Writes the world's complete running state into <paramref name="destination"/> and returns the bytes written
    /// (<see cref="GetSnapshotSize"/>). Allocates nothing. Restore it with <see cref="Restore"/> or <see cref="FromSnapshot"/>.
    /// </summary>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <see cref="GetSnapshotSize"/> (its contents are then unspecified).</exception>
    public int WriteSnapshot(Span<byte> destination)
    {
        ThrowIfStepping(nameof(WriteSnapshot));
        ThrowIfBigEndian();
        // One pass: the body is written as far as it fits, then measured on (no separate measuring pass).
        var s = SnapshotCursor.Write(destination.Length > SnapshotFormat.HeaderSize ? destination[SnapshotFormat.HeaderSize..] : default);
        VisitState(ref s);
        int size = SnapshotFormat.HeaderSize + s.Position;
        if (s.Overflowed || destination.Length < size)
        {
            throw new ArgumentException($"destination must hold at least {size} bytes (GetSnapshotSize()); got {destination.Length}. Its contents are unspecified now.", nameof(destination));
        }

        // The checksum in one piece over the written body (faster than hashing section by section on the way).
        ulong checksum = StateHasher.Hash(destination[SnapshotFormat.HeaderSize..size], SnapshotFormat.ChecksumSeed);
        SnapshotFormat.WriteHeader(destination, size, LayoutFingerprint(), checksum);
        return size;
    }

    /// <summary>Writes the world's complete running state into <paramref name="writer"/> (one span of <see cref="GetSnapshotSize"/> bytes) and returns its length.</summary>
    /// <exception cref="ArgumentNullException"><paramref name="writer"/> is null.</exception>
    public int WriteSnapshot(IBufferWriter<byte> writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        int size = GetSnapshotSize();
        int written = WriteSnapshot(writer.GetSpan(size));
        writer.Advance(written);
        return written;
    }

    /// <summary>
    /// Replaces this world's state by the snapshot's: bodies, colliders, time, handle slots and generations, queued reports
    /// and the last step's events. The world keeps its identity: a handle of the snapshot's world with the same slot and
    /// generation is valid here only when the snapshot was taken of this world (rollback); a scene rebuilt in the same
    /// order gets the same slots, so its new handles name the restored bodies. The buffer is checked completely before anything
    /// changes. Allocates nothing when the world already has room (restoring a snapshot of this same world, as rollback
    /// does). <see cref="ImpactResponse"/> and <see cref="WorkerCount"/> are this world's own and are kept.
    /// </summary>
    /// <exception cref="SnapshotFormatException">The buffer is truncated, corrupted, of another version or build, not a snapshot, or of a world with another deformation mode or event budget; this world is unchanged.</exception>
    /// <exception cref="InvalidOperationException">Called while <see cref="Step(float)"/> is running.</exception>
    public void Restore(ReadOnlySpan<byte> snapshot)
    {
        ThrowIfStepping(nameof(Restore));
        ThrowIfBigEndian();
        ReadOnlySpan<byte> body = SnapshotFormat.CheckHeader(snapshot, LayoutFingerprint());
        var check = SnapshotCursor.Validate(body);
        VisitState(ref check);
        // Only a snapshot that passed every check changes anything (a rejected call leaves the world as it was).
        NoteReachChange();
        var read = SnapshotCursor.Read(body, adoptIdentity: false);
        VisitState(ref read);
        ClearStaleDrivenFlags();
        NoteRestoredQueues();
        ForgetReachProofs();
    }

    /// <summary>
    /// After a read: the driven flag byte of a slot that holds no driven body is zero (the pass and the handle checks read
    /// it), though the snapshot stores the bytes of driven bodies only and this world's other bytes may be stale.
    /// </summary>
    private void ClearStaleDrivenFlags()
    {
        for (int i = 0; i < _drivenFlight.Length; i++)
        {
            if (i >= _bodyHighWater || (_body[i].Flags & BodyFlags.Driven) == 0)
            {
                _drivenFlight[i] = 0;
            }
        }
    }

    /// <summary>Restores <paramref name="snapshot"/> and takes the snapshot's identity, so the original world's handles work here.</summary>
    private void RestoreAdopting(ReadOnlySpan<byte> snapshot)
    {
        ReadOnlySpan<byte> body = SnapshotFormat.CheckHeader(snapshot, LayoutFingerprint());
        var check = SnapshotCursor.Validate(body);
        VisitState(ref check);
        var read = SnapshotCursor.Read(body, adoptIdentity: true);
        VisitState(ref read);
        ClearStaleDrivenFlags();
        NoteRestoredQueues();
        ForgetReachProofs();
    }

    /// <summary>
    /// Creates a world from a snapshot (its settings and state) that steps with <paramref name="workerCount"/> threads. The
    /// new world takes the snapshot's identity: the original world's handles are valid in it (both worlds accept them).
    /// </summary>
    /// <exception cref="SnapshotFormatException">The buffer is not a valid snapshot of this build.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="workerCount"/> is not in [1, 64].</exception>
    public static CartoonWorld FromSnapshot(ReadOnlySpan<byte> snapshot, int workerCount = 1)
    {
        if (workerCount < 1 || workerCount > 64)
        {
            throw new ArgumentOutOfRangeException(nameof(workerCount), workerCount, "workerCount must be in [1, 64].");
        }

        ReadOnlySpan<byte> body = SnapshotFormat.CheckHeader(snapshot, LayoutFingerprint());
        var s = SnapshotCursor.Validate(body);
        int deformation = s.ReadFixed("Deformation");
        int budget = s.ReadFixed("MaxEventsPerBodyPerStep");
        if ((deformation != (int)DeformationMode.Volume && deformation != (int)DeformationMode.Planar) || budget < 1 || budget > 100_000)
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"The snapshot's settings are out of range (Deformation {deformation}, MaxEventsPerBodyPerStep {budget}).");
        }

        var world = new CartoonWorld(new WorldDef
        {
            Deformation = (DeformationMode)deformation,
            MaxEventsPerBodyPerStep = budget,
            WorkerCount = workerCount,
            Gravity = System.Numerics.Vector3.Zero,
            BodyCapacity = 1,
            ColliderCapacity = 1,
            EventCapacity = 1,
        });
        world.RestoreAdopting(snapshot);
        return world;
    }

    /// <summary>
    /// A 64-bit hash of the world's complete state (every byte a snapshot stores except capacities, padding and the
    /// world's identity, so two worlds in the same state hash alike), computed without allocating: equal states give equal hashes, and a restored world hashes as the original. Compare hashes across
    /// machines only under the conditions in docs/snapshot-format.md (same build, same CPU features).
    /// </summary>
    public ulong ComputeStateHash()
    {
        ThrowIfStepping(nameof(ComputeStateHash));
        var s = SnapshotCursor.StateHash();
        VisitState(ref s);
        return s.Hash;
    }

    /// <summary>The format stores elements as their in-memory bytes and says they are little-endian: no snapshots elsewhere.</summary>
    private static void ThrowIfBigEndian()
    {
        if (!BitConverter.IsLittleEndian)
        {
            throw new PlatformNotSupportedException("Snapshots are little-endian and are only written and read on little-endian machines.");
        }
    }

    /// <summary>The layout fingerprint of this build: the element size of every section, hashed (computed once).</summary>
    private static ulong LayoutFingerprint()
    {
        ulong f = s_fingerprint;
        if (f == 0)
        {
            var world = new CartoonWorld(new WorldDef { BodyCapacity = 1, ColliderCapacity = 1, EventCapacity = 1 });
            var s = SnapshotCursor.Fingerprint();
            world.VisitState(ref s);
            f = s.Hash | 1;
            s_fingerprint = f;
        }

        return f;
    }
}
