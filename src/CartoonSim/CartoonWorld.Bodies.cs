using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>Number of live bodies.</summary>
    public int BodyCount => _bodyCount;

    /// <summary>The live bodies, as a struct enumerable (no allocation); do not create or destroy bodies while enumerating.</summary>
    public BodyEnumerable Bodies => new(this);

    /// <summary>Creates a body from <paramref name="def"/>; it starts in free space at the current world time.</summary>
    /// <exception cref="ArgumentException">A def value is invalid; nothing is created.</exception>
    public BodyId CreateBody(in BodyDef def)
    {
        ThrowIfStepping(nameof(CreateBody));
        NoteReachChange();
        ValidateBodyDef(def);
        int index;
        if (_bodyFree >= 0)
        {
            index = _bodyFree;
            _bodyFree = _bodySlots[index].NextFree;
        }
        else
        {
            if (_bodyHighWater == _bodySlots.Length)
            {
                GrowBodies(_bodySlots.Length * 2);
            }

            index = _bodyHighWater++;
        }

        ref Slot slot = ref _bodySlots[index];
        slot.Alive = true;
        slot.NextFree = -1;
        _bodyCount++;

        ShapeDef shape = def.Shape;
        float mass = def.Mass > 0f ? def.Mass : def.Density * ShapeSupport.Volume(shape);
        _shape[index] = shape;
        _body[index] = new BodyState
        {
            Mode = BodyMode.FreeSpace,
            Flags = BodyFlags.Depenetrate,
            Style = def.Style,
            Extent = ShapeSupport.PrincipalExtent(shape),
            BoundingRadius = ShapeSupport.BoundingRadius(shape),
            Mass = mass,
            InverseMass = mass > 0f ? 1f / mass : 0f,
            Filter = def.Filter,
            UserTag = def.UserTag,
        };
        _collision[index] = default;
        _pending[index].Clear();
        _rest[index] = default;
        _lift[index] = default;
        _relax[index] = default;
        _maxStretch[index] = def.Style.MaxStretch;
        _stretchRate[index] = def.Style.StretchRate;
        SetCenter(index, new Double3(def.Position));
        SetVelocityState(index, def.Velocity);
        StartSegment(index, _time);
        Quaternion q = Quaternion.Normalize(def.Orientation);
        float sign = 1f;
        Alignment.AlignForStart(ref q, ref sign, def.Velocity, _gravity);
        SetOrientation(index, q);
        _sign[index] = sign;
        _stretch[index] = Stretch.FreeSpace(def.Velocity.Length(), def.Style);
        _clearUntil[index] = double.NegativeInfinity;
        _reachProof[index] = default;
        _previous[index] = new PoseSample { Center = CenterOf(index), Orientation = q, Stretch = _stretch[index], Mode = BodyMode.FreeSpace };
        return Handle(index);
    }

    /// <summary>Destroys a body; its handle (and every copy of it) becomes stale.</summary>
    /// <exception cref="ArgumentException">The handle is null, stale or of another world.</exception>
    public void DestroyBody(BodyId body)
    {
        ThrowIfStepping(nameof(DestroyBody));
        NoteReachChange();
        int index = Resolve(body, nameof(body));
        ref Slot slot = ref _bodySlots[index];
        slot.Alive = false;
        slot.Generation++;
        slot.NextFree = _bodyFree;
        _bodyFree = index;
        _bodyCount--;
        _shape[index] = default;
        _body[index] = default;
        _clearUntil[index] = double.NegativeInfinity;
        if (index < _drivenFlight.Length)
        {
            _drivenFlight[index] = 0; // out of the driven pass
        }
        DropPairOptOuts(index);
    }

    /// <summary>True when <paramref name="body"/> refers to a live body of this world.</summary>
    public bool IsValid(BodyId body)
    {
        int index = body.Index;
        return !body.IsNull && body.World == _worldId && (uint)index < (uint)_bodyHighWater && _bodySlots[index].Alive && _bodySlots[index].Generation == body.Generation;
    }

    /// <summary>The body's pose at the current world time.</summary>
    public BodyPose GetPose(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        if (IsDrivenIndex(i))
        {
            return DrivenPose(i);
        }

        return new BodyPose(PublishedCenter(i), OrientationOf(i), _stretch[i], _body[i].Mode, _deformation);
    }

    /// <summary>The motion component: centre and velocity at the current time (velocity is the outgoing one during a collision).</summary>
    public BodyMotion GetMotion(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        return new BodyMotion(PublishedCenter(i), VelocityOf(i));
    }

    /// <summary>The deformation component: stretch, deformation frame and forward sign.</summary>
    public BodyDeformation GetDeformation(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        return new BodyDeformation(_stretch[i], OrientationOf(i), _sign[i]);
    }

    /// <summary>The body's mode.</summary>
    public BodyMode GetMode(BodyId body) => _body[Resolve(body, nameof(body))].Mode;

    /// <summary>The body's style.</summary>
    public CartoonStyle GetStyle(BodyId body) => _body[Resolve(body, nameof(body))].Style;

    /// <summary>The body's rest shape.</summary>
    public ShapeDef GetShape(BodyId body) => _shape[Resolve(body, nameof(body))];

    /// <summary>The tag given in the body's def.</summary>
    public int GetUserTag(BodyId body) => _body[Resolve(body, nameof(body))].UserTag;

    /// <summary>The body's mass (kg).</summary>
    public float GetMass(BodyId body) => _body[Resolve(body, nameof(body))].Mass;

    /// <summary>The body's collision filter.</summary>
    public CollisionFilter GetFilter(BodyId body) => _body[Resolve(body, nameof(body))].Filter;

    /// <summary>Which half of a collision the body is in (<see cref="SquashPhase.None"/> outside collisions).</summary>
    public SquashPhase GetSquashPhase(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        if (_body[i].Mode != BodyMode.Collision)
        {
            return SquashPhase.None;
        }

        return _collision[i].Interpolation.PhaseAt((float)(ClockOf(i) - _collision[i].StartTime));
    }

    /// <summary>The running collision's interpolation parameters; false when the body is not in a collision.</summary>
    public bool TryGetCollision(BodyId body, out CollisionInterpolation interpolation)
    {
        int i = Resolve(body, nameof(body));
        // Outside a collision the record is not state (a snapshot does not store it): report nothing from it.
        bool colliding = _body[i].Mode == BodyMode.Collision;
        interpolation = colliding ? _collision[i].Interpolation : default;
        return colliding;
    }

    /// <summary>How many pending contacts the body has queued behind its running collision.</summary>
    public int GetPendingContactCount(BodyId body) => _pending[Resolve(body, nameof(body))].Count;

    /// <summary>
    /// Changes the body's style. A running collision keeps the parameters it started with; a free body takes the new
    /// stretch at once (and is pushed out of anything the new shape reaches before the next step).
    /// </summary>
    public void SetStyle(BodyId body, in CartoonStyle style)
    {
        ThrowIfStepping(nameof(SetStyle));
        NoteReachChange();
        int i = Resolve(body, nameof(body));
        CartoonStyle.ThrowIfInvalid(style, nameof(style));
        ref BodyState b = ref _body[i];
        b.Style = style;
        _maxStretch[i] = style.MaxStretch;
        _stretchRate[i] = style.StretchRate;
        if (b.Mode == BodyMode.FreeSpace)
        {
            _stretch[i] = Stretch.FreeSpace(VelocityOf(i).Length(), style);
            b.Flags |= BodyFlags.Depenetrate;
            _clearUntil[i] = double.NegativeInfinity;
            if ((b.Flags & BodyFlags.Lagging) == 0)
            {
                // (A lagging body's state is behind the world's clock: it is pushed out when its step starts.)
                PushOutNow(i);
            }
        }
    }

    /// <summary>
    /// Free body <paramref name="i"/>, which the game has just reshaped in place (a new velocity stretches and turns it
    /// at once, a new style stretches it), is pushed out of any collider the new shape reaches now: the pose it
    /// publishes until the next step never crosses a collider (a ball touching a wall as it takes off, re-velocitied by
    /// the game, would otherwise be drawn through it for a frame). The step's start pushes again (colliders may be
    /// added or moved in between); from a pose already out it does not move it. Collider <paramref name="side"/>, the one
    /// a body re-velocitied out of a contact was on (-1 for none), is left along that contact's normal
    /// <paramref name="sideNormal"/> (CartoonWorld.ReleaseSide.cs).
    /// </summary>
    private void PushOutNow(int i, int side = -1, Vector3 sideNormal = default)
    {
        if (_body[i].Mode == BodyMode.FreeSpace && _colliderCount > 0)
        {
            Depenetrate(_lanes[0], i, side, sideNormal);
        }
    }

    /// <summary>
    /// Sets the velocity (speed up to <see cref="MaxSpeed"/>). A body in a collision leaves it and a resting body wakes;
    /// the body continues in free space from its current pose.
    /// </summary>
    public void SetVelocity(BodyId body, Vector3 velocity)
    {
        ThrowIfStepping(nameof(SetVelocity));
        NoteReachChange();
        int i = Resolve(body, nameof(body));
        ThrowIfDriven(i, nameof(body), nameof(SetVelocity));
        ValidateVelocity(velocity, nameof(velocity));
        int side = ContactCollider(i, out Vector3 sideNormal);
        ReleaseToFreeSpace(i, velocity, wake: true);
        PushOutNow(i, side, sideNormal);
    }

    /// <summary>Adds <paramref name="deltaVelocity"/> (an impulse per unit mass) to the body's velocity; the sum must stay within <see cref="MaxSpeed"/>.</summary>
    public void AddVelocity(BodyId body, Vector3 deltaVelocity)
    {
        ThrowIfStepping(nameof(AddVelocity));
        NoteReachChange();
        int i = Resolve(body, nameof(body));
        ThrowIfDriven(i, nameof(body), nameof(AddVelocity));
        ValidateVelocity(deltaVelocity, nameof(deltaVelocity));
        Vector3 v = VelocityOf(i) + deltaVelocity;
        if (!(v.Length() <= MaxSpeed))
        {
            throw new ArgumentOutOfRangeException(nameof(deltaVelocity), deltaVelocity, $"{nameof(deltaVelocity)} would take the body's speed to {v.Length()} m/s, above {MaxSpeed} m/s.");
        }

        int side = ContactCollider(i, out Vector3 sideNormal);
        ReleaseToFreeSpace(i, v, wake: true);
        PushOutNow(i, side, sideNormal);
    }

    /// <summary>
    /// Moves the body (a teleport). It continues in free space with its velocity; a body placed inside a collider is
    /// pushed out of it before the next step.
    /// </summary>
    public void SetPosition(BodyId body, Vector3 position)
    {
        ThrowIfStepping(nameof(SetPosition));
        NoteReachChange();
        int i = Resolve(body, nameof(body));
        ThrowIfDriven(i, nameof(body), nameof(SetPosition));
        ValidatePosition(position, nameof(position));
        Vector3 v = VelocityOf(i);
        SetCenter(i, new Double3(position));
        ReleaseToFreeSpace(i, v, wake: _body[i].Mode == BodyMode.Rest);
    }

    private void ReleaseToFreeSpace(int i, Vector3 velocity, bool wake)
    {
        ref BodyState b = ref _body[i];
        BodyMode before = b.Mode;
        if (before == BodyMode.Collision)
        {
            _pending[i].Clear();
            _sign[i] = _collision[i].ForwardSignOut;
        }

        b.Mode = BodyMode.FreeSpace;
        b.Flags = (b.Flags & ~BodyFlags.Lagging) | BodyFlags.Depenetrate;
        _lift[i].Active = false;
        _relax[i].Active = false;
        SetVelocityState(i, velocity);
        RebaseFree(i, _time);
        ReleaseStretch(i);
        _stretch[i] = Stretch.FreeSpace(velocity.Length(), b.Style);
        AlignForStart(i);
        if (wake && before == BodyMode.Rest)
        {
            PushLateEvent(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), default, _time, PublishedCenter(i), Vector3.Zero, velocity.Length()));
        }
    }

    /// <summary>
    /// The centre as a float vector. In contact modes it is rounded away from the contact surface, so the published
    /// pose never lies deeper than the exact one, however far from the origin (float has 8 mm steps at 100 km).
    /// </summary>
    private Vector3 PublishedCenter(int i)
    {
        Double3 c = CenterOf(i);
        if (IsDrivenIndex(i))
        {
            return c.ToVector3();
        }

        return _body[i].Mode switch
        {
            BodyMode.Collision => c.ToVector3Outward(SurfaceFrameAt(_collision[i].Surface, ClockOf(i)).Rotate(_collision[i].Normal)),
            BodyMode.Rest => c.ToVector3Outward(SurfaceFrameAt(_rest[i].Support, ClockOf(i)).Rotate(_rest[i].Normal)),
            _ => c.ToVector3(),
        };
    }

    private BodyId Handle(int index) => new(index, _bodySlots[index].Generation, _worldId);

    private int Resolve(BodyId body, string name)
    {
        int index = body.Index;
        if (body.IsNull)
        {
            throw new ArgumentException($"{name} is the null BodyId (default); use a handle returned by CreateBody.", name);
        }

        if (body.World != _worldId)
        {
            throw new ArgumentException($"{name} ({body}) belongs to another world.", name);
        }

        if ((uint)index >= (uint)_bodyHighWater || !_bodySlots[index].Alive || _bodySlots[index].Generation != body.Generation)
        {
            throw new ArgumentException($"{name} ({body}) is stale: its body was destroyed.", name);
        }

        return index;
    }

    private void ValidateBodyDef(in BodyDef def)
    {
        if (!def.Shape.IsValid)
        {
            throw new ArgumentException("def.Shape is not a valid shape (use a ShapeDef factory such as ShapeDef.Sphere).", "def.Shape");
        }

        ValidatePosition(def.Position, "def.Position");
        ValidateVelocity(def.Velocity, "def.Velocity");
        Validate.UnitQuaternion(def.Orientation, "def.Orientation");
        CartoonStyle.ThrowIfInvalid(def.Style, "def.Style");
        if (!(def.Mass >= 0f) || !float.IsFinite(def.Mass))
        {
            throw new ArgumentOutOfRangeException("def.Mass", def.Mass, "def.Mass must be finite and >= 0 (0: from the density).");
        }

        if (def.Mass == 0f && (!(def.Density > 0f) || !float.IsFinite(def.Density)))
        {
            throw new ArgumentOutOfRangeException("def.Density", def.Density, "def.Density must be finite and > 0 when def.Mass is 0.");
        }

        if (_deformation == DeformationMode.Planar)
        {
            Vector3 z = Vector3.Transform(Vector3.UnitZ, def.Orientation);
            if (z.Z < 0.999f)
            {
                throw new ArgumentOutOfRangeException("def.Orientation", def.Orientation, "def.Orientation must be a rotation about Z for Planar deformation (its local Z must stay world Z).");
            }
        }
    }

    private void ValidateVelocity(Vector3 v, string name)
    {
        Validate.Finite(v, name);
        if (!(v.Length() <= MaxSpeed))
        {
            throw new ArgumentOutOfRangeException(name, v, $"{name} must have a magnitude of at most {MaxSpeed} m/s; got {v.Length()}.");
        }

        CheckPlanar(v, name);
    }

    private static void ValidatePosition(Vector3 p, string name)
    {
        Validate.Finite(p, name);
        if (!(MathF.Abs(p.X) <= MaxCoordinate && MathF.Abs(p.Y) <= MaxCoordinate && MathF.Abs(p.Z) <= MaxCoordinate))
        {
            throw new ArgumentOutOfRangeException(name, p, $"{name} must have every coordinate within ±{MaxCoordinate} m.");
        }
    }

    private void CheckPlanar(Vector3 v, string name)
    {
        if (_deformation == DeformationMode.Planar && v.Z != 0f)
        {
            throw new ArgumentOutOfRangeException(name, v, $"{name} must have Z = 0 for Planar deformation (bodies move in the XY plane).");
        }
    }

    /// <summary>A struct enumerable over the live bodies of a world.</summary>
    public readonly struct BodyEnumerable
    {
        private readonly CartoonWorld _world;

        internal BodyEnumerable(CartoonWorld world) => _world = world;

        /// <summary>Gets the enumerator.</summary>
        public BodyEnumerator GetEnumerator() => new(_world);
    }

    /// <summary>Enumerates live bodies in slot order.</summary>
    public struct BodyEnumerator
    {
        private readonly CartoonWorld _world;
        private int _index;

        internal BodyEnumerator(CartoonWorld world)
        {
            _world = world;
            _index = -1;
        }

        /// <summary>The current body.</summary>
        public readonly BodyId Current => _world.Handle(_index);

        /// <summary>Advances to the next live body.</summary>
        public bool MoveNext() => Slot.MoveToNextLive(_world._bodySlots, _world._bodyHighWater, ref _index);
    }
}
