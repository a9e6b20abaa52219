using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    private Slot[] _colliderSlots = null!;
    private ColliderState[] _colliders = null!;
    private int _colliderFree = -1;
    private int _colliderHighWater;
    private int _colliderCount;
    private int _kinematicMoving;
    private int[] _kinematic = new int[4];
    private int _kinematicCount;

    /// <summary>Number of live colliders.</summary>
    public int ColliderCount => _colliderCount;

    /// <summary>Adds a static or kinematic collider. Safe between steps and while reading <see cref="Events"/>.</summary>
    /// <exception cref="ArgumentException">The def is invalid; nothing is added.</exception>
    public ColliderId AddCollider(in ColliderDef def)
    {
        ThrowIfStepping(nameof(AddCollider));
        def.ThrowIfInvalid(nameof(def));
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
                Array.Resize(ref _colliderSlots, _colliderSlots.Length * 2);
                Array.Resize(ref _colliders, _colliders.Length * 2);
            }

            index = _colliderHighWater++;
        }

        ref Slot slot = ref _colliderSlots[index];
        slot.Alive = true;
        slot.NextFree = -1;
        _colliderCount++;
        _colliders[index] = new ColliderState
        {
            Kind = def.Kind,
            IsKinematic = def.IsKinematic,
            Position = def.Position,
            TargetPosition = def.Position,
            Orientation = def.Kind == ColliderKind.HalfSpace ? Quaternion.Identity : Quaternion.Normalize(def.Orientation),
            Normal = def.Normal,
            HalfExtents = def.HalfExtents,
            Hull = def.Hull,
            Shape = def.Kind == ColliderKind.Box ? ShapeDef.Box(def.HalfExtents) : def.Kind == ColliderKind.Hull ? ShapeDef.FromHull(def.Hull!) : default,
            UserTag = def.UserTag,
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

        return new ColliderId(index, slot.Generation);
    }

    /// <summary>
    /// Removes a collider. Bodies colliding with it finish their running collision (it has all it needs); pending
    /// contacts with it are dropped. Safe between steps and while reading <see cref="Events"/>.
    /// </summary>
    public void RemoveCollider(ColliderId collider)
    {
        ThrowIfStepping(nameof(RemoveCollider));
        int index = ResolveCollider(collider, nameof(collider));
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

        for (int i = 0; i < _bodyHighWater; i++)
        {
            if (_bodySlots[i].Alive && _pending[i].Count > 0)
            {
                _pending[i].RemoveCollider(collider);
            }
        }

        ref Slot slot = ref _colliderSlots[index];
        slot.Alive = false;
        slot.Generation++;
        slot.NextFree = _colliderFree;
        _colliderFree = index;
        _colliderCount--;
        _colliders[index] = default;
    }

    /// <summary>True when <paramref name="collider"/> refers to a live collider of this world.</summary>
    public bool IsValid(ColliderId collider)
    {
        int index = collider.Index;
        return !collider.IsNull && (uint)index < (uint)_colliderHighWater && _colliderSlots[index].Alive && _colliderSlots[index].Generation == collider.Generation;
    }

    /// <summary>
    /// Asks a kinematic collider to be at <paramref name="position"/> at the end of the next step. During the step it
    /// moves there in a straight line at constant velocity, which is the velocity bodies that hit it see.
    /// </summary>
    public void MoveKinematic(ColliderId collider, Vector3 position)
    {
        ThrowIfStepping(nameof(MoveKinematic));
        int index = ResolveCollider(collider, nameof(collider));
        Validate.Finite(position, nameof(position));
        ref ColliderState c = ref _colliders[index];
        if (!c.IsKinematic)
        {
            throw new ArgumentException($"{nameof(collider)} ({collider}) is static; only colliders created with IsKinematic = true can be moved.", nameof(collider));
        }

        c.TargetPosition = position;
        c.HasTarget = true;
    }

    /// <summary>The collider's position (centre, or a point on a half-space) at the current time.</summary>
    public Vector3 GetColliderPosition(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].Position;

    /// <summary>The collider's velocity over the last step (zero for static colliders).</summary>
    public Vector3 GetColliderVelocity(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].Velocity;

    /// <summary>The collider's kind.</summary>
    public ColliderKind GetColliderKind(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].Kind;

    /// <summary>The tag given in the collider's def.</summary>
    public int GetColliderUserTag(ColliderId collider) => _colliders[ResolveCollider(collider, nameof(collider))].UserTag;

    /// <summary>The live colliders, as a struct enumerable (no allocation).</summary>
    public ColliderEnumerable Colliders => new(this);

    private ColliderId ColliderHandle(int index) => new(index, _colliderSlots[index].Generation);

    private int ResolveCollider(ColliderId collider, string name)
    {
        int index = collider.Index;
        if (collider.IsNull)
        {
            throw new ArgumentException($"{name} is the null ColliderId (default); use a handle returned by AddCollider.", name);
        }

        if ((uint)index >= (uint)_colliderHighWater || !_colliderSlots[index].Alive || _colliderSlots[index].Generation != collider.Generation)
        {
            throw new ArgumentException($"{name} ({collider}) is stale: its collider was removed or it belongs to another world.", name);
        }

        return index;
    }

    private void AllocateColliders(int capacity)
    {
        _colliderSlots = new Slot[capacity];
        _colliders = new ColliderState[capacity];
    }

    /// <summary>Gives each moved kinematic collider its velocity for this step (only kinematic colliders are visited).</summary>
    private void BeginKinematicStep(float dt)
    {
        _kinematicMoving = 0;
        for (int k = 0; k < _kinematicCount; k++)
        {
            int i = _kinematic[k];
            ref ColliderState c = ref _colliders[i];
            c.Velocity = c.HasTarget ? (c.TargetPosition - c.Position) / dt : Vector3.Zero;
            if (c.HasTarget)
            {
                _kinematicMoving++;
                UpdateColliderProxy(i);
            }
        }
    }

    /// <summary>Puts each kinematic collider at its target.</summary>
    private void EndKinematicStep()
    {
        for (int k = 0; k < _kinematicCount; k++)
        {
            ref ColliderState c = ref _colliders[_kinematic[k]];
            if (c.HasTarget)
            {
                c.Position = c.TargetPosition;
                c.HasTarget = false;
            }
        }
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
