using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;

namespace CartoonSim;

/// <summary>
/// The free pass for a block of 16 bodies of which only some are clear (a mixed block): in a box of colliders a fifth of
/// the bodies are near a wall at any step, so almost no run of 16 is wholly clear, and without this the clear bodies of
/// such blocks fell to blocks of 8 or to the scalar loop (at 10,000 balls, about 6 in 10 of the clear ones). Every lane
/// is computed as <see cref="AdvanceFree512"/> computes it and only the clear lanes are stored, so each clear body gets
/// the bits of every other width; the other bodies of the block keep their state and are stepped one by one after it.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Fewest clear bodies of 16 worth a mixed block (below, one by one costs less than a whole block).</summary>
    internal const int MixedBlockMinLanes = 4;

    /// <summary>Mixed blocks the free pass has stepped, over every lane (tests).</summary>
    internal long MixedBlockCount
    {
        get
        {
            long sum = 0;
            foreach (World.StepLane lane in _lanes)
            {
                sum += lane.MixedBlocks;
            }

            return sum;
        }
    }

    /// <summary>Free bodies whose clearance was renewed without a prediction, over every lane (tests).</summary>
    internal long RenewedClearanceCount
    {
        get
        {
            long sum = 0;
            foreach (World.StepLane lane in _lanes)
            {
                sum += lane.RenewedClearances;
            }

            return sum;
        }
    }

    /// <summary>
    /// The clear bodies among the 16 from <paramref name="first"/> (bit k: body first + k has <c>_clearUntil &gt;= end</c>),
    /// or 0 when they do not make a mixed block: fewer than <see cref="MixedBlockMinLanes"/>, fewer than 16 bodies
    /// before <paramref name="last"/>, or a width other than <see cref="FreePassWidth.Vector512"/>.
    /// </summary>
    private uint MixedBlockLanes(int first, int last, double end)
    {
        if (_freePassWidth != FreePassWidth.Vector512 || last - first < 16)
        {
            return 0u;
        }

        ref double clear = ref MemoryMarshal.GetArrayDataReference(_clearUntil);
        Vector512<double> e = Vector512.Create(end);
        uint lanes = (uint)Vector512.GreaterThanOrEqual(Vector512.LoadUnsafe(ref clear, (nuint)first), e).ExtractMostSignificantBits() |
                     ((uint)Vector512.GreaterThanOrEqual(Vector512.LoadUnsafe(ref clear, (nuint)first + 8), e).ExtractMostSignificantBits() << 8);
        return BitOperations.PopCount(lanes) >= MixedBlockMinLanes ? lanes : 0u;
    }

    /// <summary>
    /// Advances the clear bodies <paramref name="lanes"/> of the 16 from <paramref name="i"/> to <paramref name="time"/>
    /// (their pose at the step start captured first), as <see cref="AdvanceFree512"/> does a whole block; the bodies
    /// not in <paramref name="lanes"/> are left bit for bit as they were.
    /// </summary>
    private void AdvanceMixedBlock512(World.StepLane lane, int i, double time, uint lanes)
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
        ref World.PoseSample previous = ref MemoryMarshal.GetArrayDataReference(_previous);
        lane.MixedBlocks++;
        for (uint m = lanes; m != 0; m &= m - 1)
        {
            CapturePrevious(ref previous, i + BitOperations.TrailingZeroCount(m), 1, ref cx, ref cy, ref cz, ref qxr, ref qyr, ref qzr, ref qwr, ref st);
        }

        float gxs = _gravity.X, gys = _gravity.Y, gzs = _gravity.Z;
        Vector512<float> gx = Vector512.Create(gxs), gy = Vector512.Create(gys), gz = Vector512.Create(gzs);
        Vector512<float> one = Vector512.Create(1f);
        Vector512<double> timeV = Vector512.Create(time);
        float gg = (gxs * gxs) + (gys * gys) + (gzs * gzs);
        Vector512<int> bit = Vector512.Create(1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384, 32768);
        Vector512<float> keep = Vector512.Equals(Vector512.Create((int)lanes) & bit, bit).AsSingle();
        (Vector512<long> keepLowLanes, Vector512<long> keepHighLanes) = Vector512.Widen(keep.AsInt32());
        Vector512<double> keepLo = keepLowLanes.AsDouble(), keepHi = keepHighLanes.AsDouble();
        nuint lo = (nuint)i, hi = lo + 8;

        // AdvanceFree512's block, lane for lane (keep the two the same code); each store keeps the other lanes' values.
        Vector512<float> t = Vector512.Narrow(timeV - Vector512.LoadUnsafe(ref ot, lo), timeV - Vector512.LoadUnsafe(ref ot, hi));
        Vector512<float> v0x = Vector512.LoadUnsafe(ref ovx, lo), v0y = Vector512.LoadUnsafe(ref ovy, lo), v0z = Vector512.LoadUnsafe(ref ovz, lo);
        Vector512<float> ht = Vector512.Create(0.5f) * t;
        Vector512<float> dx = (v0x + (ht * gx)) * t;
        Vector512<float> dy = (v0y + (ht * gy)) * t;
        Vector512<float> dz = (v0z + (ht * gz)) * t;
        (Vector512<double> dxLo, Vector512<double> dxHi) = Vector512.Widen(dx);
        (Vector512<double> dyLo, Vector512<double> dyHi) = Vector512.Widen(dy);
        (Vector512<double> dzLo, Vector512<double> dzHi) = Vector512.Widen(dz);
        Vector512<double> cxLo = Vector512.LoadUnsafe(ref ox, lo) + dxLo, cxHi = Vector512.LoadUnsafe(ref ox, hi) + dxHi;
        Vector512<double> cyLo = Vector512.LoadUnsafe(ref oy, lo) + dyLo, cyHi = Vector512.LoadUnsafe(ref oy, hi) + dyHi;
        Vector512<double> czLo = Vector512.LoadUnsafe(ref oz, lo) + dzLo, czHi = Vector512.LoadUnsafe(ref oz, hi) + dzHi;
        Vector512.ConditionalSelect(keepLo, cxLo, Vector512.LoadUnsafe(ref cx, lo)).StoreUnsafe(ref cx, lo);
        Vector512.ConditionalSelect(keepHi, cxHi, Vector512.LoadUnsafe(ref cx, hi)).StoreUnsafe(ref cx, hi);
        Vector512.ConditionalSelect(keepLo, cyLo, Vector512.LoadUnsafe(ref cy, lo)).StoreUnsafe(ref cy, lo);
        Vector512.ConditionalSelect(keepHi, cyHi, Vector512.LoadUnsafe(ref cy, hi)).StoreUnsafe(ref cy, hi);
        Vector512.ConditionalSelect(keepLo, czLo, Vector512.LoadUnsafe(ref cz, lo)).StoreUnsafe(ref cz, lo);
        Vector512.ConditionalSelect(keepHi, czHi, Vector512.LoadUnsafe(ref cz, hi)).StoreUnsafe(ref cz, hi);
        Vector512<float> wx = v0x + (gx * t), wy = v0y + (gy * t), wz = v0z + (gz * t);

        Vector512<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
        Vector512<float> speed = Vector512.Sqrt(speedSq);
        Vector512<float> k = Vector512.LoadUnsafe(ref kstr, lo) * speed;
        Vector512<float> stretch = ((k * Vector512.LoadUnsafe(ref smax, lo)) + one) / (k + one);
        Vector512.ConditionalSelect(keep, stretch, Vector512.LoadUnsafe(ref st, lo)).StoreUnsafe(ref st, lo);

        Vector512<float> fx = Vector512.LoadUnsafe(ref vx, lo), fy = Vector512.LoadUnsafe(ref vy, lo), fz = Vector512.LoadUnsafe(ref vz, lo);
        uint scalarLanes = gg > 0f ? AlongPathLanes512(fx, fy, fz, wx, wy, wz, new PathGravity512(_gravity, gg)) & lanes : 0u;
        if (scalarLanes != 0 && RealignKeepsVectorAlign)
        {
            // Lanes whose rules come to the plain align keep the one below (RealignAlongPath would keep it too).
            uint plain = PlainAlongPathLanes512(fx, fy, fz, wx, wy, wz, _gravity, gg) & scalarLanes;
            lane.KeptVectorAligns += BitOperations.PopCount(plain);
            scalarLanes &= ~plain;
        }

        Vector512<float> px = Vector512.LoadUnsafe(ref qxr, lo), py = Vector512.LoadUnsafe(ref qyr, lo);
        Vector512<float> pz = Vector512.LoadUnsafe(ref qzr, lo), pw = Vector512.LoadUnsafe(ref qwr, lo);
        Vector512<float> sign = Vector512.LoadUnsafe(ref sg, lo);
        Vector512<float> nx = px, ny = py, nz = pz, nw = pw, ns = sign;
        Align512(ref nx, ref ny, ref nz, ref nw, ref ns, wx, wy, wz, speedSq, speed);
        Vector512.ConditionalSelect(keep, nx, px).StoreUnsafe(ref qxr, lo);
        Vector512.ConditionalSelect(keep, ny, py).StoreUnsafe(ref qyr, lo);
        Vector512.ConditionalSelect(keep, nz, pz).StoreUnsafe(ref qzr, lo);
        Vector512.ConditionalSelect(keep, nw, pw).StoreUnsafe(ref qwr, lo);
        Vector512.ConditionalSelect(keep, ns, sign).StoreUnsafe(ref sg, lo);
        Vector512.ConditionalSelect(keep, wx, fx).StoreUnsafe(ref vx, lo);
        Vector512.ConditionalSelect(keep, wy, fy).StoreUnsafe(ref vy, lo);
        Vector512.ConditionalSelect(keep, wz, fz).StoreUnsafe(ref vz, lo);

        Vector512<float> far = Vector512.GreaterThan(Vector512.Abs(dx), Vector512.Create(RebaseDistance)) |
                              Vector512.GreaterThan(Vector512.Abs(dy), Vector512.Create(RebaseDistance)) |
                              Vector512.GreaterThan(Vector512.Abs(dz), Vector512.Create(RebaseDistance));
        Vector512<float> numbers = Vector512.Equals(dx, dx) & Vector512.Equals(dy, dy) & Vector512.Equals(dz, dz);
        Vector512<float> rebase = (Vector512.GreaterThan(t, Vector512.Create(RebaseSeconds)) | (far & numbers)) & keep;
        if (rebase != Vector512<float>.Zero)
        {
            (Vector512<long> lowLanes, Vector512<long> highLanes) = Vector512.Widen(rebase.AsInt32());
            Vector512<double> low = lowLanes.AsDouble(), high = highLanes.AsDouble();
            Vector512.ConditionalSelect(low, cxLo, Vector512.LoadUnsafe(ref ox, lo)).StoreUnsafe(ref ox, lo);
            Vector512.ConditionalSelect(high, cxHi, Vector512.LoadUnsafe(ref ox, hi)).StoreUnsafe(ref ox, hi);
            Vector512.ConditionalSelect(low, cyLo, Vector512.LoadUnsafe(ref oy, lo)).StoreUnsafe(ref oy, lo);
            Vector512.ConditionalSelect(high, cyHi, Vector512.LoadUnsafe(ref oy, hi)).StoreUnsafe(ref oy, hi);
            Vector512.ConditionalSelect(low, czLo, Vector512.LoadUnsafe(ref oz, lo)).StoreUnsafe(ref oz, lo);
            Vector512.ConditionalSelect(high, czHi, Vector512.LoadUnsafe(ref oz, hi)).StoreUnsafe(ref oz, hi);
            Vector512.ConditionalSelect(low, timeV, Vector512.LoadUnsafe(ref ot, lo)).StoreUnsafe(ref ot, lo);
            Vector512.ConditionalSelect(high, timeV, Vector512.LoadUnsafe(ref ot, hi)).StoreUnsafe(ref ot, hi);
            Vector512.ConditionalSelect(rebase, wx, v0x).StoreUnsafe(ref ovx, lo);
            Vector512.ConditionalSelect(rebase, wy, v0y).StoreUnsafe(ref ovy, lo);
            Vector512.ConditionalSelect(rebase, wz, v0z).StoreUnsafe(ref ovz, lo);
        }

        if (scalarLanes != 0)
        {
            lane.KeptVectorAligns += RealignAlongPath(i, scalarLanes, px, py, pz, pw, sign, fx, fy, fz);
        }
    }
}
