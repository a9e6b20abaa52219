using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks.Floor;

/// <summary>
/// The free-flight floor: a hand-written structure-of-arrays SIMD kernel doing exactly the per-body free-flight work
/// of one CartoonSim step (<see cref="FreeFlightBody.Advance"/>, lane by lane, same operation order), with
/// <see cref="Vector512{T}"/> (16 bodies at a time) when the hardware accelerates it, else <see cref="Vector256{T}"/>
/// (8 at a time), and the scalar code for the last bodies. Per body it reads 84 bytes (origin, origin time, origin
/// velocity, velocity at the step start, orientation, forward sign, s_max, k_str) and writes 60 (centre, velocity,
/// stretch, orientation, forward sign); every array starts on a 64-byte boundary. Every lane takes the steep-path test
/// of <see cref="Model.Alignment.AlignAlongPath"/>; a block with a steep lane also computes the leaning target and its
/// length for all 16 (8) lanes and blends them in. What a step of CartoonSim's free-flight path costs at best.
/// </summary>
public sealed class FreeFlightSoA
{
    private readonly AlignedArray<double> _originX, _originY, _originZ, _originTime;
    private readonly AlignedArray<double> _centerX, _centerY, _centerZ;
    private readonly AlignedArray<float> _v0X, _v0Y, _v0Z, _vX, _vY, _vZ;
    private readonly AlignedArray<float> _qX, _qY, _qZ, _qW, _sign, _stretch, _maxStretch, _stretchRate;
    private readonly FreeFlightGravity _gravity;
    private readonly SceneDef _scene;

    /// <summary>
    /// The bodies of <paramref name="scene"/> as a new world would create them at time 0 (see
    /// <see cref="FreeFlightBody.FromScene"/>), stepped with <paramref name="width"/>; the scene's colliders are ignored.
    /// </summary>
    public FreeFlightSoA(SceneDef scene, SimdWidth width = SimdWidth.Auto)
    {
        ArgumentNullException.ThrowIfNull(scene);
        if (!Enum.IsDefined(width))
        {
            throw new ArgumentOutOfRangeException(nameof(width), width, "width must be Auto, Vector512, Vector256 or Scalar.");
        }

        Width = width != SimdWidth.Auto ? width : Vector512.IsHardwareAccelerated ? SimdWidth.Vector512 : SimdWidth.Vector256;
        _gravity = new FreeFlightGravity(scene.Gravity);
        _scene = scene;
        int n = scene.Bodies.Count;
        Count = n;
        _originX = new(n); _originY = new(n); _originZ = new(n); _originTime = new(n);
        _centerX = new(n); _centerY = new(n); _centerZ = new(n);
        _v0X = new(n); _v0Y = new(n); _v0Z = new(n); _vX = new(n); _vY = new(n); _vZ = new(n);
        _qX = new(n); _qY = new(n); _qZ = new(n); _qW = new(n);
        _sign = new(n); _stretch = new(n); _maxStretch = new(n); _stretchRate = new(n);
        for (int i = 0; i < n; i++)
        {
            Store(i, FreeFlightBody.FromScene(scene.Bodies[i], 0.0));
        }
    }

    /// <summary>Number of bodies.</summary>
    public int Count { get; }

    /// <summary>The vector width the kernel steps with (<see cref="SimdWidth.Auto"/> resolved).</summary>
    public SimdWidth Width { get; }

    /// <summary>World time (s) at the end of the last step.</summary>
    public double Time { get; private set; }

    /// <summary>Body <paramref name="index"/>'s state, gathered from the arrays.</summary>
    public FreeFlightBody this[int index]
    {
        get
        {
            ArgumentOutOfRangeException.ThrowIfNegative(index);
            ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(index, Count);
            return Load(index);
        }
    }

    /// <summary>Puts every body back at its scene start (position, velocity, orientation) at the current time, as a new world would create it now.</summary>
    public void Restart()
    {
        for (int i = 0; i < Count; i++)
        {
            Store(i, FreeFlightBody.FromScene(_scene.Bodies[i], Time));
        }
    }

    /// <summary>Advances every body by <paramref name="dt"/> seconds. Allocates nothing.</summary>
    public void Step(float dt)
    {
        double end = Time + dt;
        int first = Width switch
        {
            // After the 16-wide blocks, one 8-wide block takes half of what is left before the scalar tail.
            SimdWidth.Vector512 => Step256(end, Step512(end, 0)),
            SimdWidth.Vector256 => Step256(end, 0),
            _ => 0,
        };
        for (int i = first; i < Count; i++)
        {
            FreeFlightBody body = Load(i);
            body.Advance(end, _gravity);
            Store(i, body);
        }

        Time = end;
    }

    /// <summary>Steps whole Vector512 blocks of 16 bodies from <paramref name="start"/>; returns the index of the first body left for the scalar tail. Step256 is the same code at 8 bodies: keep the two identical but for the width.</summary>
    private int Step512(double end, int start)
    {
        int lanes = Vector512<float>.Count;
        int half = Vector512<double>.Count;
        int n = Count;
        ref double ox = ref _originX.First, oy = ref _originY.First, oz = ref _originZ.First, ot = ref _originTime.First;
        ref double cx = ref _centerX.First, cy = ref _centerY.First, cz = ref _centerZ.First;
        ref float v0x = ref _v0X.First, v0y = ref _v0Y.First, v0z = ref _v0Z.First;
        ref float vx = ref _vX.First, vy = ref _vY.First, vz = ref _vZ.First;
        ref float qx = ref _qX.First, qy = ref _qY.First, qz = ref _qZ.First, qw = ref _qW.First;
        ref float sg = ref _sign.First, st = ref _stretch.First, smax = ref _maxStretch.First, kstr = ref _stretchRate.First;
        Vector512<double> endV = Vector512.Create(end);
        Vector512<float> gx = Vector512.Create(_gravity.X), gy = Vector512.Create(_gravity.Y), gz = Vector512.Create(_gravity.Z);
        Vector512<float> gLength = Vector512.Create(_gravity.Length), steepSq = Vector512.Create(_gravity.SteepSquared), rate = Vector512.Create(Model.Alignment.MaxApexTurnRate);
        Vector512<float> downX = Vector512.Create(_gravity.DownX), downY = Vector512.Create(_gravity.DownY), downZ = Vector512.Create(_gravity.DownZ);
        bool directed = _gravity.HasDirection;
        Vector512<float> oneHalf = Vector512.Create(0.5f), one = Vector512.Create(1f), two = Vector512.Create(2f), three = Vector512.Create(3f);
        Vector512<float> holdSq = Vector512.Create(FreeFlightBody.HoldSpeedSquared), rebase = Vector512.Create(FreeFlightBody.RebaseSeconds);
        Vector512<float> signBit = Vector512.Create(-0f);
        int i = start;
        for (; i <= n - lanes; i += lanes)
        {
            nuint lo = (nuint)i, hi = (nuint)(i + half);

            // Ballistic segment: local time in double, then float; centre = origin (double) + float displacement.
            Vector512<float> t = Vector512.Narrow(endV - Vector512.LoadUnsafe(ref ot, lo), endV - Vector512.LoadUnsafe(ref ot, hi));
            Vector512<float> ux = Vector512.LoadUnsafe(ref v0x, lo), uy = Vector512.LoadUnsafe(ref v0y, lo), uz = Vector512.LoadUnsafe(ref v0z, lo);
            Vector512<float> fx = Vector512.LoadUnsafe(ref vx, lo), fy = Vector512.LoadUnsafe(ref vy, lo), fz = Vector512.LoadUnsafe(ref vz, lo);
            Vector512<float> wx = ux + (gx * t), wy = uy + (gy * t), wz = uz + (gz * t);
            Vector512<float> ht = oneHalf * t;
            (Vector512<double> dxLo, Vector512<double> dxHi) = Vector512.Widen((ux + (ht * gx)) * t);
            (Vector512<double> dyLo, Vector512<double> dyHi) = Vector512.Widen((uy + (ht * gy)) * t);
            (Vector512<double> dzLo, Vector512<double> dzHi) = Vector512.Widen((uz + (ht * gz)) * t);
            (Vector512.LoadUnsafe(ref ox, lo) + dxLo).StoreUnsafe(ref cx, lo);
            (Vector512.LoadUnsafe(ref ox, hi) + dxHi).StoreUnsafe(ref cx, hi);
            (Vector512.LoadUnsafe(ref oy, lo) + dyLo).StoreUnsafe(ref cy, lo);
            (Vector512.LoadUnsafe(ref oy, hi) + dyHi).StoreUnsafe(ref cy, hi);
            (Vector512.LoadUnsafe(ref oz, lo) + dzLo).StoreUnsafe(ref cz, lo);
            (Vector512.LoadUnsafe(ref oz, hi) + dzHi).StoreUnsafe(ref cz, hi);
            wx.StoreUnsafe(ref vx, lo);
            wy.StoreUnsafe(ref vy, lo);
            wz.StoreUnsafe(ref vz, lo);

            // Stretch from speed.
            Vector512<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
            Vector512<float> speed = Vector512.Sqrt(speedSq);
            Vector512<float> k = Vector512.LoadUnsafe(ref kstr, lo) * speed;
            (((k * Vector512.LoadUnsafe(ref smax, lo)) + one) / (k + one)).StoreUnsafe(ref st, lo);

            // The target: the velocity, or on a steep path (decided from the step start) inside its window the velocity
            // with its across part scaled by (along / window)^2 (FreeFlightBody.Target).
            Vector512<float> ex = wx, ey = wy, ez = wz, targetSq = speedSq, targetSpeed = speed;
            if (directed)
            {
                Vector512<float> cf = ((((fx * gx) + (fy * gy)) + (fz * gz)) / gLength) / gLength;
                Vector512<float> afx = fx - (gx * cf), afy = fy - (gy * cf), afz = fz - (gz * cf);
                Vector512<float> acrossSq = ((afx * afx) + (afy * afy)) + (afz * afz);
                Vector512<float> steep = Vector512.LessThan(acrossSq, steepSq);
                if (steep != Vector512<float>.Zero)
                {
                    Vector512<float> along = (((wx * gx) + (wy * gy)) + (wz * gz)) / gLength;
                    Vector512<float> d = along / gLength;
                    Vector512<float> bx = wx - (gx * d), by = wy - (gy * d), bz = wz - (gz * d);
                    Vector512<float> window = Vector512.Sqrt((Vector512.Sqrt(acrossSq) * gLength) / rate);
                    Vector512<float> u = Vector512.Abs(along);
                    Vector512<float> lean = steep & Vector512.LessThan(u, window);
                    Vector512<float> kw = u / window;
                    Vector512<float> kk = kw * kw;
                    ex = Vector512.ConditionalSelect(lean, (downX * along) + (bx * kk), wx);
                    ey = Vector512.ConditionalSelect(lean, (downY * along) + (by * kk), wy);
                    ez = Vector512.ConditionalSelect(lean, (downZ * along) + (bz * kk), wz);
                    targetSq = (ex * ex) + (ey * ey) + (ez * ez);
                    targetSpeed = Vector512.Sqrt(targetSq);
                }
            }

            // Alignment: principal axis of q onto the target (times the forward sign) by the half-vector rotation.
            Vector512<float> px = Vector512.LoadUnsafe(ref qx, lo), py = Vector512.LoadUnsafe(ref qy, lo);
            Vector512<float> pz = Vector512.LoadUnsafe(ref qz, lo), pw = Vector512.LoadUnsafe(ref qw, lo);
            Vector512<float> ax = one - (two * ((py * py) + (pz * pz)));
            Vector512<float> ay = two * ((px * py) + (pw * pz));
            Vector512<float> az = two * ((px * pz) - (pw * py));
            Vector512<float> sign = Vector512.LoadUnsafe(ref sg, lo);
            Vector512<float> scale = sign / targetSpeed;
            Vector512<float> tx = ex * scale, ty = ey * scale, tz = ez * scale;
            Vector512<float> c = (ax * tx) + (ay * ty) + (az * tz);
            // A turn of more than 90 degrees flips the forward sign instead: negate sign, target and cosine.
            Vector512<float> flip = Vector512.LessThan(c, Vector512<float>.Zero) & signBit;
            Vector512<float> flipped = sign ^ flip;
            tx ^= flip;
            ty ^= flip;
            tz ^= flip;
            c ^= flip;
            Vector512<float> w = one + c;
            Vector512<float> inv = one / Vector512.Sqrt(two * w);
            Vector512<float> rx = ((ay * tz) - (az * ty)) * inv;
            Vector512<float> ry = ((az * tx) - (ax * tz)) * inv;
            Vector512<float> rz = ((ax * ty) - (ay * tx)) * inv;
            Vector512<float> rw = w * inv;
            Vector512<float> nx = (rx * pw) + (px * rw) + ((ry * pz) - (rz * py));
            Vector512<float> ny = (ry * pw) + (py * rw) + ((rz * px) - (rx * pz));
            Vector512<float> nz = (rz * pw) + (pz * rw) + ((rx * py) - (ry * px));
            Vector512<float> nw = (rw * pw) - ((rx * px) + (ry * py) + (rz * pz));
            Vector512<float> renorm = oneHalf * (three - ((nx * nx) + (ny * ny) + (nz * nz) + (nw * nw)));
            // Below the hold speed the orientation and sign are kept.
            Vector512<float> held = Vector512.LessThan(targetSq, holdSq);
            Vector512.ConditionalSelect(held, px, nx * renorm).StoreUnsafe(ref qx, lo);
            Vector512.ConditionalSelect(held, py, ny * renorm).StoreUnsafe(ref qy, lo);
            Vector512.ConditionalSelect(held, pz, nz * renorm).StoreUnsafe(ref qz, lo);
            Vector512.ConditionalSelect(held, pw, nw * renorm).StoreUnsafe(ref qw, lo);
            Vector512.ConditionalSelect(held, sign, flipped).StoreUnsafe(ref sg, lo);

            // Re-base segments older than 30 s (rare: all bodies of a scene at once, every 30 s).
            if (Vector512.GreaterThanAny(t, rebase))
            {
                Rebase(i, lanes, end);
            }
        }

        return i;
    }

    /// <summary>Steps whole Vector256 blocks of 8 bodies from <paramref name="start"/>; returns the index of the first body left for the scalar tail (Step512 at half the width).</summary>
    private int Step256(double end, int start)
    {
        int lanes = Vector256<float>.Count;
        int half = Vector256<double>.Count;
        int n = Count;
        ref double ox = ref _originX.First, oy = ref _originY.First, oz = ref _originZ.First, ot = ref _originTime.First;
        ref double cx = ref _centerX.First, cy = ref _centerY.First, cz = ref _centerZ.First;
        ref float v0x = ref _v0X.First, v0y = ref _v0Y.First, v0z = ref _v0Z.First;
        ref float vx = ref _vX.First, vy = ref _vY.First, vz = ref _vZ.First;
        ref float qx = ref _qX.First, qy = ref _qY.First, qz = ref _qZ.First, qw = ref _qW.First;
        ref float sg = ref _sign.First, st = ref _stretch.First, smax = ref _maxStretch.First, kstr = ref _stretchRate.First;
        Vector256<double> endV = Vector256.Create(end);
        Vector256<float> gx = Vector256.Create(_gravity.X), gy = Vector256.Create(_gravity.Y), gz = Vector256.Create(_gravity.Z);
        Vector256<float> gLength = Vector256.Create(_gravity.Length), steepSq = Vector256.Create(_gravity.SteepSquared), rate = Vector256.Create(Model.Alignment.MaxApexTurnRate);
        Vector256<float> downX = Vector256.Create(_gravity.DownX), downY = Vector256.Create(_gravity.DownY), downZ = Vector256.Create(_gravity.DownZ);
        bool directed = _gravity.HasDirection;
        Vector256<float> oneHalf = Vector256.Create(0.5f), one = Vector256.Create(1f), two = Vector256.Create(2f), three = Vector256.Create(3f);
        Vector256<float> holdSq = Vector256.Create(FreeFlightBody.HoldSpeedSquared), rebase = Vector256.Create(FreeFlightBody.RebaseSeconds);
        Vector256<float> signBit = Vector256.Create(-0f);
        int i = start;
        for (; i <= n - lanes; i += lanes)
        {
            nuint lo = (nuint)i, hi = (nuint)(i + half);

            // Ballistic segment: local time in double, then float; centre = origin (double) + float displacement.
            Vector256<float> t = Vector256.Narrow(endV - Vector256.LoadUnsafe(ref ot, lo), endV - Vector256.LoadUnsafe(ref ot, hi));
            Vector256<float> ux = Vector256.LoadUnsafe(ref v0x, lo), uy = Vector256.LoadUnsafe(ref v0y, lo), uz = Vector256.LoadUnsafe(ref v0z, lo);
            Vector256<float> fx = Vector256.LoadUnsafe(ref vx, lo), fy = Vector256.LoadUnsafe(ref vy, lo), fz = Vector256.LoadUnsafe(ref vz, lo);
            Vector256<float> wx = ux + (gx * t), wy = uy + (gy * t), wz = uz + (gz * t);
            Vector256<float> ht = oneHalf * t;
            (Vector256<double> dxLo, Vector256<double> dxHi) = Vector256.Widen((ux + (ht * gx)) * t);
            (Vector256<double> dyLo, Vector256<double> dyHi) = Vector256.Widen((uy + (ht * gy)) * t);
            (Vector256<double> dzLo, Vector256<double> dzHi) = Vector256.Widen((uz + (ht * gz)) * t);
            (Vector256.LoadUnsafe(ref ox, lo) + dxLo).StoreUnsafe(ref cx, lo);
            (Vector256.LoadUnsafe(ref ox, hi) + dxHi).StoreUnsafe(ref cx, hi);
            (Vector256.LoadUnsafe(ref oy, lo) + dyLo).StoreUnsafe(ref cy, lo);
            (Vector256.LoadUnsafe(ref oy, hi) + dyHi).StoreUnsafe(ref cy, hi);
            (Vector256.LoadUnsafe(ref oz, lo) + dzLo).StoreUnsafe(ref cz, lo);
            (Vector256.LoadUnsafe(ref oz, hi) + dzHi).StoreUnsafe(ref cz, hi);
            wx.StoreUnsafe(ref vx, lo);
            wy.StoreUnsafe(ref vy, lo);
            wz.StoreUnsafe(ref vz, lo);

            // Stretch from speed.
            Vector256<float> speedSq = (wx * wx) + (wy * wy) + (wz * wz);
            Vector256<float> speed = Vector256.Sqrt(speedSq);
            Vector256<float> k = Vector256.LoadUnsafe(ref kstr, lo) * speed;
            (((k * Vector256.LoadUnsafe(ref smax, lo)) + one) / (k + one)).StoreUnsafe(ref st, lo);

            // The target: the velocity, or on a steep path (decided from the step start) inside its window the velocity
            // with its across part scaled by (along / window)^2 (FreeFlightBody.Target).
            Vector256<float> ex = wx, ey = wy, ez = wz, targetSq = speedSq, targetSpeed = speed;
            if (directed)
            {
                Vector256<float> cf = ((((fx * gx) + (fy * gy)) + (fz * gz)) / gLength) / gLength;
                Vector256<float> afx = fx - (gx * cf), afy = fy - (gy * cf), afz = fz - (gz * cf);
                Vector256<float> acrossSq = ((afx * afx) + (afy * afy)) + (afz * afz);
                Vector256<float> steep = Vector256.LessThan(acrossSq, steepSq);
                if (steep != Vector256<float>.Zero)
                {
                    Vector256<float> along = (((wx * gx) + (wy * gy)) + (wz * gz)) / gLength;
                    Vector256<float> d = along / gLength;
                    Vector256<float> bx = wx - (gx * d), by = wy - (gy * d), bz = wz - (gz * d);
                    Vector256<float> window = Vector256.Sqrt((Vector256.Sqrt(acrossSq) * gLength) / rate);
                    Vector256<float> u = Vector256.Abs(along);
                    Vector256<float> lean = steep & Vector256.LessThan(u, window);
                    Vector256<float> kw = u / window;
                    Vector256<float> kk = kw * kw;
                    ex = Vector256.ConditionalSelect(lean, (downX * along) + (bx * kk), wx);
                    ey = Vector256.ConditionalSelect(lean, (downY * along) + (by * kk), wy);
                    ez = Vector256.ConditionalSelect(lean, (downZ * along) + (bz * kk), wz);
                    targetSq = (ex * ex) + (ey * ey) + (ez * ez);
                    targetSpeed = Vector256.Sqrt(targetSq);
                }
            }

            // Alignment: principal axis of q onto the target (times the forward sign) by the half-vector rotation.
            Vector256<float> px = Vector256.LoadUnsafe(ref qx, lo), py = Vector256.LoadUnsafe(ref qy, lo);
            Vector256<float> pz = Vector256.LoadUnsafe(ref qz, lo), pw = Vector256.LoadUnsafe(ref qw, lo);
            Vector256<float> ax = one - (two * ((py * py) + (pz * pz)));
            Vector256<float> ay = two * ((px * py) + (pw * pz));
            Vector256<float> az = two * ((px * pz) - (pw * py));
            Vector256<float> sign = Vector256.LoadUnsafe(ref sg, lo);
            Vector256<float> scale = sign / targetSpeed;
            Vector256<float> tx = ex * scale, ty = ey * scale, tz = ez * scale;
            Vector256<float> c = (ax * tx) + (ay * ty) + (az * tz);
            // A turn of more than 90 degrees flips the forward sign instead: negate sign, target and cosine.
            Vector256<float> flip = Vector256.LessThan(c, Vector256<float>.Zero) & signBit;
            Vector256<float> flipped = sign ^ flip;
            tx ^= flip;
            ty ^= flip;
            tz ^= flip;
            c ^= flip;
            Vector256<float> w = one + c;
            Vector256<float> inv = one / Vector256.Sqrt(two * w);
            Vector256<float> rx = ((ay * tz) - (az * ty)) * inv;
            Vector256<float> ry = ((az * tx) - (ax * tz)) * inv;
            Vector256<float> rz = ((ax * ty) - (ay * tx)) * inv;
            Vector256<float> rw = w * inv;
            Vector256<float> nx = (rx * pw) + (px * rw) + ((ry * pz) - (rz * py));
            Vector256<float> ny = (ry * pw) + (py * rw) + ((rz * px) - (rx * pz));
            Vector256<float> nz = (rz * pw) + (pz * rw) + ((rx * py) - (ry * px));
            Vector256<float> nw = (rw * pw) - ((rx * px) + (ry * py) + (rz * pz));
            Vector256<float> renorm = oneHalf * (three - ((nx * nx) + (ny * ny) + (nz * nz) + (nw * nw)));
            // Below the hold speed the orientation and sign are kept.
            Vector256<float> held = Vector256.LessThan(targetSq, holdSq);
            Vector256.ConditionalSelect(held, px, nx * renorm).StoreUnsafe(ref qx, lo);
            Vector256.ConditionalSelect(held, py, ny * renorm).StoreUnsafe(ref qy, lo);
            Vector256.ConditionalSelect(held, pz, nz * renorm).StoreUnsafe(ref qz, lo);
            Vector256.ConditionalSelect(held, pw, nw * renorm).StoreUnsafe(ref qw, lo);
            Vector256.ConditionalSelect(held, sign, flipped).StoreUnsafe(ref sg, lo);

            // Re-base segments older than 30 s (rare: all bodies of a scene at once, every 30 s).
            if (Vector256.GreaterThanAny(t, rebase))
            {
                Rebase(i, lanes, end);
            }
        }

        return i;
    }

    /// <summary>Re-bases the bodies among [<paramref name="first"/>, +<paramref name="count"/>) whose local time exceeds <see cref="FreeFlightBody.RebaseSeconds"/>.</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private void Rebase(int first, int count, double end)
    {
        for (int j = first; j < first + count; j++)
        {
            if ((float)(end - _originTime[j]) > FreeFlightBody.RebaseSeconds)
            {
                _originX[j] = _centerX[j];
                _originY[j] = _centerY[j];
                _originZ[j] = _centerZ[j];
                _v0X[j] = _vX[j];
                _v0Y[j] = _vY[j];
                _v0Z[j] = _vZ[j];
                _originTime[j] = end;
            }
        }
    }

    private FreeFlightBody Load(int i) => new()
    {
        OriginX = _originX[i], OriginY = _originY[i], OriginZ = _originZ[i], OriginTime = _originTime[i],
        CenterX = _centerX[i], CenterY = _centerY[i], CenterZ = _centerZ[i],
        V0X = _v0X[i], V0Y = _v0Y[i], V0Z = _v0Z[i], VX = _vX[i], VY = _vY[i], VZ = _vZ[i],
        QX = _qX[i], QY = _qY[i], QZ = _qZ[i], QW = _qW[i],
        Sign = _sign[i], Stretch = _stretch[i], MaxStretch = _maxStretch[i], StretchRate = _stretchRate[i],
    };

    private void Store(int i, in FreeFlightBody b)
    {
        _originX[i] = b.OriginX; _originY[i] = b.OriginY; _originZ[i] = b.OriginZ; _originTime[i] = b.OriginTime;
        _centerX[i] = b.CenterX; _centerY[i] = b.CenterY; _centerZ[i] = b.CenterZ;
        _v0X[i] = b.V0X; _v0Y[i] = b.V0Y; _v0Z[i] = b.V0Z; _vX[i] = b.VX; _vY[i] = b.VY; _vZ[i] = b.VZ;
        _qX[i] = b.QX; _qY[i] = b.QY; _qZ[i] = b.QZ; _qW[i] = b.QW;
        _sign[i] = b.Sign; _stretch[i] = b.Stretch; _maxStretch[i] = b.MaxStretch; _stretchRate[i] = b.StretchRate;
    }
}
