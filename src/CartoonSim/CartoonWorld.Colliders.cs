using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    private Slot[] _colliderSlots = null!;
    private ColliderState[] _colliders = null!;
    private ShapeDef[] _colliderShape = null!;
    private int _colliderFree = -1;
    private int _colliderHighWater;
    private int _colliderCount;
    private int[] _kinematic = new int[4];
    private int _kinematicCount;

    /// <summary>Number of live colliders.</summary>
    public int ColliderCount => _colliderCount;

    /// <summary>Adds a static or kinematic collider; a body it overlaps is pushed out (one colliding, resting or sliding leaves that contact at once, in free space). Safe between steps and while reading <see cref="Events"/>.</summary>
    /// <exception cref="ArgumentException">The def is invalid; nothing is added.</exception>
    public ColliderId AddCollider(in ColliderDef def)
    {
        ThrowIfStepping(nameof(AddCollider));
        NoteReachChange();
        def.ThrowIfInvalid(nameof(def));
        ValidatePosition(def.Position, "def.Position");
        if (_deformation == DeformationMode.Planar && def.Kind == ColliderKind.HalfSpace && def.Normal.Z != 0f)
        {
            throw new ArgumentOutOfRangeException("def.Normal", def.Normal, "def.Normal must have Z = 0 for Planar deformation (a tilted plane would push bodies out of the XY plane).");
        }

        int index;
        if (_colliderFree >= 0)
        {
            index = _colliderFree;
            _colliderFree = _colliderSlots[index].NextFree;
        }
        else
        {
            if (_colliderHighWater == _colliderSlots.Length)
            {
                int capacity = _colliderSlots.Length * 2;
                Array.Resize(ref _colliderSlots, capacity);
                Array.Resize(ref _colliders, capacity);
                Array.Resize(ref _colliderShape, capacity);
            }

            index = _colliderHighWater++;
        }

        ref Slot slot = ref _colliderSlots[index];
        slot.Alive = true;
        slot.NextFree = -1;
        _colliderCount++;
        ShapeDef shape = def.Kind == ColliderKind.Box ? ShapeDef.Box(def.HalfExtents) : def.Kind == ColliderKind.Hull ? ShapeDef.FromHull(def.Hull!) : default;
        _colliderShape[index] = shape;
        Quaternion orientation = def.Kind == ColliderKind.HalfSpace ? Quaternion.Identity : Quaternion.Normalize(def.Orientation);
        var position = new Double3(def.Position);
        _colliders[index] = new ColliderState
        {
            Kind = def.Kind,
            IsKinematic = def.IsKinematic,
            Position = position,
            Orientation = orientation,
            PreviousPosition = position,
            PreviousOrientation = orientation,
            TargetPosition = position,
            TargetOrientation = orientation,
            Normal = def.Normal,
            BoundingRadius = def.Kind == ColliderKind.HalfSpace ? 0f : ShapeSupport.BoundingRadius(shape),
            UserTag = def.UserTag,
            Filter = def.Filter,
            Proxy = -1,
        };
        InsertColliderProxy(index);
        if (def.IsKinematic)
        {
            if (_kinematicCount == _kinematic.Length)
            {
                Array.Resize(ref _kinematic, _kinematic.Length * 2);
            }

            _kinematic[_kinematicCount++] = index;
        }

        // A new collider can be in the way of any body: every clearance is void, and bodies it overlaps are pushed out.
        InvalidateClearances(depenetrate: true);
        ReleaseOverlappedContacts(index);
        return new ColliderId(index, slot.Generation, _worldId);
    }

    /// <summary>
    /// Bodies in a collision, at rest or sliding that collider <paramref name="c"/>, just added, overlaps in their current
    /// (squashed) pose by more than the contact slack leave that contact: each goes on in free space with the velocity it
    /// has and is pushed out at once, as a body the game moves is (model.md, "Decision (added collider)"). Kept in its
    /// contact it stays inside: a collision meets the new collider only as a pending plane, found already penetrated, and
    /// a cylinder squashing up onto a hull with a box added under it, that plane facing the primary head-on, was held
    /// 0.15 m inside the box and pressed 0.40 m into it as it un-squashed (soak world 4Fcc85smWAK1).
    /// </summary>
    private void ReleaseOverlappedContacts(int c)
    {
        bool halfSpace = _colliders[c].Kind == ColliderKind.HalfSpace;
        for (int i = 0; i < _bodyHighWater; i++)
        {
            if (!_bodySlots[i].Alive || _body[i].Mode == BodyMode.FreeSpace || IsDrivenIndex(i) || !Touches(i, c))
            {
                continue;
            }

            var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            if (!halfSpace && !LocalBounds(i, pose).Overlaps(_colliders[c].Bounds))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, ClockOf(i), out _, out _);
            if (d < -TimeOfImpact.Slack)
            {
                ReleaseToFreeSpace(i, VelocityOf(i), wake: true);
                PushOutNow(i);
            }
        }
    }

    /// <summary>
    /// Removes a collider. Nothing rests, slides or lands on it from then on: a body resting or sliding on it goes on in
    /// free space (falls) with the velocity it has; a body colliding with it finishes its running collision against
    /// the plane where it was, moving on as it last moved, and then leaves in free space (never resting or sliding
    /// there); a contact queued against it holds the body out of that plane until the collision ends and is then
    /// dropped. Safe between steps and while reading <see cref="Events"/>.
    /// </summary>
    public void RemoveCollider(ColliderId collider)
    {
        ThrowIfStepping(nameof(RemoveCollider));
        NoteReachChange();
        int index = ResolveCollider(collider, nameof(collider));
        // Contacts that play on against it go on in the frame it had when removed, at its velocity then (model.md,
        // "Decision (removed collider)"), from each body's own clock (a lagging body's state is behind the world's).
        // Dropped at once, a queued plane that was pushing the body let it jump back 1 cm in a millisecond.
        for (int i = 0; i < _bodyHighWater; i++)
        {
            if (!_bodySlots[i].Alive)
            {
                continue;
            }

            double clock = ClockOf(i);
            if (_body[i].Mode == BodyMode.Collision && IsColliderSurface(_collision[i].Surface, index))
            {
                Freeze(ref _collision[i].Surface, clock);
            }

            if (_pending[i].Count > 0)
            {
                FreezePendingCollider(i, index, clock);
            }

            if (_lift[i].Active && IsColliderSurface(_lift[i].Surface, index))
            {
                // Nothing is left to hold the body out of: it flies on from where the lift holds it now (its stored,
                // lifted centre), not from the unlifted path below it.
                _lift[i].Active = false;
                RebaseFree(i, clock);
            }
        }

        RemoveColliderProxy(index);
        if (_colliders[index].IsKinematic)
        {
            for (int k = 0; k < _kinematicCount; k++)
            {
                if (_kinematic[k] == index)
                {
                    _kinematic[k] = _kinematic[--_kinematicCount];
                    break;
                }
            }
        }

        ref Slot slot = ref _colliderSlots[index];
        slot.Alive = false;
        slot.Generation++;
        slot.NextFree = _colliderFree;
        _colliderFree = index;
        _colliderCount--;
        _colliders[index] = default;
        _colliderShape[index] = default;
    }

    /// <summary>True when <paramref name="collider"/> refers to a live collider of this world.</summary>
    public bool IsValid(ColliderId collider)
    {
        int index = collider.Index;
        return !collider.IsNull && collider.World == _worldId && (uint)index < (uint)_colliderHighWater && _colliderSlots[index].Alive && _colliderSlots[index].Generation == collider.Generation;
    }

    /// <summary>
    /// Asks a kinematic collider to be at <paramref name="position"/> at the end of the next step. During the step it
    /// moves there in a straight line at constant velocity, which is the velocity bodies that hit it see.
    /// </summary>
    public void MoveKinematic(ColliderId collider, Vector3 position)
    {
        ThrowIfStepping(nameof(MoveKinematic));
        NoteReachChange();
        int index = ResolveKinematic(collider, nameof(collider));
        ValidatePosition(position, nameof(position));
        ref ColliderState c = ref _colliders[index];
        c.TargetPosition = new Double3(position);
        c.TargetOrientation = c.Orientation;
        c.Drive = KinematicDrive.Target;
    }

    /// <summary>
    /// Asks a kinematic box or hull to be at <paramref name="position"/> with <paramref name="orientation"/> at the end of
    /// the next step: it moves and turns there at constant linear and angular velocity (the shorter way round).
    /// </summary>
    public void MoveKinematic(ColliderId collider, Vector3 position, Quaternion orientation)
    {
        ThrowIfStepping(nameof(MoveKinematic));
        NoteReachChange();
        int index = ResolveKinematic(collider, nameof(collider));
        ValidatePosition(position, nameof(position));
        Validate.UnitQuaternion(orientation, nameof(orientation));
        ref ColliderState c = ref _colliders[index];
        if (c.Kind == ColliderKind.HalfSpace && Quaternion.Normalize(orientation) != Quaternion.Identity)
        {
            throw new ArgumentException($"{nameof(orientation)} must be the identity for a half-space ({collider}): half-spaces move but do not turn.", nameof(orientation));
        }

        c.TargetPosition = new Double3(position);
        c.TargetOrientation = Quaternion.Normalize(orientation);
        c.Drive = KinematicDrive.Target;
    }

    /// <summary>
    /// Drives a kinematic collider at a constant linear and angular velocity (world frame; m/s up to <see cref="MaxSpeed"/>,
    /// rad/s up to <see cref="MaxAngularSpeed"/>) from the next step on, until changed: the way to move one that every
    /// sub-step of a fixed-step loop sees alike. Half-spaces cannot turn.
    /// </summary>
    public void SetKinematicVelocity(ColliderId collider, Vector3 linearVelocity, Vector3 angularVelocity)
    {
        ThrowIfStepping(nameof(SetKinematicVelocity));
        NoteReachChange();
        int index = ResolveKinematic(collider, nameof(collider));
        ValidateVelocity(linearVelocity, nameof(linearVelocity));
        Validate.Finite(angularVelocity, nameof(angularVelocity));
        if (!(angularVelocity.Length() <= MaxAngularSpeed))
        {
            throw new ArgumentOutOfRangeException(nameof(angularVelocity), angularVelocity, $"{nameof(angularVelocity)} must have a magnitude of at most {MaxAngularSpeed} rad/s.");
        }

        ref ColliderState c = ref _colliders[index];
        if (c.Kind == ColliderKind.HalfSpace && angularVelocity != Vector3.Zero)
        {
            throw new ArgumentException($"{nameof(angularVelocity)} must be zero for a half-space ({collider}): half-spaces move but do not turn.", nameof(angularVelocity));
        }

        if (_deformation == DeformationMode.Planar && (linearVelocity.Z != 0f || angularVelocity.X != 0f || angularVelocity.Y != 0f))
        {
            throw new ArgumentOutOfRangeException(nameof(angularVelocity), angularVelocity, "A kinematic collider of a Planar world must move in the XY plane and turn about Z.");
        }

        c.DriveLinearVelocity = linearVelocity;
        c.DriveAngularVelocity = angularVelocity;
        c.Drive = linearVelocity == Vector3.Zero && angularVelocity == Vector3.Zero ? KinematicDrive.None : KinematicDrive.Velocity;
    }

    /// <summary>The collider's position (centre, or a point on a half-space) at the current time.</summary>
    public Vector3 GetColliderPosition(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].Position.ToVector3();

    /// <summary>The collider's pose at the current time.</summary>
    public ColliderPose GetColliderPose(ColliderId collider)
    {
        ref readonly ColliderState c = ref _colliders[ResolveCollider(collider, nameof(collider))];
        return new ColliderPose(c.Position.ToVector3(), c.Orientation);
    }

    /// <summary>The collider's pose at any <paramref name="time"/> inside the last step, for interpolated drawing.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="time"/> is outside [<see cref="PreviousTime"/>, <see cref="Time"/>].</exception>
    public ColliderPose GetColliderPose(ColliderId collider, double time)
    {
        int index = ResolveCollider(collider, nameof(collider));
        CheckRenderTime(time, nameof(time));
        ColliderPoseAt(index, time, out Double3 position, out Quaternion orientation);
        return new ColliderPose(position.ToVector3(), orientation);
    }

    /// <summary>The collider's velocity over the last step (zero for static colliders).</summary>
    public Vector3 GetColliderVelocity(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].LinearVelocity;

    /// <summary>The collider's angular velocity over the last step (rad/s, world; zero unless it turns).</summary>
    public Vector3 GetColliderAngularVelocity(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].AngularVelocity;

    /// <summary>The collider's kind.</summary>
    public ColliderKind GetColliderKind(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].Kind;

    /// <summary>The tag given in the collider's def.</summary>
    public int GetColliderUserTag(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].UserTag;

    /// <summary>The live colliders, as a struct enumerable (no allocation).</summary>
    public ColliderEnumerable Colliders => new(this);

    private ColliderId ColliderHandle(int index) => index < 0 ? default : new(index, _colliderSlots[index].Generation, _worldId);

    private int ResolveCollider(ColliderId collider, string name)
    {
        int index = collider.Index;
        if (collider.IsNull)
        {
            throw new ArgumentException($"{name} is the null ColliderId (default); use a handle returned by AddCollider.", name);
        }

        if (collider.World != _worldId)
        {
            throw new ArgumentException($"{name} ({collider}) belongs to another world.", name);
        }

        if ((uint)index >= (uint)_colliderHighWater || !_colliderSlots[index].Alive || _colliderSlots[index].Generation != collider.Generation)
        {
            throw new ArgumentException($"{name} ({collider}) is stale: its collider was removed.", name);
        }

        return index;
    }

    private int ResolveKinematic(ColliderId collider, string name)
    {
        int index = ResolveCollider(collider, name);
        if (!_colliders[index].IsKinematic)
        {
            throw new ArgumentException($"{name} ({collider}) is static; only colliders created with IsKinematic = true can be moved.", name);
        }

        return index;
    }

    private void AllocateColliders(int capacity)
    {
        _colliderSlots = new Slot[capacity];
        _colliders = new ColliderState[capacity];
        _colliderShape = new ShapeDef[capacity];
    }

    /// <summary>A struct enumerable over the live colliders of a world.</summary>
    public readonly struct ColliderEnumerable
    {
        private readonly CartoonWorld _world;

        internal ColliderEnumerable(CartoonWorld world) => _world = world;

        /// <summary>Gets the enumerator.</summary>
        public ColliderEnumerator GetEnumerator() => new(_world);
    }

    /// <summary>Enumerates live colliders in slot order.</summary>
    public struct ColliderEnumerator
    {
        private readonly CartoonWorld _world;
        private int _index;

        internal ColliderEnumerator(CartoonWorld world)
        {
            _world = world;
            _index = -1;
        }

        /// <summary>The current collider.</summary>
        public readonly ColliderId Current => _world.ColliderHandle(_index);

        /// <summary>Advances to the next live collider.</summary>
        public bool MoveNext() => Slot.MoveToNextLive(_world._colliderSlots, _world._colliderHighWater, ref _index);
    }
}
