using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    private Slot[] _bodySlots = null!;
    private MotionState[] _motion = null!;
    private DeformationState[] _deform = null!;
    private BodyMode[] _mode = null!;
    private CartoonStyle[] _style = null!;
    private BodyShape[] _shape = null!;
    private CollisionState[] _collision = null!;
    private PendingContacts[] _pending = null!;
    private PoseSample[] _previous = null!;
    private int[] _bodyTag = null!;
    private bool[] _depenetrate = null!;
    private int _bodyFree = -1;
    private int _bodyHighWater;
    private int _bodyCount;

    /// <summary>Number of live bodies.</summary>
    public int BodyCount => _bodyCount;

    /// <summary>The live bodies, as a struct enumerable (no allocation); do not create or destroy bodies while enumerating.</summary>
    public BodyEnumerable Bodies => new(this);

    /// <summary>Creates a body from <paramref name="def"/>; it starts in free space at the current world time.</summary>
    /// <exception cref="ArgumentException">A def value is invalid; nothing is created.</exception>
    public BodyId CreateBody(in BodyDef def)
    {
        ThrowIfStepping(nameof(CreateBody));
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
        _shape[index] = new BodyShape
        {
            Shape = shape,
            Extent = ShapeSupport.PrincipalExtent(shape),
            BoundingRadius = ShapeSupport.BoundingRadius(shape),
        };
        _style[index] = def.Style;
        _bodyTag[index] = def.UserTag;
        _mode[index] = BodyMode.FreeSpace;
        _collision[index] = default;
        _pending[index].Clear();
        _motion[index] = new MotionState
        {
            Origin = def.Position,
            OriginVelocity = def.Velocity,
            OriginTime = _time,
            Center = def.Position,
            Velocity = def.Velocity,
        };
        var deform = new DeformationState
        {
            Orientation = Quaternion.Normalize(def.Orientation),
            ForwardSign = 1f,
            Stretch = Stretch.FreeSpace(def.Velocity.Length(), def.Style),
        };
        Alignment.Align(ref deform.Orientation, ref deform.ForwardSign, def.Velocity);
        _deform[index] = deform;
        _previous[index] = new PoseSample { Center = def.Position, Orientation = deform.Orientation, Stretch = deform.Stretch, Mode = BodyMode.FreeSpace };
        _depenetrate[index] = true;
        return new BodyId(index, slot.Generation);
    }

    /// <summary>Destroys a body; its handle (and every copy of it) becomes stale.</summary>
    /// <exception cref="ArgumentException">The handle is null or stale.</exception>
    public void DestroyBody(BodyId body)
    {
        ThrowIfStepping(nameof(DestroyBody));
        int index = Resolve(body, nameof(body));
        ref Slot slot = ref _bodySlots[index];
        slot.Alive = false;
        slot.Generation++;
        slot.NextFree = _bodyFree;
        _bodyFree = index;
        _bodyCount--;
        _shape[index] = default;
    }

    /// <summary>True when <paramref name="body"/> refers to a live body of this world.</summary>
    public bool IsValid(BodyId body)
    {
        int index = body.Index;
        return !body.IsNull && (uint)index < (uint)_bodyHighWater && _bodySlots[index].Alive && _bodySlots[index].Generation == body.Generation;
    }

    /// <summary>The body's pose at the current world time.</summary>
    public BodyPose GetPose(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        return new BodyPose(_motion[i].Center, _deform[i].Orientation, _deform[i].Stretch, _mode[i], _deformation);
    }

    /// <summary>The motion component: centre and velocity at the current time (velocity is the outgoing one during a collision).</summary>
    public BodyMotion GetMotion(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        Vector3 velocity = _mode[i] == BodyMode.Collision ? _collision[i].Interpolation.VelocityOut + _collision[i].ColliderVelocity : _motion[i].Velocity;
        return new BodyMotion(_motion[i].Center, velocity);
    }

    /// <summary>The deformation component: stretch, deformation frame and forward sign.</summary>
    public BodyDeformation GetDeformation(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        ref DeformationState d = ref _deform[i];
        return new BodyDeformation(d.Stretch, d.Orientation, d.ForwardSign);
    }

    /// <summary>The body's mode.</summary>
    public BodyMode GetMode(BodyId body) => _mode[Resolve(body, nameof(body))];

    /// <summary>The body's style.</summary>
    public CartoonStyle GetStyle(BodyId body) => _style[Resolve(body, nameof(body))];

    /// <summary>The body's rest shape.</summary>
    public ShapeDef GetShape(BodyId body) => _shape[Resolve(body, nameof(body))].Shape;

    /// <summary>The tag given in the body's def.</summary>
    public int GetUserTag(BodyId body) => _bodyTag[Resolve(body, nameof(body))];

    /// <summary>Which half of a collision the body is in (<see cref="SquashPhase.None"/> outside collisions).</summary>
    public SquashPhase GetSquashPhase(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        if (_mode[i] != BodyMode.Collision)
        {
            return SquashPhase.None;
        }

        return _collision[i].Interpolation.PhaseAt((float)(_time - _collision[i].StartTime));
    }

    /// <summary>The running collision's interpolation parameters; false when the body is not in a collision.</summary>
    public bool TryGetCollision(BodyId body, out CollisionInterpolation interpolation)
    {
        int i = Resolve(body, nameof(body));
        interpolation = _collision[i].Interpolation;
        return _mode[i] == BodyMode.Collision;
    }

    /// <summary>How many pending contacts the body has queued behind its running collision.</summary>
    public int GetPendingContactCount(BodyId body) => _pending[Resolve(body, nameof(body))].Count;

    /// <summary>Changes the body's style; a running collision keeps the parameters it started with.</summary>
    public void SetStyle(BodyId body, in CartoonStyle style)
    {
        ThrowIfStepping(nameof(SetStyle));
        int i = Resolve(body, nameof(body));
        CartoonStyle.ThrowIfInvalid(style, nameof(style));
        _style[i] = style;
    }

    /// <summary>
    /// Sets the velocity. A body in a collision leaves it and a resting body wakes; the body continues in free space
    /// from its current pose.
    /// </summary>
    public void SetVelocity(BodyId body, Vector3 velocity)
    {
        ThrowIfStepping(nameof(SetVelocity));
        int i = Resolve(body, nameof(body));
        Validate.Finite(velocity, nameof(velocity));
        CheckPlanar(velocity, nameof(velocity));
        ReleaseToFreeSpace(i, velocity, wake: true);
    }

    /// <summary>Adds <paramref name="deltaVelocity"/> (an impulse per unit mass) to the body's velocity.</summary>
    public void AddVelocity(BodyId body, Vector3 deltaVelocity)
    {
        ThrowIfStepping(nameof(AddVelocity));
        int i = Resolve(body, nameof(body));
        Validate.Finite(deltaVelocity, nameof(deltaVelocity));
        CheckPlanar(deltaVelocity, nameof(deltaVelocity));
        Vector3 v = GetMotion(body).Velocity + deltaVelocity;
        ReleaseToFreeSpace(i, v, wake: true);
    }

    /// <summary>
    /// Moves the body (a teleport). It continues in free space with its velocity; the game is responsible for not
    /// placing it inside a collider.
    /// </summary>
    public void SetPosition(BodyId body, Vector3 position)
    {
        ThrowIfStepping(nameof(SetPosition));
        int i = Resolve(body, nameof(body));
        Validate.Finite(position, nameof(position));
        Vector3 v = GetMotion(body).Velocity;
        _motion[i].Center = position;
        ReleaseToFreeSpace(i, v, wake: _mode[i] == BodyMode.Rest);
    }

    private void ReleaseToFreeSpace(int i, Vector3 velocity, bool wake)
    {
        BodyMode before = _mode[i];
        if (before == BodyMode.Collision)
        {
            _pending[i].Clear();
            _deform[i].ForwardSign = _collision[i].ForwardSignOut;
        }

        _mode[i] = BodyMode.FreeSpace;
        ref MotionState m = ref _motion[i];
        m.Origin = m.Center;
        m.OriginVelocity = velocity;
        m.OriginTime = _time;
        m.Velocity = velocity;
        ref DeformationState d = ref _deform[i];
        d.Stretch = Stretch.FreeSpace(velocity.Length(), _style[i]);
        Alignment.Align(ref d.Orientation, ref d.ForwardSign, velocity);
        // The new stretch and alignment can reach into a surface the body was touching: resolved at the next step.
        _depenetrate[i] = true;
        if (wake && before == BodyMode.Rest)
        {
            PushEvent(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), default, _time, m.Center, Vector3.Zero, velocity.Length()));
        }
    }

    /// <summary>Starts a new ballistic segment at the current time from the current centre and velocity.</summary>
    private void Rebase(int i)
    {
        ref MotionState m = ref _motion[i];
        m.Origin = m.Center;
        m.OriginVelocity = m.Velocity;
        m.OriginTime = _time;
    }

    private BodyId Handle(int index) => new(index, _bodySlots[index].Generation);

    private int Resolve(BodyId body, string name)
    {
        int index = body.Index;
        if (body.IsNull)
        {
            throw new ArgumentException($"{name} is the null BodyId (default); use a handle returned by CreateBody.", name);
        }

        if ((uint)index >= (uint)_bodyHighWater || !_bodySlots[index].Alive || _bodySlots[index].Generation != body.Generation)
        {
            throw new ArgumentException($"{name} ({body}) is stale: its body was destroyed or it belongs to another world.", name);
        }

        return index;
    }

    private void ValidateBodyDef(in BodyDef def)
    {
        if (!def.Shape.IsValid)
        {
            throw new ArgumentException("def.Shape is not a valid shape (use a ShapeDef factory such as ShapeDef.Sphere).", "def.Shape");
        }

        Validate.Finite(def.Position, "def.Position");
        Validate.Finite(def.Velocity, "def.Velocity");
        Validate.UnitQuaternion(def.Orientation, "def.Orientation");
        CartoonStyle.ThrowIfInvalid(def.Style, "def.Style");
        CheckPlanar(def.Velocity, "def.Velocity");
        if (_deformation == DeformationMode.Planar)
        {
            Vector3 z = Vector3.Transform(Vector3.UnitZ, def.Orientation);
            if (z.Z < 0.999f)
            {
                throw new ArgumentOutOfRangeException("def.Orientation", def.Orientation, "def.Orientation must be a rotation about Z for Planar deformation (its local Z must stay world Z).");
            }
        }
    }

    private void CheckPlanar(Vector3 v, string name)
    {
        if (_deformation == DeformationMode.Planar && v.Z != 0f)
        {
            throw new ArgumentOutOfRangeException(name, v, $"{name} must have Z = 0 for Planar deformation (bodies move in the XY plane).");
        }
    }

    private void AllocateBodies(int capacity)
    {
        _bodySlots = new Slot[capacity];
        _motion = new MotionState[capacity];
        _deform = new DeformationState[capacity];
        _mode = new BodyMode[capacity];
        _style = new CartoonStyle[capacity];
        _shape = new BodyShape[capacity];
        _collision = new CollisionState[capacity];
        _pending = new PendingContacts[capacity];
        _previous = new PoseSample[capacity];
        _bodyTag = new int[capacity];
        _depenetrate = new bool[capacity];
    }

    private void GrowBodies(int capacity)
    {
        Array.Resize(ref _bodySlots, capacity);
        Array.Resize(ref _motion, capacity);
        Array.Resize(ref _deform, capacity);
        Array.Resize(ref _mode, capacity);
        Array.Resize(ref _style, capacity);
        Array.Resize(ref _shape, capacity);
        Array.Resize(ref _collision, capacity);
        Array.Resize(ref _pending, capacity);
        Array.Resize(ref _previous, capacity);
        Array.Resize(ref _bodyTag, capacity);
        Array.Resize(ref _depenetrate, capacity);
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
