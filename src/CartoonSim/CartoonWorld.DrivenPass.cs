using System;
using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The driven pass: driven bodies in steady flight (free space, no offset, no plane held, nothing reported, no collider
/// within reach) follow their host in blocks of 16 (<see cref="Vector512{T}"/>) or 8 (<see cref="Vector256{T}"/>),
/// the rest of a run one by one with <see cref="FollowHostSteady"/>: stretch s(|v|) of the host's speed, the
/// minimal-rotation alignment along the host's path with the forward switch, the host's centre, and the rest shape's
/// rotation inside the new frame. Every lane repeats the scalar operations in the same order (as the free pass does), so
/// results are bit-identical whichever width steps a body; lanes whose path may pass its apex or run steep are realigned
/// by the scalar code. The host state lives here in structure-of-arrays storage, so Drive writes it without touching the
/// body's cold driven component.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary><see cref="_drivenFlight"/> bit: the body is in steady flight (see the array's invariant).</summary>
    private const byte SteadyFlight = 1;

    /// <summary><see cref="_drivenFlight"/> bit: the rest shape follows the host's orientation (<see cref="DrivenBodyDef.FollowOrientation"/>).</summary>
    private const byte FollowsHost = 2;

    /// <summary><see cref="_drivenFlight"/> bit: a driven body occupies the slot (set when it is created, cleared with the byte when it is destroyed).</summary>
    private const byte DrivenSlot = 4;

    // The host's centre, velocity and orientation as last given to Drive (floats, as the host gives them; the orientation
    // as given, within Drive's unit tolerance, and normalised where it is read), sized with _driven.
    private float[] _hostX = [], _hostY = [], _hostZ = [];
    private float[] _hostVx = [], _hostVy = [], _hostVz = [];
    private float[] _hostQx = [], _hostQy = [], _hostQz = [], _hostQw = [];

    // The rest shape's rotation inside the deformation frame now and at the start of the last step.
    private float[] _shapeQx = [], _shapeQy = [], _shapeQz = [], _shapeQw = [];
    private float[] _previousShapeQx = [], _previousShapeQy = [], _previousShapeQz = [], _previousShapeQw = [];

    /// <summary>
    /// Per driven slot: <see cref="DrivenSlot"/>, <see cref="FollowsHost"/> and <see cref="SteadyFlight"/>. Invariant: the
    /// steady bit of body i is set only when it is alive and driven, in free space, with no offset from its host, no plane
    /// held and no impact waiting. Every driven step sets or clears it from the state it leaves; a host report clears it;
    /// destroying the body clears the whole byte (so a reused slot of a plain body never reads as driven).
    /// </summary>
    private byte[] _drivenFlight = [];

    private void GrowDriven(int capacity)
    {
        Array.Resize(ref _driven, capacity);
        Array.Resize(ref _hostX, capacity);
        Array.Resize(ref _hostY, capacity);
        Array.Resize(ref _hostZ, capacity);
        Array.Resize(ref _hostVx, capacity);
        Array.Resize(ref _hostVy, capacity);
        Array.Resize(ref _hostVz, capacity);
        Array.Resize(ref _hostQx, capacity);
        Array.Resize(ref _hostQy, capacity);
        Array.Resize(ref _hostQz, capacity);
        Array.Resize(ref _hostQw, capacity);
        Array.Resize(ref _shapeQx, capacity);
        Array.Resize(ref _shapeQy, capacity);
        Array.Resize(ref _shapeQz, capacity);
        Array.Resize(ref _shapeQw, capacity);
        Array.Resize(ref _previousShapeQx, capacity);
        Array.Resize(ref _previousShapeQy, capacity);
        Array.Resize(ref _previousShapeQz, capacity);
        Array.Resize(ref _previousShapeQw, capacity);
        Array.Resize(ref _drivenFlight, capacity);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Double3 HostOf(int i) => new(_hostX[i], _hostY[i], _hostZ[i]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Vector3 HostVelocityOf(int i) => new(_hostVx[i], _hostVy[i], _hostVz[i]);

    /// <summary>The host's orientation, normalised (the vector lanes repeat Quaternion.Normalize: each component over the square root of LengthSquared).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Quaternion HostOrientationOf(int i) => Quaternion.Normalize(new Quaternion(_hostQx[i], _hostQy[i], _hostQz[i], _hostQw[i]));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Quaternion ShapeRotationAt(int i) => new(_shapeQx[i], _shapeQy[i], _shapeQz[i], _shapeQw[i]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Quaternion PreviousShapeRotationAt(int i) => new(_previousShapeQx[i], _previousShapeQy[i], _previousShapeQz[i], _previousShapeQw[i]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void SetShapeRotation(int i, Quaternion q)
    {
        _shapeQx[i] = q.X;
        _shapeQy[i] = q.Y;
        _shapeQz[i] = q.Z;
        _shapeQw[i] = q.W;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void KeepPreviousShapeRotation(int i)
    {
        _previousShapeQx[i] = _shapeQx[i];
        _previousShapeQy[i] = _shapeQy[i];
        _previousShapeQz[i] = _shapeQz[i];
        _previousShapeQw[i] = _shapeQw[i];
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool FollowsHostOrientation(int i) => (_drivenFlight[i] & FollowsHost) != 0;

    /// <summary>Sets or clears driven body <paramref name="i"/>'s steady-flight bit from the state its step leaves.</summary>
    private void MarkFlight(int i, ref DrivenState d)
    {
        bool steady = _body[i].Mode == BodyMode.FreeSpace && d.Offset == Vector3.Zero && d.Planes.Count == 0 && !d.HasPendingImpact;
        _drivenFlight[i] = (byte)((_drivenFlight[i] & ~SteadyFlight) | (steady ? SteadyFlight : 0));
    }

    /// <summary>How many driven bodies a step would hand to the driven pass now (tests).</summary>
    internal int CountSteady()
    {
        int count = 0;
        for (int i = 0; i < Math.Min(_bodyHighWater, _drivenFlight.Length); i++)
        {
            count += SteadyNow(i) ? 1 : 0;
        }

        return count;
    }

    /// <summary>True when driven body <paramref name="i"/> takes the driven pass this step: steady, and no collider within reach of its host.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool SteadyNow(int i) => (_drivenFlight[i] & SteadyFlight) != 0 && (_colliderCount == 0 || !ColliderWithinReach(i, ref _driven[i]));

    /// <summary>True when the <paramref name="count"/> bodies from <paramref name="first"/> all take the driven pass this step.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool BlockSteady(int first, int count)
    {
        ref byte flight = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_drivenFlight), first);
        const ulong steadyBytes = 0x0101010101010101UL;
        if ((Unsafe.ReadUnaligned<ulong>(ref flight) & steadyBytes) != steadyBytes ||
            (count > 8 && (Unsafe.ReadUnaligned<ulong>(ref Unsafe.Add(ref flight, 8)) & steadyBytes) != steadyBytes))
        {
            return false;
        }

        if (_colliderCount == 0)
        {
            return true;
        }

        for (int k = first; k < first + count; k++)
        {
            if (ColliderWithinReach(k, ref _driven[k]))
            {
                return false;
            }
        }

        return true;
    }

    /// <summary>
    /// Steps the run of driven bodies in steady flight that starts at <paramref name="first"/> (before
    /// <paramref name="last"/>) to the end of the step (their host's state is already there), capturing each one's pose
    /// at the step start; returns the length of the run (0 when body <paramref name="first"/> does not take the pass).
    /// </summary>
    private int AdvanceSteadyRun(int first, int last)
    {
        int stop = Math.Min(last, _drivenFlight.Length);
        if (first >= stop || (_drivenFlight[first] & SteadyFlight) == 0)
        {
            return 0;
        }

        int i = first;
        FreePassWidth width = _freePassWidth;
        if (width == FreePassWidth.Vector512)
        {
            for (; stop - i >= 16 && BlockSteady(i, 16); i += 16)
            {
                FollowHost512(i);
            }
        }

        if (width is FreePassWidth.Vector512 or FreePassWidth.Vector256)
        {
            for (; stop - i >= 8 && BlockSteady(i, 8); i += 8)
            {
                FollowHost256(i);
            }
        }

        while (i < stop && SteadyNow(i))
        {
            FollowHostSteady(i);
            i++;
        }

        return i - first;
    }

    /// <summary>Steps driven body <paramref name="i"/> in steady flight (what every lane of the vector blocks repeats).</summary>
    private void FollowHostSteady(int i)
    {
        _previous[i] = SampleOf(i);
        KeepPreviousShapeRotation(i);
        FollowHost(i, VelocityOf(i));
    }

    /// <summary>
    /// <see cref="FollowHostSteady"/> for the 16 bodies from <paramref name="first"/>. Keep <see cref="FollowHost256"/>
    /// the same code at half the width.
    /// </summary>
    private void FollowHost512(int first)
    {
        Debug.Assert(first >= 0 && first + 16 <= _bodyHighWater && first + 16 <= _drivenFlight.Length, "block inside the driven bodies");
        CapturePrevious512(first);
        nuint lo = (nuint)first, hi = lo + 8;
        ref float shx = ref MemoryMarshal.GetArrayDataReference(_shapeQx), shy = ref MemoryMarshal.GetArrayDataReference(_shapeQy);
        ref float shz = ref MemoryMarshal.GetArrayDataReference(_shapeQz), shw = ref MemoryMarshal.GetArrayDataReference(_shapeQw);
        Vector512<float> sx = Vector512.LoadUnsafe(ref shx, lo), sy = Vector512.LoadUnsafe(ref shy, lo);
        Vector512<float> sz = Vector512.LoadUnsafe(ref shz, lo), sw = Vector512.LoadUnsafe(ref shw, lo);
        sx.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQx), lo);
        sy.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQy), lo);
        sz.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQz), lo);
        sw.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQw), lo);

        // The host's velocity now; the body's velocity state is the host's at the last step (where the path starts).
        ref float vx = ref MemoryMarshal.GetArrayDataReference(_vx), vy = ref MemoryMarshal.GetArrayDataReference(_vy), vz = ref MemoryMarshal.GetArrayDataReference(_vz);
        Vector512<float> wx = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostVx), lo);
        Vector512<float> wy = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostVy), lo);
        Vector512<float> wz = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostVz), lo);
        Vector512<float> fx = Vector512.LoadUnsafe(ref vx, lo), fy = Vector512.LoadUnsafe(ref vy, lo), fz = Vector512.LoadUnsafe(ref vz, lo);

        // Stretch from the host's speed (Stretch.FreeSpace of Vector3.Length: the same operations).
        Vector512<float> one = Vector512.Create(1f);
        Vector512<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
        Vector512<float> speed = Vector512.Sqrt(speedSq);
        Vector512<float> k = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_stretchRate), lo) * speed;
        (((k * Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_maxStretch), lo)) + one) / (k + one)).StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_stretch), lo);

        // Alignment along the host's path: lanes through their apex in the step, or steep and near it, are redone by the scalar code.
        Vector3 gravity = _gravity;
        float gg = (gravity.X * gravity.X) + (gravity.Y * gravity.Y) + (gravity.Z * gravity.Z);
        uint scalarLanes = gg > 0f ? AlongPathLanes512(fx, fy, fz, wx, wy, wz, gravity, gg) : 0u;
        ref float qxr = ref MemoryMarshal.GetArrayDataReference(_qx), qyr = ref MemoryMarshal.GetArrayDataReference(_qy);
        ref float qzr = ref MemoryMarshal.GetArrayDataReference(_qz), qwr = ref MemoryMarshal.GetArrayDataReference(_qw);
        ref float sg = ref MemoryMarshal.GetArrayDataReference(_sign);
        Vector512<float> px = Vector512.LoadUnsafe(ref qxr, lo), py = Vector512.LoadUnsafe(ref qyr, lo);
        Vector512<float> pz = Vector512.LoadUnsafe(ref qzr, lo), pw = Vector512.LoadUnsafe(ref qwr, lo);
        Vector512<float> sign = Vector512.LoadUnsafe(ref sg, lo);
        Vector512<float> nx = px, ny = py, nz = pz, nw = pw, ns = sign;
        Align512(ref nx, ref ny, ref nz, ref nw, ref ns, wx, wy, wz, speedSq, speed);
        nx.StoreUnsafe(ref qxr, lo);
        ny.StoreUnsafe(ref qyr, lo);
        nz.StoreUnsafe(ref qzr, lo);
        nw.StoreUnsafe(ref qwr, lo);
        ns.StoreUnsafe(ref sg, lo);
        wx.StoreUnsafe(ref vx, lo);
        wy.StoreUnsafe(ref vy, lo);
        wz.StoreUnsafe(ref vz, lo);

        // The drawn centre is the host's (float to double is exact).
        StoreWidened512(Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostX), lo), ref MemoryMarshal.GetArrayDataReference(_cx), lo, hi);
        StoreWidened512(Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostY), lo), ref MemoryMarshal.GetArrayDataReference(_cy), lo, hi);
        StoreWidened512(Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostZ), lo), ref MemoryMarshal.GetArrayDataReference(_cz), lo, hi);

        // The rest shape's rotation inside the new frame: conj(q) * host orientation, as Quaternion's operators compute it.
        Vector128<byte> flight = Vector128.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_drivenFlight), lo);
        (Vector128<ushort> f0, Vector128<ushort> f1) = Vector128.Widen(flight);
        (Vector128<uint> f00, Vector128<uint> f01) = Vector128.Widen(f0);
        (Vector128<uint> f10, Vector128<uint> f11) = Vector128.Widen(f1);
        Vector512<uint> follows = Vector512.Create(Vector256.Create(f00, f01), Vector256.Create(f10, f11)) & Vector512.Create((uint)FollowsHost);
        if (follows != Vector512<uint>.Zero)
        {
            Vector512<float> mask = Vector512.Equals(follows, Vector512.Create((uint)FollowsHost)).AsSingle();
            Vector512<float> hx = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQx), lo);
            Vector512<float> hy = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQy), lo);
            Vector512<float> hz = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQz), lo);
            Vector512<float> hw = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQw), lo);
            Vector512<float> length = Vector512.Sqrt(((hx * hx) + (hy * hy)) + ((hz * hz) + (hw * hw)));
            hx /= length;
            hy /= length;
            hz /= length;
            hw /= length;
            Vector512<float> signBit = Vector512.Create(-0f);
            Vector512<float> lx = nx ^ signBit, ly = ny ^ signBit, lz = nz ^ signBit, lw = nw;
            Vector512<float> rx = ((((hx * lw) + (hw * lx)) + (hz * ly)) - (hy * lz));
            Vector512<float> ry = ((((hy * lw) - (hz * lx)) + (hw * ly)) + (hx * lz));
            Vector512<float> rz = ((((hz * lw) + (hy * lx)) - (hx * ly)) + (hw * lz));
            Vector512<float> rw = ((((hw * lw) - (hx * lx)) - (hy * ly)) - (hz * lz));
            Vector512.ConditionalSelect(mask, rx, sx).StoreUnsafe(ref shx, lo);
            Vector512.ConditionalSelect(mask, ry, sy).StoreUnsafe(ref shy, lo);
            Vector512.ConditionalSelect(mask, rz, sz).StoreUnsafe(ref shz, lo);
            Vector512.ConditionalSelect(mask, rw, sw).StoreUnsafe(ref shw, lo);
        }

        // Last, so that no vector is live across the call (the call would spill every one of them).
        if (scalarLanes != 0)
        {
            RealignSteady(first, scalarLanes, px, py, pz, pw, sign, fx, fy, fz);
        }
    }

    /// <summary><see cref="FollowHost512"/> at 8 bodies a block (the fallback without AVX-512, and the end of a run).</summary>
    private void FollowHost256(int first)
    {
        Debug.Assert(first >= 0 && first + 8 <= _bodyHighWater && first + 8 <= _drivenFlight.Length, "block inside the driven bodies");
        CapturePrevious(first, 8);
        nuint lo = (nuint)first, hi = lo + 4;
        ref float shx = ref MemoryMarshal.GetArrayDataReference(_shapeQx), shy = ref MemoryMarshal.GetArrayDataReference(_shapeQy);
        ref float shz = ref MemoryMarshal.GetArrayDataReference(_shapeQz), shw = ref MemoryMarshal.GetArrayDataReference(_shapeQw);
        Vector256<float> sx = Vector256.LoadUnsafe(ref shx, lo), sy = Vector256.LoadUnsafe(ref shy, lo);
        Vector256<float> sz = Vector256.LoadUnsafe(ref shz, lo), sw = Vector256.LoadUnsafe(ref shw, lo);
        sx.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQx), lo);
        sy.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQy), lo);
        sz.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQz), lo);
        sw.StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_previousShapeQw), lo);

        ref float vx = ref MemoryMarshal.GetArrayDataReference(_vx), vy = ref MemoryMarshal.GetArrayDataReference(_vy), vz = ref MemoryMarshal.GetArrayDataReference(_vz);
        Vector256<float> wx = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostVx), lo);
        Vector256<float> wy = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostVy), lo);
        Vector256<float> wz = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostVz), lo);
        Vector256<float> fx = Vector256.LoadUnsafe(ref vx, lo), fy = Vector256.LoadUnsafe(ref vy, lo), fz = Vector256.LoadUnsafe(ref vz, lo);

        Vector256<float> one = Vector256.Create(1f), two = Vector256.Create(2f);
        Vector256<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
        Vector256<float> speed = Vector256.Sqrt(speedSq);
        Vector256<float> k = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_stretchRate), lo) * speed;
        (((k * Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_maxStretch), lo)) + one) / (k + one)).StoreUnsafe(ref MemoryMarshal.GetArrayDataReference(_stretch), lo);

        Vector3 gravity = _gravity;
        float gg = (gravity.X * gravity.X) + (gravity.Y * gravity.Y) + (gravity.Z * gravity.Z);
        uint scalarLanes = gg > 0f ? AlongPathLanes256(fx, fy, fz, wx, wy, wz, gravity, gg) : 0u;
        ref float qxr = ref MemoryMarshal.GetArrayDataReference(_qx), qyr = ref MemoryMarshal.GetArrayDataReference(_qy);
        ref float qzr = ref MemoryMarshal.GetArrayDataReference(_qz), qwr = ref MemoryMarshal.GetArrayDataReference(_qw);
        ref float sg = ref MemoryMarshal.GetArrayDataReference(_sign);
        Vector256<float> px = Vector256.LoadUnsafe(ref qxr, lo), py = Vector256.LoadUnsafe(ref qyr, lo);
        Vector256<float> pz = Vector256.LoadUnsafe(ref qzr, lo), pw = Vector256.LoadUnsafe(ref qwr, lo);
        Vector256<float> sign = Vector256.LoadUnsafe(ref sg, lo);
        Vector256<float> nx = px, ny = py, nz = pz, nw = pw, ns = sign;
        Align256(ref nx, ref ny, ref nz, ref nw, ref ns, wx, wy, wz, speedSq, speed);
        nx.StoreUnsafe(ref qxr, lo);
        ny.StoreUnsafe(ref qyr, lo);
        nz.StoreUnsafe(ref qzr, lo);
        nw.StoreUnsafe(ref qwr, lo);
        ns.StoreUnsafe(ref sg, lo);
        wx.StoreUnsafe(ref vx, lo);
        wy.StoreUnsafe(ref vy, lo);
        wz.StoreUnsafe(ref vz, lo);

        StoreWidened256(Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostX), lo), ref MemoryMarshal.GetArrayDataReference(_cx), lo, hi);
        StoreWidened256(Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostY), lo), ref MemoryMarshal.GetArrayDataReference(_cy), lo, hi);
        StoreWidened256(Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostZ), lo), ref MemoryMarshal.GetArrayDataReference(_cz), lo, hi);

        Vector128<byte> flight = Vector128.CreateScalarUnsafe(Unsafe.ReadUnaligned<ulong>(ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_drivenFlight), first))).AsByte();
        (Vector128<uint> f0, Vector128<uint> f1) = Vector128.Widen(Vector128.WidenLower(flight));
        Vector256<uint> follows = Vector256.Create(f0, f1) & Vector256.Create((uint)FollowsHost);
        if (follows != Vector256<uint>.Zero)
        {
            Vector256<float> mask = Vector256.Equals(follows, Vector256.Create((uint)FollowsHost)).AsSingle();
            Vector256<float> hx = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQx), lo);
            Vector256<float> hy = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQy), lo);
            Vector256<float> hz = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQz), lo);
            Vector256<float> hw = Vector256.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_hostQw), lo);
            Vector256<float> length = Vector256.Sqrt(((hx * hx) + (hy * hy)) + ((hz * hz) + (hw * hw)));
            hx /= length;
            hy /= length;
            hz /= length;
            hw /= length;
            Vector256<float> signBit = Vector256.Create(-0f);
            Vector256<float> lx = nx ^ signBit, ly = ny ^ signBit, lz = nz ^ signBit, lw = nw;
            Vector256<float> rx = ((((hx * lw) + (hw * lx)) + (hz * ly)) - (hy * lz));
            Vector256<float> ry = ((((hy * lw) - (hz * lx)) + (hw * ly)) + (hx * lz));
            Vector256<float> rz = ((((hz * lw) + (hy * lx)) - (hx * ly)) + (hw * lz));
            Vector256<float> rw = ((((hw * lw) - (hx * lx)) - (hy * ly)) - (hz * lz));
            Vector256.ConditionalSelect(mask, rx, sx).StoreUnsafe(ref shx, lo);
            Vector256.ConditionalSelect(mask, ry, sy).StoreUnsafe(ref shy, lo);
            Vector256.ConditionalSelect(mask, rz, sz).StoreUnsafe(ref shz, lo);
            Vector256.ConditionalSelect(mask, rw, sw).StoreUnsafe(ref shw, lo);
        }

        if (scalarLanes != 0)
        {
            RealignSteady(first, scalarLanes, px.ToVector512Unsafe(), py.ToVector512Unsafe(), pz.ToVector512Unsafe(), pw.ToVector512Unsafe(), sign.ToVector512Unsafe(), fx.ToVector512Unsafe(), fy.ToVector512Unsafe(), fz.ToVector512Unsafe());
        }
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void StoreWidened512(Vector512<float> value, ref double destination, nuint lo, nuint hi)
    {
        (Vector512<double> low, Vector512<double> high) = Vector512.Widen(value);
        low.StoreUnsafe(ref destination, lo);
        high.StoreUnsafe(ref destination, hi);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void StoreWidened256(Vector256<float> value, ref double destination, nuint lo, nuint hi)
    {
        (Vector256<double> low, Vector256<double> high) = Vector256.Widen(value);
        low.StoreUnsafe(ref destination, lo);
        high.StoreUnsafe(ref destination, hi);
    }

    /// <summary>
    /// Realigns the <paramref name="lanes"/> of the steady block at <paramref name="first"/> whose path may pass its apex
    /// or run steep (<see cref="RealignAlongPath"/>, from the velocity at the step start), then turns the rest shape into
    /// their new frame again.
    /// </summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private void RealignSteady(int first, uint lanes, Vector512<float> qx, Vector512<float> qy, Vector512<float> qz, Vector512<float> qw, Vector512<float> sign, Vector512<float> fx, Vector512<float> fy, Vector512<float> fz)
    {
        RealignAlongPath(first, lanes, qx, qy, qz, qw, sign, fx, fy, fz);
        while (lanes != 0)
        {
            int b = first + BitOperations.TrailingZeroCount(lanes);
            lanes &= lanes - 1;
            if (FollowsHostOrientation(b))
            {
                SetShapeRotation(b, Quaternion.Conjugate(OrientationOf(b)) * HostOrientationOf(b));
            }
        }
    }
}
