using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Body storage. The state every step touches lives in parallel arrays (structure of arrays), one per scalar, so the
/// free-flying majority is advanced by one SIMD pass: the ballistic segment (origin in double, origin velocity, origin
/// time), the current centre (double) and velocity, the deformation frame and stretch, and the two style values free
/// flight needs. Everything else is per-body structs (cold components), all blittable except the rest shape.
/// </summary>
public sealed partial class CartoonWorld
{
    // Ballistic segment: the centre and velocity at OriginTime; local time t = now - OriginTime stays small.
    private double[] _ox = null!, _oy = null!, _oz = null!;
    private float[] _ovx = null!, _ovy = null!, _ovz = null!;
    private double[] _ot = null!;

    // Current centre (absolute) and velocity (during a collision: the outgoing velocity).
    private double[] _cx = null!, _cy = null!, _cz = null!;
    private float[] _vx = null!, _vy = null!, _vz = null!;

    // Deformation frame (local x = principal axis), stretch and forward sign.
    private float[] _qx = null!, _qy = null!, _qz = null!, _qw = null!;
    private float[] _stretch = null!, _sign = null!;

    // Style values the free-flight pass needs, copied from the style.
    private float[] _maxStretch = null!, _stretchRate = null!;

    /// <summary>
    /// Invariant: _clearUntil[i] >= t only when body i is alive, free, on time, unflagged and lift-free, and its free
    /// trajectory cannot reach any static collider before _clearUntil[i]; such bodies take the SIMD pass. Anything
    /// that breaks this sets it to -infinity.
    /// </summary>
    private double[] _clearUntil = null!;

    // Cold components.
    private Slot[] _bodySlots = null!;
    private BodyState[] _body = null!;
    private ShapeDef[] _shape = null!;
    private CollisionState[] _collision = null!;
    private PendingContacts[] _pending = null!;
    private RestState[] _rest = null!;
    private LiftState[] _lift = null!;
    private RelaxState[] _relax = null!;
    private SlideState[] _slide = null!;
    private PoseSample[] _previous = null!;

    private int _bodyFree = -1;
    private int _bodyHighWater;
    private int _bodyCount;

    private void AllocateBodies(int capacity)
    {
        _bodySlots = new Slot[capacity];
        _body = new BodyState[capacity];
        _shape = new ShapeDef[capacity];
        _collision = new CollisionState[capacity];
        _pending = new PendingContacts[capacity];
        _rest = new RestState[capacity];
        _lift = new LiftState[capacity];
        _relax = new RelaxState[capacity];
        _slide = new SlideState[capacity];
        _previous = new PoseSample[capacity];
        _ox = new double[capacity];
        _oy = new double[capacity];
        _oz = new double[capacity];
        _ovx = new float[capacity];
        _ovy = new float[capacity];
        _ovz = new float[capacity];
        _ot = new double[capacity];
        _cx = new double[capacity];
        _cy = new double[capacity];
        _cz = new double[capacity];
        _vx = new float[capacity];
        _vy = new float[capacity];
        _vz = new float[capacity];
        _qx = new float[capacity];
        _qy = new float[capacity];
        _qz = new float[capacity];
        _qw = new float[capacity];
        _stretch = new float[capacity];
        _sign = new float[capacity];
        _maxStretch = new float[capacity];
        _stretchRate = new float[capacity];
        _clearUntil = new double[capacity];
        _reachProof = new ReachProof[capacity];
    }

    private void GrowBodies(int capacity)
    {
        Array.Resize(ref _bodySlots, capacity);
        Array.Resize(ref _body, capacity);
        Array.Resize(ref _shape, capacity);
        Array.Resize(ref _collision, capacity);
        Array.Resize(ref _pending, capacity);
        Array.Resize(ref _rest, capacity);
        Array.Resize(ref _lift, capacity);
        Array.Resize(ref _relax, capacity);
        Array.Resize(ref _slide, capacity);
        Array.Resize(ref _previous, capacity);
        Array.Resize(ref _ox, capacity);
        Array.Resize(ref _oy, capacity);
        Array.Resize(ref _oz, capacity);
        Array.Resize(ref _ovx, capacity);
        Array.Resize(ref _ovy, capacity);
        Array.Resize(ref _ovz, capacity);
        Array.Resize(ref _ot, capacity);
        Array.Resize(ref _cx, capacity);
        Array.Resize(ref _cy, capacity);
        Array.Resize(ref _cz, capacity);
        Array.Resize(ref _vx, capacity);
        Array.Resize(ref _vy, capacity);
        Array.Resize(ref _vz, capacity);
        Array.Resize(ref _qx, capacity);
        Array.Resize(ref _qy, capacity);
        Array.Resize(ref _qz, capacity);
        Array.Resize(ref _qw, capacity);
        Array.Resize(ref _stretch, capacity);
        Array.Resize(ref _sign, capacity);
        Array.Resize(ref _maxStretch, capacity);
        Array.Resize(ref _stretchRate, capacity);
        Array.Resize(ref _clearUntil, capacity);
        Array.Resize(ref _reachProof, capacity);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Double3 CenterOf(int i) => new(_cx[i], _cy[i], _cz[i]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void SetCenter(int i, Double3 c)
    {
        _cx[i] = c.X;
        _cy[i] = c.Y;
        _cz[i] = c.Z;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Vector3 VelocityOf(int i) => new(_vx[i], _vy[i], _vz[i]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void SetVelocityState(int i, Vector3 v)
    {
        _vx[i] = v.X;
        _vy[i] = v.Y;
        _vz[i] = v.Z;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Quaternion OrientationOf(int i) => new(_qx[i], _qy[i], _qz[i], _qw[i]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void SetOrientation(int i, Quaternion q)
    {
        _qx[i] = q.X;
        _qy[i] = q.Y;
        _qz[i] = q.Z;
        _qw[i] = q.W;
    }

    /// <summary>The body's current pose as an affine map relative to its own centre (T = 0).</summary>
    private Affine LocalPoseOf(int i) => Affine.FromRotationScale(OrientationOf(i), Model.Stretch.Scale(_stretch[i], _deformation), Vector3.Zero);

    /// <summary>Starts a new ballistic segment at <paramref name="time"/> from the current centre and velocity.</summary>
    private void StartSegment(int i, double time)
    {
        _ox[i] = _cx[i];
        _oy[i] = _cy[i];
        _oz[i] = _cz[i];
        _ovx[i] = _vx[i];
        _ovy[i] = _vy[i];
        _ovz[i] = _vz[i];
        _ot[i] = time;
    }

    /// <summary>Re-bases a free body's segment at <paramref name="time"/> (its centre and velocity are current) and drops its clearance.</summary>
    private void RebaseFree(int i, double time)
    {
        StartSegment(i, time);
        _clearUntil[i] = double.NegativeInfinity;
    }

    /// <summary>The time body i's state is at: the world time, or its clock when it lags.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private double ClockOf(int i) => (_body[i].Flags & BodyFlags.Lagging) != 0 ? _body[i].Clock : _time;

    /// <summary>Aligns body i with the line it starts to move along (see <see cref="Alignment.AlignForStart"/>).</summary>
    private void AlignForStart(int i)
    {
        Quaternion q = OrientationOf(i);
        float sign = _sign[i];
        Alignment.AlignForStart(ref q, ref sign, VelocityOf(i), _gravity);
        SetOrientation(i, q);
        _sign[i] = sign;
        _body[i].Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
    }
}
