using System;
using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The free pass (paper §3.2 at scale): bodies that are free, on time and out of every collider's reach until after the
/// step (<c>_clearUntil[i] &gt;= end</c>) are advanced 16 at a time with <see cref="Vector512{T}"/> (8 at a time with
/// <see cref="Vector256{T}"/>), the rest of a run by <see cref="AdvanceFreeScalar"/>; a block of 16 that mixes clear
/// bodies with others takes one masked block for its clear ones (<see cref="AdvanceMixedBlock512"/>). Every lane repeats the scalar
/// routine's float and double operations in the same order (no fused multiply-add, the same square roots and
/// divisions), so the results are bit-identical whichever width advances a body: the choice depends on where a body
/// sits in its run, never on its results. The hold speed, the forward-sign flip and the segment re-base are lane
/// masks; the rare branches the vectors do not follow (<see cref="Alignment.AlignAlongPath"/>: a path through its apex
/// within the step, a steep path near its apex) are redone by the scalar code for the lanes that may take them
/// (<see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector3, float)"/>). The pose at the
/// step start is captured into <c>_previous</c> in the same pass (transposed with AVX-512 permutes, or per body).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Which vector width the free pass uses.</summary>
    internal enum FreePassWidth : byte
    {
        /// <summary>The widest the CPU accelerates (<see cref="Vector512"/>, else <see cref="Vector256"/>, else scalar).</summary>
        Auto,

        /// <summary>Blocks of 16 bodies, then blocks of 8, then scalar.</summary>
        Vector512,

        /// <summary>Blocks of 8 bodies, then scalar.</summary>
        Vector256,

        /// <summary>Every body through <see cref="AdvanceFreeScalar"/> (the reference the vector widths must equal).</summary>
        Scalar,
    }

    /// <summary>The width Auto resolves to on this CPU.</summary>
    private static readonly FreePassWidth AutoWidth =
        Vector512.IsHardwareAccelerated ? FreePassWidth.Vector512 :
        Vector256.IsHardwareAccelerated ? FreePassWidth.Vector256 : FreePassWidth.Scalar;

    private FreePassWidth _freePassWidth = AutoWidth;

    /// <summary>
    /// The width the free pass uses (tests force each one to compare them; Auto restores the CPU's widest). Forcing a
    /// width the CPU does not accelerate still gives the same results, only slower.
    /// </summary>
    internal FreePassWidth FreeWidth
    {
        get => _freePassWidth;
        set => _freePassWidth = value == FreePassWidth.Auto ? AutoWidth : value;
    }

    /// <summary>How many bodies a step ending at <paramref name="end"/> would hand to the free pass (tests).</summary>
    internal int CountClear(double end)
    {
        int count = 0;
        for (int i = 0; i < _bodyHighWater; i++)
        {
            count += _clearUntil[i] >= end ? 1 : 0;
        }

        return count;
    }

    /// <summary>Body <paramref name="body"/>'s pose captured at the start of the last step (tests).</summary>
    internal PoseSample PreviousOf(BodyId body) => _previous[Resolve(body, nameof(body))];

    /// <summary>The world time body <paramref name="body"/>'s ballistic segment starts at (tests).</summary>
    internal double SegmentStart(BodyId body) => _ot[Resolve(body, nameof(body))];

    /// <summary>
    /// Advances the run of clear bodies that starts at <paramref name="first"/> (bodies before <paramref name="last"/>
    /// with <c>_clearUntil &gt;= end</c>, which implies alive and free) to <paramref name="end"/>, capturing each one's
    /// pose at the step start first; returns the length of the run (0 when body <paramref name="first"/> is not clear).
    /// </summary>
    private int AdvanceClearRun(int first, int last, double end)
    {
        double[] clearUntil = _clearUntil;
        if (!(clearUntil[first] >= end))
        {
            // Not clear itself: no block from it is, and the passes' set-up (their gravity terms, the array references) is
            // not paid for every colliding, resting or lifted body, one at a time.
            return 0;
        }

        int i = first;
        FreePassWidth width = _freePassWidth;
        if (width == FreePassWidth.Vector512)
        {
            i = AdvanceFree512(i, last, end);
        }

        if (width is FreePassWidth.Vector512 or FreePassWidth.Vector256)
        {
            i = AdvanceFree256(i, last, end);
        }

        while (i < last && clearUntil[i] >= end)
        {
            if (width == FreePassWidth.Vector512 && MixedBlockLanes(i, last, end) != 0u)
            {
                // Enough of the 16 from here are clear for a mixed block (StepBodies takes it from this body): one by one,
                // a clear body among colliding ones cost about as much as a colliding one.
                break;
            }

            _previous[i] = SampleOf(i);
            AdvanceFreeScalar(i, end);
            i++;
        }

        return i - first;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool AllClear512(int i, double end) => AllClear512(ref MemoryMarshal.GetArrayDataReference(_clearUntil), i, end);

    /// <summary>Whether the 16 clearances from <paramref name="i"/> in the array at <paramref name="clear"/> all reach <paramref name="end"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool AllClear512(ref double clear, int i, double end)
    {
        Vector512<double> e = Vector512.Create(end);
        return Vector512.GreaterThanOrEqualAll(Vector512.LoadUnsafe(ref clear, (nuint)i), e) &&
               Vector512.GreaterThanOrEqualAll(Vector512.LoadUnsafe(ref clear, (nuint)i + 8), e);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool AllClear256(int i, double end) => AllClear256(ref MemoryMarshal.GetArrayDataReference(_clearUntil), i, end);

    /// <summary>Whether the 8 clearances from <paramref name="i"/> in the array at <paramref name="clear"/> all reach <paramref name="end"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool AllClear256(ref double clear, int i, double end)
    {
        Vector256<double> e = Vector256.Create(end);
        return Vector256.GreaterThanOrEqualAll(Vector256.LoadUnsafe(ref clear, (nuint)i), e) &&
               Vector256.GreaterThanOrEqualAll(Vector256.LoadUnsafe(ref clear, (nuint)i + 4), e);
    }

    /// <summary>
    /// True when <see cref="PoseSample"/> is laid out as the vector capture writes it: centre (3 doubles) at 0,
    /// orientation (4 floats) at 24, stretch at 40, mode (a byte) at 44, 48 bytes in all.
    /// </summary>
    private static readonly bool PoseSampleLayout = CheckPoseSampleLayout();

    private static bool CheckPoseSampleLayout()
    {
        PoseSample p = default;
        ref byte start = ref Unsafe.As<PoseSample, byte>(ref p);
        return Unsafe.SizeOf<PoseSample>() == 48 && Unsafe.SizeOf<Double3>() == 24 &&
               Unsafe.ByteOffset(ref start, ref Unsafe.As<Quaternion, byte>(ref p.Orientation)) == 24 &&
               Unsafe.ByteOffset(ref start, ref Unsafe.As<float, byte>(ref p.Stretch)) == 40 &&
               Unsafe.ByteOffset(ref start, ref Unsafe.As<BodyMode, byte>(ref p.Mode)) == 44 &&
               Unsafe.SizeOf<BodyMode>() == 1 && (byte)BodyMode.FreeSpace == 0;
    }

    /// <summary>Captures the pose at the step start of clear bodies [<paramref name="first"/>, +<paramref name="count"/>) (what <see cref="SampleOf"/> gives: their mode is free space).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void CapturePrevious(int first, int count)
    {
        Debug.Assert(first >= 0 && first + count <= _bodyHighWater, "capture inside the bodies");
        CapturePrevious(
            ref MemoryMarshal.GetArrayDataReference(_previous), first, count,
            ref MemoryMarshal.GetArrayDataReference(_cx), ref MemoryMarshal.GetArrayDataReference(_cy), ref MemoryMarshal.GetArrayDataReference(_cz),
            ref MemoryMarshal.GetArrayDataReference(_qx), ref MemoryMarshal.GetArrayDataReference(_qy), ref MemoryMarshal.GetArrayDataReference(_qz), ref MemoryMarshal.GetArrayDataReference(_qw),
            ref MemoryMarshal.GetArrayDataReference(_stretch));
    }

    /// <summary>
    /// <see cref="CapturePrevious(int, int)"/> from the arrays' first elements, which the passes take once before their
    /// loop (read from the world's fields inside it, every block would load them again: a store to an array may, as
    /// far as the JIT knows, change a field).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void CapturePrevious(ref PoseSample previous, int first, int count, ref double cx, ref double cy, ref double cz, ref float qx, ref float qy, ref float qz, ref float qw, ref float stretch)
    {
        for (int b = first; b < first + count; b++)
        {
            ref PoseSample p = ref Unsafe.Add(ref previous, b);
            p.Center = new Double3(Unsafe.Add(ref cx, b), Unsafe.Add(ref cy, b), Unsafe.Add(ref cz, b));
            p.Orientation = new Quaternion(Unsafe.Add(ref qx, b), Unsafe.Add(ref qy, b), Unsafe.Add(ref qz, b), Unsafe.Add(ref qw, b));
            p.Stretch = Unsafe.Add(ref stretch, b);
            p.Mode = BodyMode.FreeSpace;
        }
    }

    /// <summary>
    /// <see cref="CapturePrevious(int, int)"/> for the 16 bodies from <paramref name="first"/> with AVX-512 permutes: the
    /// structure-of-arrays state is transposed into 16 <see cref="PoseSample"/> records (768 bytes, 12 full stores).
    /// Each record is three 16-byte chunks: A = (cx, cy), B = (cz, qx, qy), C = (qz, qw, stretch, mode 0 + padding 0);
    /// four records are the 12 chunks A0 B0 C0 A1 | B1 C1 A2 B2 | C2 A3 B3 C3, built from a vector of the four A
    /// chunks and one of the B chunks (a two-source permute each) blended with one of the C chunks in the order C2 C1 C0 C3.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void CapturePrevious512(int first)
    {
        Debug.Assert(first >= 0 && first + 16 <= _bodyHighWater, "capture inside the bodies");
        CapturePrevious512(
            ref MemoryMarshal.GetArrayDataReference(_previous), first,
            ref MemoryMarshal.GetArrayDataReference(_cx), ref MemoryMarshal.GetArrayDataReference(_cy), ref MemoryMarshal.GetArrayDataReference(_cz),
            ref MemoryMarshal.GetArrayDataReference(_qx), ref MemoryMarshal.GetArrayDataReference(_qy), ref MemoryMarshal.GetArrayDataReference(_qz), ref MemoryMarshal.GetArrayDataReference(_qw),
            ref MemoryMarshal.GetArrayDataReference(_stretch));
    }

    /// <summary><see cref="CapturePrevious512(int)"/> from the arrays' first elements (see <see cref="CapturePrevious(ref PoseSample, int, int, ref double, ref double, ref double, ref float, ref float, ref float, ref float, ref float)"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void CapturePrevious512(ref PoseSample previous, int first, ref double cx, ref double cy, ref double cz, ref float qxr, ref float qyr, ref float qzr, ref float qwr, ref float str)
    {
        if (!Avx512F.IsSupported || !PoseSampleLayout)
        {
            CapturePrevious(ref previous, first, 16, ref cx, ref cy, ref cz, ref qxr, ref qyr, ref qzr, ref qwr, ref str);
            return;
        }

        nuint at = (nuint)first;
        CapturePrevious512(ref previous, first, ref cx, ref cy, ref cz, Vector512.LoadUnsafe(ref qxr, at), Vector512.LoadUnsafe(ref qyr, at), Vector512.LoadUnsafe(ref qzr, at), Vector512.LoadUnsafe(ref qwr, at), Vector512.LoadUnsafe(ref str, at));
    }

    /// <summary>
    /// <see cref="CapturePrevious512(int)"/> with the orientation and stretch of the 16 bodies loaded.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void CapturePrevious512(ref PoseSample previous, int first, ref double cx, ref double cy, ref double cz, Vector512<float> qx, Vector512<float> qy, Vector512<float> qz, Vector512<float> qw, Vector512<float> stretch)
    {
        Debug.Assert(Avx512F.IsSupported && PoseSampleLayout, "the caller checked the vector capture applies");
        nuint lo = (nuint)first, hi = lo + 8;
        ref double dst = ref Unsafe.As<PoseSample, double>(ref Unsafe.Add(ref previous, first));
        Vector512<uint> st = stretch.AsUInt32();

        // (qx, qy) and (qz, qw) of bodies 0-7 and 8-15 as one qword per body; stretch zero-extended (mode 0, padding 0).
        Vector512<int> low8 = Vector512.Create(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
        Vector512<int> high8 = Vector512.Create(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
        Vector512<double> qxyLo = Avx512F.PermuteVar16x32x2(qx, low8, qy).AsDouble(), qxyHi = Avx512F.PermuteVar16x32x2(qx, high8, qy).AsDouble();
        Vector512<double> qzwLo = Avx512F.PermuteVar16x32x2(qz, low8, qw).AsDouble(), qzwHi = Avx512F.PermuteVar16x32x2(qz, high8, qw).AsDouble();
        Vector512<double> smLo = Vector512.WidenLower(st).AsDouble(), smHi = Vector512.WidenUpper(st).AsDouble();

        Vector512<double> cxLo = Vector512.LoadUnsafe(ref cx, lo), cyLo = Vector512.LoadUnsafe(ref cy, lo), czLo = Vector512.LoadUnsafe(ref cz, lo);
        Vector512<double> cxHi = Vector512.LoadUnsafe(ref cx, hi), cyHi = Vector512.LoadUnsafe(ref cy, hi), czHi = Vector512.LoadUnsafe(ref cz, hi);
        Capture4(ref dst, 0, 0, cxLo, cyLo, czLo, qxyLo, qzwLo, smLo);
        Capture4(ref dst, 24, 4, cxLo, cyLo, czLo, qxyLo, qzwLo, smLo);
        Capture4(ref dst, 48, 0, cxHi, cyHi, czHi, qxyHi, qzwHi, smHi);
        Capture4(ref dst, 72, 4, cxHi, cyHi, czHi, qxyHi, qzwHi, smHi);
    }

    /// <summary>
    /// Writes the four records of bodies <paramref name="body"/>..+3 of a half block (one qword per body and field in
    /// each vector) at <paramref name="offset"/> doubles from <paramref name="dst"/>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Capture4(ref double dst, nuint offset, long body, Vector512<double> cx, Vector512<double> cy, Vector512<double> cz, Vector512<double> qxy, Vector512<double> qzw, Vector512<double> sm)
    {
        long b = body;
        // The A and B chunks of the four bodies in order; the C chunks in the order C2 C1 C0 C3.
        Vector512<long> pairs = Vector512.Create(b, b + 8, b + 1, b + 9, b + 2, b + 10, b + 3, b + 11);
        Vector512<double> a = Avx512F.PermuteVar8x64x2(cx, pairs, cy);
        Vector512<double> bc = Avx512F.PermuteVar8x64x2(cz, pairs, qxy);
        Vector512<double> c = Avx512F.PermuteVar8x64x2(qzw, Vector512.Create(b + 2, b + 10, b + 1, b + 9, b, b + 8, b + 3, b + 11), sm);
        // A0 B0 C0 A1 | B1 C1 A2 B2 | C2 A3 B3 C3 (qword indices into a:bc; the C chunks are blended in where the mask is set).
        Vector512<double> o0 = Avx512F.PermuteVar8x64x2(a, Vector512.Create(0L, 1, 8, 9, 0, 0, 2, 3), bc);
        Vector512<double> o1 = Avx512F.PermuteVar8x64x2(a, Vector512.Create(10L, 11, 0, 0, 4, 5, 12, 13), bc);
        Vector512<double> o2 = Avx512F.PermuteVar8x64x2(a, Vector512.Create(0L, 0, 6, 7, 14, 15, 0, 0), bc);
        Vector512.ConditionalSelect(Vector512.Create(0L, 0, 0, 0, -1, -1, 0, 0).AsDouble(), c, o0).StoreUnsafe(ref dst, offset);
        Vector512.ConditionalSelect(Vector512.Create(0L, 0, -1, -1, 0, 0, 0, 0).AsDouble(), c, o1).StoreUnsafe(ref dst, offset + 8);
        Vector512.ConditionalSelect(Vector512.Create(-1L, -1, 0, 0, 0, 0, -1, -1).AsDouble(), c, o2).StoreUnsafe(ref dst, offset + 16);
    }

    /// <summary>
    /// <see cref="AdvanceFreeScalar"/> for blocks of 16 clear bodies from <paramref name="first"/> on (lane by lane, with
    /// the pose capture at the step start) while a whole block before <paramref name="last"/> is clear; returns the
    /// first body it did not advance. Keep <see cref="AdvanceFree256"/> the same code at half the width.
    /// </summary>
    private int AdvanceFree512(int first, int last, double time)
    {
        ref double ox = ref MemoryMarshal.GetArrayDataReference(_ox), oy = ref MemoryMarshal.GetArrayDataReference(_oy), oz = ref MemoryMarshal.GetArrayDataReference(_oz);
        ref double ot = ref MemoryMarshal.GetArrayDataReference(_ot);
        ref double cx = ref MemoryMarshal.GetArrayDataReference(_cx), cy = ref MemoryMarshal.GetArrayDataReference(_cy), cz = ref MemoryMarshal.GetArrayDataReference(_cz);
        ref float ovx = ref MemoryMarshal.GetArrayDataReference(_ovx), ovy = ref MemoryMarshal.GetArrayDataReference(_ovy), ovz = ref MemoryMarshal.GetArrayDataReference(_ovz);
        ref float vx = ref MemoryMarshal.GetArrayDataReference(_vx), vy = ref MemoryMarshal.GetArrayDataReference(_vy), vz = ref MemoryMarshal.GetArrayDataReference(_vz);
        ref float qxr = ref MemoryMarshal.GetArrayDataReference(_qx), qyr = ref MemoryMarshal.GetArrayDataReference(_qy);
        ref float qzr = ref MemoryMarshal.GetArrayDataReference(_qz), qwr = ref MemoryMarshal.GetArrayDataReference(_qw);
        ref float sg = ref MemoryMarshal.GetArrayDataReference(_sign), st = ref MemoryMarshal.GetArrayDataReference(_stretch);
        ref float smax = ref MemoryMarshal.GetArrayDataReference(_maxStretch), kstr = ref MemoryMarshal.GetArrayDataReference(_stretchRate);
        ref PoseSample previous = ref MemoryMarshal.GetArrayDataReference(_previous);
        float gxs = _gravity.X, gys = _gravity.Y, gzs = _gravity.Z;
        Vector512<float> gx = Vector512.Create(gxs), gy = Vector512.Create(gys), gz = Vector512.Create(gzs);
        Vector512<float> one = Vector512.Create(1f);
        Vector512<double> timeV = Vector512.Create(time);
        float gg = (gxs * gxs) + (gys * gys) + (gzs * gzs);
        bool pathRules = gg > 0f;
        var path = new PathGravity512(_gravity, gg);
        ref double clear = ref MemoryMarshal.GetArrayDataReference(_clearUntil);
        int i = first;
        for (; last - i >= 16 && AllClear512(ref clear, i, time); i += 16)
        {
            Debug.Assert(i + 16 <= _bodyHighWater, "capture inside the bodies");
            // (The capture loads the orientation and stretch itself, and the step below again: holding them across
            // the capture's permutes spilled vector registers, a store and a load each instead of a second L1 load.)
            CapturePrevious512(ref previous, i, ref cx, ref cy, ref cz, ref qxr, ref qyr, ref qzr, ref qwr, ref st);
            nuint lo = (nuint)i, hi = lo + 8;
            // Ballistic segment: local time in double then float; the centre is the origin (double) plus a float offset.
            Vector512<float> t = Vector512.Narrow(timeV - Vector512.LoadUnsafe(ref ot, lo), timeV - Vector512.LoadUnsafe(ref ot, hi));
            Vector512<float> v0x = Vector512.LoadUnsafe(ref ovx, lo), v0y = Vector512.LoadUnsafe(ref ovy, lo), v0z = Vector512.LoadUnsafe(ref ovz, lo);
            Vector512<float> ht = Vector512.Create(0.5f) * t;
            Vector512<float> dx = (v0x + (ht * gx)) * t;
            Vector512<float> dy = (v0y + (ht * gy)) * t;
            Vector512<float> dz = (v0z + (ht * gz)) * t;
            (Vector512<double> dxLo, Vector512<double> dxHi) = Vector512.Widen(dx);
            (Vector512<double> dyLo, Vector512<double> dyHi) = Vector512.Widen(dy);
            (Vector512<double> dzLo, Vector512<double> dzHi) = Vector512.Widen(dz);
            (Vector512.LoadUnsafe(ref ox, lo) + dxLo).StoreUnsafe(ref cx, lo);
            (Vector512.LoadUnsafe(ref ox, hi) + dxHi).StoreUnsafe(ref cx, hi);
            (Vector512.LoadUnsafe(ref oy, lo) + dyLo).StoreUnsafe(ref cy, lo);
            (Vector512.LoadUnsafe(ref oy, hi) + dyHi).StoreUnsafe(ref cy, hi);
            (Vector512.LoadUnsafe(ref oz, lo) + dzLo).StoreUnsafe(ref cz, lo);
            (Vector512.LoadUnsafe(ref oz, hi) + dzHi).StoreUnsafe(ref cz, hi);
            Vector512<float> wx = v0x + (gx * t), wy = v0y + (gy * t), wz = v0z + (gz * t);

            // Stretch from speed.
            Vector512<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
            Vector512<float> speed = Vector512.Sqrt(speedSq);
            Vector512<float> k = Vector512.LoadUnsafe(ref kstr, lo) * speed;
            (((k * Vector512.LoadUnsafe(ref smax, lo)) + one) / (k + one)).StoreUnsafe(ref st, lo);

            // Alignment along the path: lanes through their apex in the step, or steep and near it, are redone by the scalar code.
            Vector512<float> fx = Vector512.LoadUnsafe(ref vx, lo), fy = Vector512.LoadUnsafe(ref vy, lo), fz = Vector512.LoadUnsafe(ref vz, lo);
            uint scalarLanes = pathRules ? AlongPathLanes512(fx, fy, fz, wx, wy, wz, path) : 0u;
            if (scalarLanes != 0 && RealignKeepsVectorAlign)
            {
                // Lanes whose rules come to the plain align keep the one below (RealignAlongPath would keep it too).
                scalarLanes &= ~PlainAlongPathLanes512(fx, fy, fz, wx, wy, wz, _gravity, gg);
            }

            // Align with the new velocity: the minimal rotation of the principal axis onto it (Alignment.Align).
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
            // Re-base old or long segments: t > RebaseSeconds || MathF.Max(|dx|, MathF.Max(|dy|, |dz|)) > RebaseDistance,
            // where a NaN displacement makes the maximum NaN (no re-base by distance).
            Vector512<float> far = Vector512.GreaterThan(Vector512.Abs(dx), Vector512.Create(RebaseDistance)) |
                                  Vector512.GreaterThan(Vector512.Abs(dy), Vector512.Create(RebaseDistance)) |
                                  Vector512.GreaterThan(Vector512.Abs(dz), Vector512.Create(RebaseDistance));
            Vector512<float> numbers = Vector512.Equals(dx, dx) & Vector512.Equals(dy, dy) & Vector512.Equals(dz, dz);
            Vector512<float> rebase = Vector512.GreaterThan(t, Vector512.Create(RebaseSeconds)) | (far & numbers);
            if (rebase != Vector512<float>.Zero)
            {
                (Vector512<long> lowLanes, Vector512<long> highLanes) = Vector512.Widen(rebase.AsInt32());
                Vector512<double> low = lowLanes.AsDouble(), high = highLanes.AsDouble();
                Vector512.ConditionalSelect(low, Vector512.LoadUnsafe(ref cx, lo), Vector512.LoadUnsafe(ref ox, lo)).StoreUnsafe(ref ox, lo);
                Vector512.ConditionalSelect(high, Vector512.LoadUnsafe(ref cx, hi), Vector512.LoadUnsafe(ref ox, hi)).StoreUnsafe(ref ox, hi);
                Vector512.ConditionalSelect(low, Vector512.LoadUnsafe(ref cy, lo), Vector512.LoadUnsafe(ref oy, lo)).StoreUnsafe(ref oy, lo);
                Vector512.ConditionalSelect(high, Vector512.LoadUnsafe(ref cy, hi), Vector512.LoadUnsafe(ref oy, hi)).StoreUnsafe(ref oy, hi);
                Vector512.ConditionalSelect(low, Vector512.LoadUnsafe(ref cz, lo), Vector512.LoadUnsafe(ref oz, lo)).StoreUnsafe(ref oz, lo);
                Vector512.ConditionalSelect(high, Vector512.LoadUnsafe(ref cz, hi), Vector512.LoadUnsafe(ref oz, hi)).StoreUnsafe(ref oz, hi);
                Vector512.ConditionalSelect(low, timeV, Vector512.LoadUnsafe(ref ot, lo)).StoreUnsafe(ref ot, lo);
                Vector512.ConditionalSelect(high, timeV, Vector512.LoadUnsafe(ref ot, hi)).StoreUnsafe(ref ot, hi);
                Vector512.ConditionalSelect(rebase, wx, v0x).StoreUnsafe(ref ovx, lo);
                Vector512.ConditionalSelect(rebase, wy, v0y).StoreUnsafe(ref ovy, lo);
                Vector512.ConditionalSelect(rebase, wz, v0z).StoreUnsafe(ref ovz, lo);
            }

            // Last, so that no vector is live across the call (the call would spill every one of them).
            if (scalarLanes != 0)
            {
                RealignAlongPath(i, scalarLanes, px, py, pz, pw, sign, fx, fy, fz);
            }
        }

        return i;
    }

    /// <summary><see cref="AdvanceFree512"/> at 8 bodies a block (the fallback without AVX-512, and the end of a run); returns the first body it did not advance.</summary>
    private int AdvanceFree256(int first, int last, double time)
    {
        ref double ox = ref MemoryMarshal.GetArrayDataReference(_ox), oy = ref MemoryMarshal.GetArrayDataReference(_oy), oz = ref MemoryMarshal.GetArrayDataReference(_oz);
        ref double ot = ref MemoryMarshal.GetArrayDataReference(_ot);
        ref double cx = ref MemoryMarshal.GetArrayDataReference(_cx), cy = ref MemoryMarshal.GetArrayDataReference(_cy), cz = ref MemoryMarshal.GetArrayDataReference(_cz);
        ref float ovx = ref MemoryMarshal.GetArrayDataReference(_ovx), ovy = ref MemoryMarshal.GetArrayDataReference(_ovy), ovz = ref MemoryMarshal.GetArrayDataReference(_ovz);
        ref float vx = ref MemoryMarshal.GetArrayDataReference(_vx), vy = ref MemoryMarshal.GetArrayDataReference(_vy), vz = ref MemoryMarshal.GetArrayDataReference(_vz);
        ref float qxr = ref MemoryMarshal.GetArrayDataReference(_qx), qyr = ref MemoryMarshal.GetArrayDataReference(_qy);
        ref float qzr = ref MemoryMarshal.GetArrayDataReference(_qz), qwr = ref MemoryMarshal.GetArrayDataReference(_qw);
        ref float sg = ref MemoryMarshal.GetArrayDataReference(_sign), st = ref MemoryMarshal.GetArrayDataReference(_stretch);
        ref float smax = ref MemoryMarshal.GetArrayDataReference(_maxStretch), kstr = ref MemoryMarshal.GetArrayDataReference(_stretchRate);
        ref PoseSample previous = ref MemoryMarshal.GetArrayDataReference(_previous);
        float gxs = _gravity.X, gys = _gravity.Y, gzs = _gravity.Z;
        Vector256<float> gx = Vector256.Create(gxs), gy = Vector256.Create(gys), gz = Vector256.Create(gzs);
        Vector256<float> one = Vector256.Create(1f), two = Vector256.Create(2f);
        Vector256<float> signBit = Vector256.Create(-0f);
        Vector256<double> timeV = Vector256.Create(time);
        float gg = (gxs * gxs) + (gys * gys) + (gzs * gzs);
        bool pathRules = gg > 0f;
        var path = new PathGravity256(_gravity, gg);
        ref double clear = ref MemoryMarshal.GetArrayDataReference(_clearUntil);
        int i = first;
        for (; last - i >= 8 && AllClear256(ref clear, i, time); i += 8)
        {
            CapturePrevious(ref previous, i, 8, ref cx, ref cy, ref cz, ref qxr, ref qyr, ref qzr, ref qwr, ref st);
            nuint lo = (nuint)i, hi = lo + 4;
            Vector256<float> t = Vector256.Narrow(timeV - Vector256.LoadUnsafe(ref ot, lo), timeV - Vector256.LoadUnsafe(ref ot, hi));
            Vector256<float> v0x = Vector256.LoadUnsafe(ref ovx, lo), v0y = Vector256.LoadUnsafe(ref ovy, lo), v0z = Vector256.LoadUnsafe(ref ovz, lo);
            Vector256<float> ht = Vector256.Create(0.5f) * t;
            Vector256<float> dx = (v0x + (ht * gx)) * t;
            Vector256<float> dy = (v0y + (ht * gy)) * t;
            Vector256<float> dz = (v0z + (ht * gz)) * t;
            (Vector256<double> dxLo, Vector256<double> dxHi) = Vector256.Widen(dx);
            (Vector256<double> dyLo, Vector256<double> dyHi) = Vector256.Widen(dy);
            (Vector256<double> dzLo, Vector256<double> dzHi) = Vector256.Widen(dz);
            (Vector256.LoadUnsafe(ref ox, lo) + dxLo).StoreUnsafe(ref cx, lo);
            (Vector256.LoadUnsafe(ref ox, hi) + dxHi).StoreUnsafe(ref cx, hi);
            (Vector256.LoadUnsafe(ref oy, lo) + dyLo).StoreUnsafe(ref cy, lo);
            (Vector256.LoadUnsafe(ref oy, hi) + dyHi).StoreUnsafe(ref cy, hi);
            (Vector256.LoadUnsafe(ref oz, lo) + dzLo).StoreUnsafe(ref cz, lo);
            (Vector256.LoadUnsafe(ref oz, hi) + dzHi).StoreUnsafe(ref cz, hi);
            Vector256<float> wx = v0x + (gx * t), wy = v0y + (gy * t), wz = v0z + (gz * t);

            Vector256<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
            Vector256<float> speed = Vector256.Sqrt(speedSq);
            Vector256<float> k = Vector256.LoadUnsafe(ref kstr, lo) * speed;
            (((k * Vector256.LoadUnsafe(ref smax, lo)) + one) / (k + one)).StoreUnsafe(ref st, lo);

            Vector256<float> fx = Vector256.LoadUnsafe(ref vx, lo), fy = Vector256.LoadUnsafe(ref vy, lo), fz = Vector256.LoadUnsafe(ref vz, lo);
            uint scalarLanes = pathRules ? AlongPathLanes256(fx, fy, fz, wx, wy, wz, path) : 0u;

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
            // Re-base old or long segments: t > RebaseSeconds || MathF.Max(|dx|, MathF.Max(|dy|, |dz|)) > RebaseDistance,
            // where a NaN displacement makes the maximum NaN (no re-base by distance).
            Vector256<float> far = Vector256.GreaterThan(Vector256.Abs(dx), Vector256.Create(RebaseDistance)) |
                                  Vector256.GreaterThan(Vector256.Abs(dy), Vector256.Create(RebaseDistance)) |
                                  Vector256.GreaterThan(Vector256.Abs(dz), Vector256.Create(RebaseDistance));
            Vector256<float> numbers = Vector256.Equals(dx, dx) & Vector256.Equals(dy, dy) & Vector256.Equals(dz, dz);
            Vector256<float> rebase = Vector256.GreaterThan(t, Vector256.Create(RebaseSeconds)) | (far & numbers);
            if (rebase != Vector256<float>.Zero)
            {
                (Vector256<long> lowLanes, Vector256<long> highLanes) = Vector256.Widen(rebase.AsInt32());
                Vector256<double> low = lowLanes.AsDouble(), high = highLanes.AsDouble();
                Vector256.ConditionalSelect(low, Vector256.LoadUnsafe(ref cx, lo), Vector256.LoadUnsafe(ref ox, lo)).StoreUnsafe(ref ox, lo);
                Vector256.ConditionalSelect(high, Vector256.LoadUnsafe(ref cx, hi), Vector256.LoadUnsafe(ref ox, hi)).StoreUnsafe(ref ox, hi);
                Vector256.ConditionalSelect(low, Vector256.LoadUnsafe(ref cy, lo), Vector256.LoadUnsafe(ref oy, lo)).StoreUnsafe(ref oy, lo);
                Vector256.ConditionalSelect(high, Vector256.LoadUnsafe(ref cy, hi), Vector256.LoadUnsafe(ref oy, hi)).StoreUnsafe(ref oy, hi);
                Vector256.ConditionalSelect(low, Vector256.LoadUnsafe(ref cz, lo), Vector256.LoadUnsafe(ref oz, lo)).StoreUnsafe(ref oz, lo);
                Vector256.ConditionalSelect(high, Vector256.LoadUnsafe(ref cz, hi), Vector256.LoadUnsafe(ref oz, hi)).StoreUnsafe(ref oz, hi);
                Vector256.ConditionalSelect(low, timeV, Vector256.LoadUnsafe(ref ot, lo)).StoreUnsafe(ref ot, lo);
                Vector256.ConditionalSelect(high, timeV, Vector256.LoadUnsafe(ref ot, hi)).StoreUnsafe(ref ot, hi);
                Vector256.ConditionalSelect(rebase, wx, v0x).StoreUnsafe(ref ovx, lo);
                Vector256.ConditionalSelect(rebase, wy, v0y).StoreUnsafe(ref ovy, lo);
                Vector256.ConditionalSelect(rebase, wz, v0z).StoreUnsafe(ref ovz, lo);
            }

            // Last, so that no vector is live across the call (the call would spill every one of them).
            if (scalarLanes != 0)
            {
                RealignAlongPath(i, scalarLanes, px.ToVector512Unsafe(), py.ToVector512Unsafe(), pz.ToVector512Unsafe(), pw.ToVector512Unsafe(), sign.ToVector512Unsafe(), fx.ToVector512Unsafe(), fy.ToVector512Unsafe(), fz.ToVector512Unsafe());
            }
        }

        return i;
    }

    /// <summary>
    /// <see cref="Alignment.Align"/> lane by lane: turns (<paramref name="qx"/>, ..., <paramref name="qw"/>) and the
    /// forward <paramref name="sign"/> onto the velocity (<paramref name="vx"/>, <paramref name="vy"/>,
    /// <paramref name="vz"/>) whose squared length and length (its square root) are given, with the same operations
    /// in the same order; lanes below the hold speed keep their orientation and sign.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static void Align512(ref Vector512<float> qx, ref Vector512<float> qy, ref Vector512<float> qz, ref Vector512<float> qw, ref Vector512<float> sign, Vector512<float> vx, Vector512<float> vy, Vector512<float> vz, Vector512<float> speedSq, Vector512<float> speed)
    {
        Vector512<float> one = Vector512.Create(1f), two = Vector512.Create(2f), signBit = Vector512.Create(-0f);
        Vector512<float> px = qx, py = qy, pz = qz, pw = qw, s = sign;
        Vector512<float> inv = s / speed;
        Vector512<float> tx = vx * inv, ty = vy * inv, tz = vz * inv;
        Vector512<float> ax = one - (two * ((py * py) + (pz * pz)));
        Vector512<float> ay = two * ((px * py) + (pw * pz));
        Vector512<float> az = two * ((px * pz) - (pw * py));
        Vector512<float> cos = ((ax * tx) + (ay * ty)) + (az * tz);
        // More than 90 degrees: the forward direction changes sign (negations are sign-bit flips, as in scalar code).
        Vector512<float> flip = Vector512.LessThan(cos, Vector512<float>.Zero) & signBit;
        Vector512<float> flipped = s ^ flip;
        tx ^= flip;
        ty ^= flip;
        tz ^= flip;
        cos ^= flip;
        Vector512<float> w = one + cos;
        Vector512<float> kr = one / Vector512.Sqrt(two * w);
        Vector512<float> rx = ((ay * tz) - (az * ty)) * kr;
        Vector512<float> ry = ((az * tx) - (ax * tz)) * kr;
        Vector512<float> rz = ((ax * ty) - (ay * tx)) * kr;
        Vector512<float> rw = w * kr;
        Vector512<float> nx = ((rw * px) + (rx * pw)) + ((ry * pz) - (rz * py));
        Vector512<float> ny = ((rw * py) + (ry * pw)) + ((rz * px) - (rx * pz));
        Vector512<float> nz = ((rw * pz) + (rz * pw)) + ((rx * py) - (ry * px));
        Vector512<float> nw = (rw * pw) - (((rx * px) + (ry * py)) + (rz * pz));
        Vector512<float> m = Vector512.Create(0.5f) * (Vector512.Create(3f) - ((((nx * nx) + (ny * ny)) + (nz * nz)) + (nw * nw)));
        // Below the hold speed the orientation and the sign are kept.
        Vector512<float> held = Vector512.LessThan(speedSq, Vector512.Create(Alignment.HoldSpeed * Alignment.HoldSpeed));
        qx = Vector512.ConditionalSelect(held, px, nx * m);
        qy = Vector512.ConditionalSelect(held, py, ny * m);
        qz = Vector512.ConditionalSelect(held, pz, nz * m);
        qw = Vector512.ConditionalSelect(held, pw, nw * m);
        sign = Vector512.ConditionalSelect(held, s, flipped);
    }

    /// <summary>
    /// <see cref="Align512"/> at half the width (the free and driven passes' 8-wide blocks): turns (<paramref name="qx"/>, ..., <paramref name="qw"/>) and the
    /// forward <paramref name="sign"/> onto the velocity (<paramref name="vx"/>, <paramref name="vy"/>,
    /// <paramref name="vz"/>) whose squared length and length (its square root) are given, with the same operations
    /// in the same order; lanes below the hold speed keep their orientation and sign.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static void Align256(ref Vector256<float> qx, ref Vector256<float> qy, ref Vector256<float> qz, ref Vector256<float> qw, ref Vector256<float> sign, Vector256<float> vx, Vector256<float> vy, Vector256<float> vz, Vector256<float> speedSq, Vector256<float> speed)
    {
        Vector256<float> one = Vector256.Create(1f), two = Vector256.Create(2f), signBit = Vector256.Create(-0f);
        Vector256<float> px = qx, py = qy, pz = qz, pw = qw, s = sign;
        Vector256<float> inv = s / speed;
        Vector256<float> tx = vx * inv, ty = vy * inv, tz = vz * inv;
        Vector256<float> ax = one - (two * ((py * py) + (pz * pz)));
        Vector256<float> ay = two * ((px * py) + (pw * pz));
        Vector256<float> az = two * ((px * pz) - (pw * py));
        Vector256<float> cos = ((ax * tx) + (ay * ty)) + (az * tz);
        // More than 90 degrees: the forward direction changes sign (negations are sign-bit flips, as in scalar code).
        Vector256<float> flip = Vector256.LessThan(cos, Vector256<float>.Zero) & signBit;
        Vector256<float> flipped = s ^ flip;
        tx ^= flip;
        ty ^= flip;
        tz ^= flip;
        cos ^= flip;
        Vector256<float> w = one + cos;
        Vector256<float> kr = one / Vector256.Sqrt(two * w);
        Vector256<float> rx = ((ay * tz) - (az * ty)) * kr;
        Vector256<float> ry = ((az * tx) - (ax * tz)) * kr;
        Vector256<float> rz = ((ax * ty) - (ay * tx)) * kr;
        Vector256<float> rw = w * kr;
        Vector256<float> nx = ((rw * px) + (rx * pw)) + ((ry * pz) - (rz * py));
        Vector256<float> ny = ((rw * py) + (ry * pw)) + ((rz * px) - (rx * pz));
        Vector256<float> nz = ((rw * pz) + (rz * pw)) + ((rx * py) - (ry * px));
        Vector256<float> nw = (rw * pw) - (((rx * px) + (ry * py)) + (rz * pz));
        Vector256<float> m = Vector256.Create(0.5f) * (Vector256.Create(3f) - ((((nx * nx) + (ny * ny)) + (nz * nz)) + (nw * nw)));
        // Below the hold speed the orientation and the sign are kept.
        Vector256<float> held = Vector256.LessThan(speedSq, Vector256.Create(Alignment.HoldSpeed * Alignment.HoldSpeed));
        qx = Vector256.ConditionalSelect(held, px, nx * m);
        qy = Vector256.ConditionalSelect(held, py, ny * m);
        qz = Vector256.ConditionalSelect(held, pz, nz * m);
        qw = Vector256.ConditionalSelect(held, pw, nw * m);
        sign = Vector256.ConditionalSelect(held, s, flipped);
    }

    /// <summary>
    /// The lanes whose stretch of path from velocity (<paramref name="fx"/>, ..) to (<paramref name="tx"/>, ..) under
    /// gravity <paramref name="g"/> (<paramref name="gg"/> = |g|², must be &gt; 0) <see cref="Alignment.AlignAlongPath"/>
    /// may align otherwise than <see cref="Alignment.Align"/> onto the end velocity, so the scalar code must redo them:
    /// the path passes its apex in the stretch, or it is steep (speed across gravity under
    /// <see cref="Alignment.SteepSpeed"/>) and starts or ends inside its window (speed along gravity under the window, which is
    /// never above SteepSpeed). Both steep tests keep a margin (1.5 × SteepSpeed and 1e-5 of the speed), so a lane the
    /// scalar rule treats as steep is never missed whatever the round-off; lanes taken by the margin only cost a
    /// scalar call that gives the same result. No division: see <see cref="ApexLanes512(Vector512{float}, Vector512{float}, float)"/> and the steep test's
    /// multiplication by 1/gg (one rounding more in the along part, far inside the margin).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static uint AlongPathLanes512(Vector512<float> fx, Vector512<float> fy, Vector512<float> fz, Vector512<float> tx, Vector512<float> ty, Vector512<float> tz, Vector3 g, float gg) =>
        AlongPathLanes512(fx, fy, fz, tx, ty, tz, new PathGravity512(g, gg));

    /// <summary>
    /// The broadcast gravity terms of <see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector3, float)"/>,
    /// built once before a pass's loop (inside it every block would broadcast them again).
    /// </summary>
    internal readonly struct PathGravity512
    {
        public readonly Vector512<float> X, Y, Z, Squared, Inverse, Reach, Tiny, Huge;

        public PathGravity512(Vector3 g, float gg)
        {
            X = Vector512.Create(g.X);
            Y = Vector512.Create(g.Y);
            Z = Vector512.Create(g.Z);
            Squared = Vector512.Create(gg);
            Inverse = Vector512.Create(1f / gg);
            // (1.5 S)² with S² = gg / MaxApexTurnRate², and the bounds of ApexLanes512.
            Reach = Vector512.Create(gg * (2.25f / (Alignment.MaxApexTurnRate * Alignment.MaxApexTurnRate)));
            Tiny = Vector512.Create(MathF.Max(gg * ApexTiny, ApexTiny));
            Huge = Vector512.Create(gg * ApexHuge);
        }
    }

    /// <summary><see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector3, float)"/> with its gravity terms built.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static uint AlongPathLanes512(Vector512<float> fx, Vector512<float> fy, Vector512<float> fz, Vector512<float> tx, Vector512<float> ty, Vector512<float> tz, in PathGravity512 g)
    {
        Vector512<float> gx = g.X, gy = g.Y, gz = g.Z, ggV = g.Squared;
        Vector512<float> along = ((fx * gx) + (fy * gy)) + (fz * gz);
        Vector512<float> change = ((((tx - fx) * gx) + ((ty - fy) * gy)) + ((tz - fz) * gz));
        Vector512<float> lanes = ApexLanes512(along ^ Vector512.Create(-0f), change, g.Tiny, g.Huge);
        // Steep: |from across g|² < (1.5 S)² + 1e-10 |from|².
        Vector512<float> reach = g.Reach;
        Vector512<float> c = along * g.Inverse;
        Vector512<float> ax = fx - (gx * c), ay = fy - (gy * c), az = fz - (gz * c);
        Vector512<float> margin = Vector512.Create(1e-10f);
        Vector512<float> steep = Vector512.LessThan(((ax * ax) + (ay * ay)) + (az * az), reach + (margin * (((fx * fx) + (fy * fy)) + (fz * fz))));
        // In the window: (to . g)² / gg < (1.5 S)² + 1e-10 |to|².
        Vector512<float> alongTo = ((tx * gx) + (ty * gy)) + (tz * gz);
        Vector512<float> inside = Vector512.LessThan(alongTo * alongTo, ggV * (reach + (margin * (((tx * tx) + (ty * ty)) + (tz * tz)))));
        // Or starts in it: a start with no usable window turns onto its start's lean first (Alignment.AlignAlongPath),
        // which differs from the end velocity's alignment however far out of the window the stretch ends.
        Vector512<float> from = Vector512.LessThan(along * along, ggV * (reach + (margin * (((fx * fx) + (fy * fy)) + (fz * fz)))));
        // Or enters the hold band: a stretch that starts at or above the hold speed follows its lean where the velocity is
        // slower (Alignment.SteepTarget), outside the window too where gravity is weak, which the vectors would hold.
        Vector512<float> enters = Vector512.LessThan(((tx * tx) + (ty * ty)) + (tz * tz), Vector512.Create(HoldBandInside))
            & Vector512.GreaterThanOrEqual(((fx * fx) + (fy * fy)) + (fz * fz), Vector512.Create(HoldBandOutside));
        return (uint)(lanes | (steep & (inside | from | enters))).ExtractMostSignificantBits();
    }

    /// <summary>
    /// The lanes whose path from (<paramref name="fx"/>, <paramref name="fy"/>, <paramref name="fz"/>) to
    /// (<paramref name="tx"/>, <paramref name="ty"/>, <paramref name="tz"/>) <see cref="Alignment.AlignAlongPath"/> aligns
    /// by <see cref="Alignment.Align"/> onto the end velocity alone, decided with its own operations in the same order
    /// (<see cref="Alignment.AlignAlongPathBeforeVelocity"/>): a level path that passes no apex, or a steep one out of
    /// its window at both ends that passes no apex. A steep path that starts inside its window (its start lean needs the
    /// axis) is left out. The vector pass's alignment of such a lane is already the scalar one.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static uint PlainAlongPathLanes512(Vector512<float> fx, Vector512<float> fy, Vector512<float> fz, Vector512<float> tx, Vector512<float> ty, Vector512<float> tz, Vector3 gravity, float gg)
    {
        if (!(gg > Alignment.MinGravitySquared))
        {
            return uint.MaxValue;
        }

        float g = MathF.Sqrt(gg);
        float steep = Alignment.SteepSpeed(g);
        Vector512<float> gx = Vector512.Create(gravity.X), gy = Vector512.Create(gravity.Y), gz = Vector512.Create(gravity.Z);
        Vector512<float> gV = Vector512.Create(g), zero = Vector512<float>.Zero;
        Vector512<float> rise = ((fx * gx) + (fy * gy)) + (fz * gz);
        Vector512<float> alongFrom = rise / gV;
        Vector512<float> c = alongFrom / gV;
        Vector512<float> ax = fx - (gx * c), ay = fy - (gy * c), az = fz - (gz * c);
        // Vector3.LengthSquared as dpps sums it.
        Vector512<float> acrossSq = ((ax * ax) + (ay * ay)) + ((az * az) + zero);
        Vector512<float> isSteep = Vector512.LessThan(acrossSq, Vector512.Create(steep * steep));
        Vector512<float> alongTo = (((tx * gx) + (ty * gy)) + (tz * gz)) / gV;
        // Alignment.SteepWindow of the speed across.
        Vector512<float> window = Vector512.Sqrt((Vector512.Sqrt(acrossSq) * gV) / Vector512.Create(Alignment.MaxApexTurnRate));
        Vector512<float> outFrom = ~Vector512.LessThan(Vector512.Abs(alongFrom), window);
        Vector512<float> outTo = ~Vector512.LessThan(Vector512.Abs(alongTo), window);
        Vector512<float> through = Vector512.LessThan(alongFrom, zero) & Vector512.GreaterThan(alongTo, zero);
        // Nor a lane SteepTarget follows through the hold band (Alignment.FollowsInHoldBand), with a margin both ways:
        // a lane left out only goes on to the scalar rule, which is exact.
        Vector512<float> holdSq = Vector512.Create(Alignment.HoldSpeed * Alignment.HoldSpeed);
        Vector512<float> band = Vector512.GreaterThan(window, zero)
            & Vector512.LessThan(((tx * tx) + (ty * ty)) + (tz * tz), holdSq * Vector512.Create(1.01f))
            & Vector512.GreaterThanOrEqual(((fx * fx) + (fy * fy)) + (fz * fz), holdSq * Vector512.Create(0.99f));
        Vector512<float> steepPlain = isSteep & outFrom & outTo & ~through & ~band;
        Vector512<float> ggV = Vector512.Create(gg);
        Vector512<float> span = ((((tx - fx) * gx) + ((ty - fy) * gy)) + ((tz - fz) * gz)) / ggV;
        Vector512<float> apex = -rise / ggV;
        Vector512<float> apexIn = Vector512.GreaterThan(apex, zero) & Vector512.LessThanOrEqual(apex, span);
        Vector512<float> levelPlain = ~isSteep & ~apexIn;
        return (uint)(steepPlain | levelPlain).ExtractMostSignificantBits();
    }

    /// <summary><see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector3, float)"/> at 8 lanes (the same operations).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static uint AlongPathLanes256(Vector256<float> fx, Vector256<float> fy, Vector256<float> fz, Vector256<float> tx, Vector256<float> ty, Vector256<float> tz, Vector3 g, float gg) =>
        AlongPathLanes256(fx, fy, fz, tx, ty, tz, new PathGravity256(g, gg));

    /// <summary><see cref="PathGravity512"/> at 8 lanes.</summary>
    internal readonly struct PathGravity256
    {
        public readonly Vector256<float> X, Y, Z, Squared, Inverse, Reach, Tiny, Huge;

        public PathGravity256(Vector3 g, float gg)
        {
            X = Vector256.Create(g.X);
            Y = Vector256.Create(g.Y);
            Z = Vector256.Create(g.Z);
            Squared = Vector256.Create(gg);
            Inverse = Vector256.Create(1f / gg);
            Reach = Vector256.Create(gg * (2.25f / (Alignment.MaxApexTurnRate * Alignment.MaxApexTurnRate)));
            Tiny = Vector256.Create(MathF.Max(gg * ApexTiny, ApexTiny));
            Huge = Vector256.Create(gg * ApexHuge);
        }
    }

    /// <summary><see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, in PathGravity512)"/> at 8 lanes (the same operations).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static uint AlongPathLanes256(Vector256<float> fx, Vector256<float> fy, Vector256<float> fz, Vector256<float> tx, Vector256<float> ty, Vector256<float> tz, in PathGravity256 g)
    {
        Vector256<float> gx = g.X, gy = g.Y, gz = g.Z, ggV = g.Squared;
        Vector256<float> along = ((fx * gx) + (fy * gy)) + (fz * gz);
        Vector256<float> change = ((((tx - fx) * gx) + ((ty - fy) * gy)) + ((tz - fz) * gz));
        Vector256<float> lanes = ApexLanes256(along ^ Vector256.Create(-0f), change, g.Tiny, g.Huge);
        Vector256<float> reach = g.Reach;
        Vector256<float> c = along * g.Inverse;
        Vector256<float> ax = fx - (gx * c), ay = fy - (gy * c), az = fz - (gz * c);
        Vector256<float> margin = Vector256.Create(1e-10f);
        Vector256<float> steep = Vector256.LessThan(((ax * ax) + (ay * ay)) + (az * az), reach + (margin * (((fx * fx) + (fy * fy)) + (fz * fz))));
        Vector256<float> alongTo = ((tx * gx) + (ty * gy)) + (tz * gz);
        Vector256<float> inside = Vector256.LessThan(alongTo * alongTo, ggV * (reach + (margin * (((tx * tx) + (ty * ty)) + (tz * tz)))));
        // Or starts in it: a start with no usable window turns onto its start's lean first (Alignment.AlignAlongPath),
        // which differs from the end velocity's alignment however far out of the window the stretch ends.
        Vector256<float> from = Vector256.LessThan(along * along, ggV * (reach + (margin * (((fx * fx) + (fy * fy)) + (fz * fz)))));
        // Or enters the hold band: a stretch that starts at or above the hold speed follows its lean where the velocity is
        // slower (Alignment.SteepTarget), outside the window too where gravity is weak, which the vectors would hold.
        Vector256<float> enters = Vector256.LessThan(((tx * tx) + (ty * ty)) + (tz * tz), Vector256.Create(HoldBandInside))
            & Vector256.GreaterThanOrEqual(((fx * fx) + (fy * fy)) + (fz * fz), Vector256.Create(HoldBandOutside));
        return (lanes | (steep & (inside | from | enters))).ExtractMostSignificantBits();
    }

    /// <summary>
    /// The squared hold speed with a relative margin of 1e-5 either way (<see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, in PathGravity512)"/>):
    /// a lane whose squared speeds round otherwise than the scalar ones is still redone.
    /// </summary>
    private const float HoldBandInside = Alignment.HoldSpeed * Alignment.HoldSpeed * (1f + 1e-5f);

    /// <summary>The lower end of <see cref="HoldBandInside"/>'s margin.</summary>
    private const float HoldBandOutside = Alignment.HoldSpeed * Alignment.HoldSpeed * (1f - 1e-5f);

    /// <summary>1 - 2^-20: the relative margin of <see cref="ApexLanes512(Vector512{float}, Vector512{float}, float)"/>'s comparison.</summary>
    private const float ApexMargin = 1f - (1f / 1048576f);

    /// <summary>
    /// A superset of the lanes where <see cref="Alignment.AlignAlongPath"/> takes the apex (<c>apex &gt; 0 &amp;&amp;
    /// apex &lt;= span</c> with apex = fl(<paramref name="rise"/> / gg) and span = fl(<paramref name="change"/> / gg),
    /// the same numerators), without the two divisions. gg &gt; 0 keeps signs and order: apex &gt; 0 needs rise &gt; 0,
    /// and rise &lt;= change gives apex &lt;= span (rounding is monotone). The quotients of a rise &gt; change can
    /// still round to one float F: F normal means change &gt;= rise (1 - 1.2e-7), taken by the margin 2^-20 (whose
    /// own rounding is 6e-8 of it); F subnormal or zero means rise &lt; gg 2^-126, taken with rise &lt; gg 2^-100
    /// (and rise &lt; 2^-100, where the product rise x margin might round to rise itself); F infinite means change
    /// &gt;= gg FLT_MAX, taken with change &gt;= gg 2^126 (an infinite bound when gg &gt;= 4, where no finite change
    /// gets there). NaNs fail every comparison, as in the scalar test; gg at or below
    /// <see cref="Alignment.MinGravitySquared"/> (no apex rule at all) may flag lanes, which the scalar code redoes
    /// to the same result.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Vector512<float> ApexLanes512(Vector512<float> rise, Vector512<float> change, float gg) =>
        ApexLanes512(rise, change, Vector512.Create(MathF.Max(gg * ApexTiny, ApexTiny)), Vector512.Create(gg * ApexHuge));

    /// <summary><see cref="ApexLanes512(Vector512{float}, Vector512{float}, float)"/> with its bounds max(gg, 1) 2^-100 and gg 2^126 broadcast.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector512<float> ApexLanes512(Vector512<float> rise, Vector512<float> change, Vector512<float> tiny, Vector512<float> huge)
    {
        Vector512<float> near = Vector512.LessThanOrEqual(rise * Vector512.Create(ApexMargin), change) | Vector512.LessThan(rise, tiny) | Vector512.GreaterThanOrEqual(change, huge);
        return Vector512.GreaterThan(rise, Vector512<float>.Zero) & near;
    }

    /// <summary><see cref="ApexLanes512(Vector512{float}, Vector512{float}, float)"/> at 8 lanes (the same operations).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Vector256<float> ApexLanes256(Vector256<float> rise, Vector256<float> change, float gg) =>
        ApexLanes256(rise, change, Vector256.Create(MathF.Max(gg * ApexTiny, ApexTiny)), Vector256.Create(gg * ApexHuge));

    /// <summary><see cref="ApexLanes256(Vector256{float}, Vector256{float}, float)"/> with its bounds broadcast.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<float> ApexLanes256(Vector256<float> rise, Vector256<float> change, Vector256<float> tiny, Vector256<float> huge)
    {
        Vector256<float> near = Vector256.LessThanOrEqual(rise * Vector256.Create(ApexMargin), change) | Vector256.LessThan(rise, tiny) | Vector256.GreaterThanOrEqual(change, huge);
        return Vector256.GreaterThan(rise, Vector256<float>.Zero) & near;
    }

    /// <summary>2^-100: below this rise (or gg times it) a quotient by gg may be subnormal (see <see cref="ApexLanes512(Vector512{float}, Vector512{float}, float)"/>).</summary>
    private const float ApexTiny = 7.888609e-31f;

    /// <summary>2^126: a change of gg times this or more may have an infinite quotient by gg.</summary>
    private const float ApexHuge = 8.507059e37f;

    /// <summary>
    /// Redoes the alignment of the <paramref name="lanes"/> of the block at <paramref name="first"/> found by
    /// <see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector3, float)"/> (through or steep near the apex), with the scalar <see cref="Alignment.AlignAlongPath"/> from the lane's orientation, sign
    /// and velocity at the step start (<paramref name="qx"/>.. <paramref name="fz"/>) to its new velocity (stored). A lane
    /// whose rules come to the plain alignment onto its new velocity keeps the one the pass stored (the same bits).
    /// </summary>
    /// <returns>How many of the lanes kept the pass's own alignment (<see cref="RealignKeepsVectorAlign"/>).</returns>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private int RealignAlongPath(int first, uint lanes, Vector512<float> qx, Vector512<float> qy, Vector512<float> qz, Vector512<float> qw, Vector512<float> sign, Vector512<float> fx, Vector512<float> fy, Vector512<float> fz)
    {
        int kept = 0;
        while (lanes != 0)
        {
            int j = BitOperations.TrailingZeroCount(lanes);
            lanes &= lanes - 1;
            int b = first + j;
            var q = new Quaternion(qx.GetElement(j), qy.GetElement(j), qz.GetElement(j), qw.GetElement(j));
            float s = sign.GetElement(j);
            var from = new Vector3(fx.GetElement(j), fy.GetElement(j), fz.GetElement(j));
            var to = new Vector3(_vx[b], _vy[b], _vz[b]);
            if (RealignKeepsVectorAlign)
            {
                // The pass stored the lane's Align onto its new velocity from this orientation: where the path's rules
                // come to just that (a steep path out of its window at both ends, the near-apex band the lane test
                // cannot rule out), the stored alignment stands, and the scalar turn is not computed again.
                if (Alignment.AlignAlongPathBeforeVelocity(ref q, ref s, from, to, _gravity))
                {
                    SetOrientation(b, q);
                    _sign[b] = s;
                }
                else
                {
                    kept++;
                }

                continue;
            }

            Alignment.AlignAlongPath(ref q, ref s, from, to, _gravity);
            SetOrientation(b, q);
            _sign[b] = s;
        }

        return kept;
    }

    /// <summary>
    /// Whether the free passes keep a lane's vector alignment where the scalar rules reduce to it (<see cref="PlainAlongPathLanes512"/>,
    /// <see cref="RealignAlongPath"/>; tests switch it off to compare: every lane handed over is then aligned again by the scalar code).
    /// </summary>
    internal bool RealignKeepsVectorAlign { get; set; } = true;

    /// <summary>Lanes of mixed blocks handed to the scalar rules that kept their vector alignment (<see cref="PlainAlongPathLanes512"/> or <see cref="RealignAlongPath"/>), over every lane (tests).</summary>
    internal long KeptVectorAlignCount
    {
        get
        {
            long sum = 0;
            foreach (StepLane lane in _lanes)
            {
                sum += lane.KeptVectorAligns;
            }

            return sum;
        }
    }
}
