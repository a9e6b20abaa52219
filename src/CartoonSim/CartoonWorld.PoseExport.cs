using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;

namespace CartoonSim;

/// <summary>
/// Bulk pose export for renderers: every live body's handle, pose or model matrix copied into a caller's span in body
/// order (the order of <see cref="Bodies"/>), now or at a time inside the last step. Each entry equals what the
/// per-body call gives (<see cref="GetPose(BodyId)"/>, <see cref="GetPose(BodyId, double)"/>,
/// <see cref="BodyPose.Matrix"/>); the copies allocate nothing and free-flying bodies, the bulk of a large scene, are
/// copied 16 at a time with <see cref="Vector512{T}"/> where the CPU has AVX-512.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Copies the handle of every live body into <paramref name="destination"/> in body order (the order of
    /// <see cref="Bodies"/>, and of <see cref="CopyPoses(Span{BodyPose})"/> and <see cref="CopyModelMatrices(Span{Matrix4x4})"/>).
    /// </summary>
    /// <returns>The number of handles written: <see cref="BodyCount"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <see cref="BodyCount"/>.</exception>
    public int CopyBodies(Span<BodyId> destination)
    {
        CheckDestination(destination.Length, nameof(destination));
        int k = 0;
        for (int i = 0; i < _bodyHighWater; i++)
        {
            if (_bodySlots[i].Alive)
            {
                destination[k++] = Handle(i);
            }
        }

        return k;
    }

    /// <summary>
    /// Copies the current pose of every live body into <paramref name="destination"/> in body order: entry k is
    /// <see cref="GetPose(BodyId)"/> of the k-th body of <see cref="Bodies"/>.
    /// </summary>
    /// <returns>The number of poses written: <see cref="BodyCount"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <see cref="BodyCount"/>.</exception>
    public int CopyPoses(Span<BodyPose> destination)
    {
        CheckDestination(destination.Length, nameof(destination));
        ref BodyPose dst = ref MemoryMarshal.GetReference(destination);
        int k = 0;
        int i = 0;
        if (Avx512F.IsSupported && Vector512.IsHardwareAccelerated && BodyPoseLayout)
        {
            while (i <= _bodyHighWater - 16)
            {
                if (AllClear512(i, _time))
                {
                    LoadPlainFree512(i, out Vector512<float> cx, out Vector512<float> cy, out Vector512<float> cz, out Vector512<float> qx, out Vector512<float> qy, out Vector512<float> qz, out Vector512<float> qw, out Vector512<float> s);
                    WritePoses512(ref Unsafe.Add(ref dst, k), _deformation, cx, cy, cz, qx, qy, qz, qw, s);
                    i += 16;
                    k += 16;
                    continue;
                }

                for (int end = i + 16; i < end; i++)
                {
                    if (IsPlainFree(i) || _bodySlots[i].Alive)
                    {
                        Unsafe.Add(ref dst, k++) = CurrentPose(i);
                    }
                }
            }
        }

        for (; i < _bodyHighWater; i++)
        {
            if (IsPlainFree(i))
            {
                Unsafe.Add(ref dst, k++) = PlainFreePose(i);
            }
            else if (_bodySlots[i].Alive)
            {
                Unsafe.Add(ref dst, k++) = CurrentPose(i);
            }
        }

        return k;
    }

    /// <summary>
    /// Copies every live body's pose at <paramref name="time"/> inside the last step into <paramref name="destination"/>
    /// in body order: entry k is <see cref="GetPose(BodyId, double)"/> of the k-th body of <see cref="Bodies"/>. Feed it
    /// <see cref="TimeAt"/> to draw between fixed steps.
    /// </summary>
    /// <returns>The number of poses written: <see cref="BodyCount"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <see cref="BodyCount"/>.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="time"/> is outside [<see cref="PreviousTime"/>, <see cref="Time"/>].</exception>
    public int CopyPoses(Span<BodyPose> destination, double time)
    {
        CheckDestination(destination.Length, nameof(destination));
        CheckRenderTime(time, nameof(time));
        if (time >= _time)
        {
            // At (or a rounding past) the step end every body's pose is its current one.
            return CopyPoses(destination);
        }

        ref BodyPose dst = ref MemoryMarshal.GetReference(destination);
        int k = 0;
        int i = 0;
        if (Avx512F.IsSupported && Vector512.IsHardwareAccelerated && BodyPoseLayout)
        {
            while (i <= _bodyHighWater - 16)
            {
                if (AllClear512(i, _time))
                {
                    uint scalar = PlainFreeAt512(i, time, out Vector512<float> cx, out Vector512<float> cy, out Vector512<float> cz, out Vector512<float> qx, out Vector512<float> qy, out Vector512<float> qz, out Vector512<float> qw, out Vector512<float> s);
                    ref BodyPose block = ref Unsafe.Add(ref dst, k);
                    WritePoses512(ref block, _deformation, cx, cy, cz, qx, qy, qz, qw, s);
                    for (; scalar != 0; scalar &= scalar - 1)
                    {
                        int j = BitOperations.TrailingZeroCount(scalar);
                        Unsafe.Add(ref block, j) = PoseAt(i + j, time);
                    }

                    i += 16;
                    k += 16;
                    continue;
                }

                for (int end = i + 16; i < end; i++)
                {
                    if (_bodySlots[i].Alive)
                    {
                        Unsafe.Add(ref dst, k++) = PoseAt(i, time);
                    }
                }
            }
        }

        for (; i < _bodyHighWater; i++)
        {
            if (_bodySlots[i].Alive)
            {
                Unsafe.Add(ref dst, k++) = PoseAt(i, time);
            }
        }

        return k;
    }

    /// <summary>
    /// Copies the current model matrix of every live body into <paramref name="destination"/> in body order: entry k is
    /// <see cref="BodyPose.Matrix"/> of <see cref="GetPose(BodyId)"/> of the k-th body of <see cref="Bodies"/> (scale
    /// along the deformation frame, then rotation, then translation; row vectors, as System.Numerics).
    /// </summary>
    /// <returns>The number of matrices written: <see cref="BodyCount"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <see cref="BodyCount"/>.</exception>
    public int CopyModelMatrices(Span<Matrix4x4> destination)
    {
        CheckDestination(destination.Length, nameof(destination));
        ref Matrix4x4 dst = ref MemoryMarshal.GetReference(destination);
        int k = 0;
        int i = 0;
        if (Avx512F.IsSupported && Vector512.IsHardwareAccelerated)
        {
            while (i <= _bodyHighWater - 16)
            {
                if (AllClear512(i, _time))
                {
                    LoadPlainFree512(i, out Vector512<float> cx, out Vector512<float> cy, out Vector512<float> cz, out Vector512<float> qx, out Vector512<float> qy, out Vector512<float> qz, out Vector512<float> qw, out Vector512<float> s);
                    WriteMatrices512(ref Unsafe.Add(ref dst, k), _deformation, cx, cy, cz, qx, qy, qz, qw, s);
                    i += 16;
                    k += 16;
                    continue;
                }

                for (int end = i + 16; i < end; i++)
                {
                    if (IsPlainFree(i) || _bodySlots[i].Alive)
                    {
                        Unsafe.Add(ref dst, k++) = ModelMatrix(CurrentPose(i));
                    }
                }
            }
        }

        for (; i < _bodyHighWater; i++)
        {
            if (IsPlainFree(i))
            {
                Unsafe.Add(ref dst, k++) = ModelMatrix(PlainFreePose(i));
            }
            else if (_bodySlots[i].Alive)
            {
                Unsafe.Add(ref dst, k++) = ModelMatrix(CurrentPose(i));
            }
        }

        return k;
    }

    /// <summary>
    /// Copies every live body's model matrix at <paramref name="time"/> inside the last step into
    /// <paramref name="destination"/> in body order: entry k is <see cref="BodyPose.Matrix"/> of
    /// <see cref="GetPose(BodyId, double)"/> of the k-th body of <see cref="Bodies"/>.
    /// </summary>
    /// <returns>The number of matrices written: <see cref="BodyCount"/>.</returns>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <see cref="BodyCount"/>.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="time"/> is outside [<see cref="PreviousTime"/>, <see cref="Time"/>].</exception>
    public int CopyModelMatrices(Span<Matrix4x4> destination, double time)
    {
        CheckDestination(destination.Length, nameof(destination));
        CheckRenderTime(time, nameof(time));
        if (time >= _time)
        {
            return CopyModelMatrices(destination);
        }

        ref Matrix4x4 dst = ref MemoryMarshal.GetReference(destination);
        int k = 0;
        int i = 0;
        if (Avx512F.IsSupported && Vector512.IsHardwareAccelerated)
        {
            while (i <= _bodyHighWater - 16)
            {
                if (AllClear512(i, _time))
                {
                    uint scalar = PlainFreeAt512(i, time, out Vector512<float> cx, out Vector512<float> cy, out Vector512<float> cz, out Vector512<float> qx, out Vector512<float> qy, out Vector512<float> qz, out Vector512<float> qw, out Vector512<float> s);
                    ref Matrix4x4 block = ref Unsafe.Add(ref dst, k);
                    WriteMatrices512(ref block, _deformation, cx, cy, cz, qx, qy, qz, qw, s);
                    for (; scalar != 0; scalar &= scalar - 1)
                    {
                        int j = BitOperations.TrailingZeroCount(scalar);
                        Unsafe.Add(ref block, j) = ModelMatrix(PoseAt(i + j, time));
                    }

                    i += 16;
                    k += 16;
                    continue;
                }

                for (int end = i + 16; i < end; i++)
                {
                    if (_bodySlots[i].Alive)
                    {
                        Unsafe.Add(ref dst, k++) = ModelMatrix(PoseAt(i, time));
                    }
                }
            }
        }

        for (; i < _bodyHighWater; i++)
        {
            if (_bodySlots[i].Alive)
            {
                Unsafe.Add(ref dst, k++) = ModelMatrix(PoseAt(i, time));
            }
        }

        return k;
    }

    private void CheckDestination(int length, string name)
    {
        if (length < _bodyCount)
        {
            throw new ArgumentException($"{name} has {length} elements; it must hold at least BodyCount = {_bodyCount}.", name);
        }
    }

    /// <summary>
    /// True when body i is clear until at least now: by the invariant of <c>_clearUntil</c> it is then alive, free, on
    /// time and lift-free, so its pose is its stored state with the centre rounded to float and no surface to consult.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool IsPlainFree(int i) => _clearUntil[i] >= _time;

    /// <summary><see cref="GetPose(BodyId)"/> of a body for which <see cref="IsPlainFree"/> holds.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private BodyPose PlainFreePose(int i) =>
        new(new Vector3((float)_cx[i], (float)_cy[i], (float)_cz[i]), new Quaternion(_qx[i], _qy[i], _qz[i], _qw[i]), _stretch[i], BodyMode.FreeSpace, _deformation);

    /// <summary><see cref="GetPose(BodyId)"/> of live body <paramref name="i"/>.</summary>
    private BodyPose CurrentPose(int i) => IsDrivenIndex(i) ? DrivenPose(i) : new(PublishedCenter(i), OrientationOf(i), _stretch[i], _body[i].Mode, _deformation);

    /// <summary>
    /// True when <see cref="BodyPose"/> is laid out as the vector copy writes it: centre (3 floats) at 0, orientation
    /// (4 floats) at 12, stretch at 28, mode and deformation (a byte each) at 32 and 33, shape rotation (4 floats) at
    /// 36, 52 bytes in all.
    /// </summary>
    private static readonly bool BodyPoseLayout = CheckBodyPoseLayout();

    /// <summary>True when both records the vector code writes (<see cref="BodyPose"/>, <c>PoseSample</c>) have the layout it assumes (tests: otherwise the vector copies silently fall back to per body).</summary>
    internal static bool VectorLayoutsHold => BodyPoseLayout && PoseSampleLayout;

    private static bool CheckBodyPoseLayout()
    {
        if (Unsafe.SizeOf<BodyPose>() != 52)
        {
            return false;
        }

        var probe = new BodyPose(new Vector3(1f, 2f, 3f), new Quaternion(4f, 5f, 6f, 7f), 8f, BodyMode.Slide, DeformationMode.Planar, new Quaternion(10f, 11f, 12f, 13f));
        ref float f = ref Unsafe.As<BodyPose, float>(ref probe);
        for (int k = 0; k < 13; k++)
        {
            if (k != 8 && Unsafe.Add(ref f, k) != k + 1)
            {
                return false;
            }
        }

        ref byte b = ref Unsafe.As<BodyPose, byte>(ref probe);
        return Unsafe.Add(ref b, 32) == (byte)BodyMode.Slide && Unsafe.Add(ref b, 33) == (byte)DeformationMode.Planar;
    }

    /// <summary>
    /// 16 poses given one vector per component into <paramref name="dst"/>..+15: centre, orientation and stretch are
    /// transposed into one 32-byte row per body (three rounds of 8 shuffles), each followed by the mode (free space)
    /// and deformation bytes and the identity shape rotation.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void WritePoses512(ref BodyPose dst, DeformationMode deformation, Vector512<float> f0, Vector512<float> f1, Vector512<float> f2, Vector512<float> f3, Vector512<float> f4, Vector512<float> f5, Vector512<float> f6, Vector512<float> f7)
    {
        // Rounds 1 and 2: fields 0-3 and 4-7 of body 4g + k in 128-bit lane g of u[k] and v[k].
        Vector512<float> t0 = Avx512F.UnpackLow(f0, f1), t1 = Avx512F.UnpackHigh(f0, f1);
        Vector512<float> t2 = Avx512F.UnpackLow(f2, f3), t3 = Avx512F.UnpackHigh(f2, f3);
        Vector512<float> t4 = Avx512F.UnpackLow(f4, f5), t5 = Avx512F.UnpackHigh(f4, f5);
        Vector512<float> t6 = Avx512F.UnpackLow(f6, f7), t7 = Avx512F.UnpackHigh(f6, f7);
        Vector512<float> u0 = Avx512F.UnpackLow(t0.AsDouble(), t2.AsDouble()).AsSingle(), u1 = Avx512F.UnpackHigh(t0.AsDouble(), t2.AsDouble()).AsSingle();
        Vector512<float> u2 = Avx512F.UnpackLow(t1.AsDouble(), t3.AsDouble()).AsSingle(), u3 = Avx512F.UnpackHigh(t1.AsDouble(), t3.AsDouble()).AsSingle();
        Vector512<float> v0 = Avx512F.UnpackLow(t4.AsDouble(), t6.AsDouble()).AsSingle(), v1 = Avx512F.UnpackHigh(t4.AsDouble(), t6.AsDouble()).AsSingle();
        Vector512<float> v2 = Avx512F.UnpackLow(t5.AsDouble(), t7.AsDouble()).AsSingle(), v3 = Avx512F.UnpackHigh(t5.AsDouble(), t7.AsDouble()).AsSingle();

        // Round 3 and the stores: the two halves of each row side by side, then row, mode and deformation per body.
        uint tail = (uint)(byte)deformation << 8;
        ref float d = ref Unsafe.As<BodyPose, float>(ref dst);
        StorePoses(ref d, 0, u0, v0, tail);
        StorePoses(ref d, 1, u1, v1, tail);
        StorePoses(ref d, 2, u2, v2, tail);
        StorePoses(ref d, 3, u3, v3, tail);
    }

    /// <summary>
    /// Stores the poses of bodies <paramref name="k"/>, 4 + k, 8 + k and 12 + k of a block, given the first and second
    /// halves of their rows (body 4g + k in 128-bit lane g of <paramref name="u"/> and <paramref name="v"/>) and the
    /// mode-and-deformation dword (each record then ends with the identity shape rotation).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void StorePoses(ref float dst, nuint k, Vector512<float> u, Vector512<float> v, uint tail)
    {
        Vector512<float> low = Avx512F.PermuteVar16x32x2(u, Vector512.Create(0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23), v);
        Vector512<float> high = Avx512F.PermuteVar16x32x2(u, Vector512.Create(8, 9, 10, 11, 24, 25, 26, 27, 12, 13, 14, 15, 28, 29, 30, 31), v);
        const nuint stride = 13;
        low.GetLower().StoreUnsafe(ref dst, k * stride);
        low.GetUpper().StoreUnsafe(ref dst, (4 + k) * stride);
        high.GetLower().StoreUnsafe(ref dst, (8 + k) * stride);
        high.GetUpper().StoreUnsafe(ref dst, (12 + k) * stride);
        ref uint tails = ref Unsafe.As<float, uint>(ref dst);
        Unsafe.Add(ref tails, (nint)(k * stride) + 8) = tail;
        Unsafe.Add(ref tails, (nint)((4 + k) * stride) + 8) = tail;
        Unsafe.Add(ref tails, (nint)((8 + k) * stride) + 8) = tail;
        Unsafe.Add(ref tails, (nint)((12 + k) * stride) + 8) = tail;
        Vector128<float> identity = Vector128.Create(0f, 0f, 0f, 1f);
        identity.StoreUnsafe(ref dst, (k * stride) + 9);
        identity.StoreUnsafe(ref dst, ((4 + k) * stride) + 9);
        identity.StoreUnsafe(ref dst, ((8 + k) * stride) + 9);
        identity.StoreUnsafe(ref dst, ((12 + k) * stride) + 9);
    }

    /// <summary>
    /// <see cref="BodyPose.Matrix"/> written out: <c>CreateScale(scale) * CreateFromQuaternion(q) * CreateTranslation(c)</c>
    /// is the rotation's rows times the scale's components with the centre as the last row, and the rotation is
    /// computed as <see cref="Matrix4x4.CreateFromQuaternion"/> computes it (the tests compare the two exactly).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Matrix4x4 ModelMatrix(in BodyPose pose)
    {
        if (!pose.ShapeRotation.IsIdentity)
        {
            // A driven body keeping its host's rotation inside the deformation frame (rare): the property's product.
            return pose.Matrix;
        }

        Quaternion q = pose.Orientation;
        Vector3 s = pose.Scale;
        Vector3 c = pose.Center;
        float xx = q.X * q.X, yy = q.Y * q.Y, zz = q.Z * q.Z;
        float xy = q.X * q.Y, wz = q.Z * q.W, xz = q.Z * q.X, wy = q.Y * q.W, yz = q.Y * q.Z, wx = q.X * q.W;
        return new Matrix4x4(
            s.X * (1f - 2f * (yy + zz)), s.X * (2f * (xy + wz)), s.X * (2f * (xz - wy)), 0f,
            s.Y * (2f * (xy - wz)), s.Y * (1f - 2f * (zz + xx)), s.Y * (2f * (yz + wx)), 0f,
            s.Z * (2f * (xz + wy)), s.Z * (2f * (yz - wx)), s.Z * (1f - 2f * (yy + xx)), 0f,
            c.X, c.Y, c.Z, 1f);
    }

    /// <summary>The centre (rounded to float), orientation and stretch of the 16 plain free bodies from <paramref name="first"/>, one vector per component.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void LoadPlainFree512(int first, out Vector512<float> cx, out Vector512<float> cy, out Vector512<float> cz, out Vector512<float> qx, out Vector512<float> qy, out Vector512<float> qz, out Vector512<float> qw, out Vector512<float> s)
    {
        nuint lo = (nuint)first, hi = lo + 8;
        ref double cxr = ref MemoryMarshal.GetArrayDataReference(_cx), cyr = ref MemoryMarshal.GetArrayDataReference(_cy), czr = ref MemoryMarshal.GetArrayDataReference(_cz);
        cx = Vector512.Narrow(Vector512.LoadUnsafe(ref cxr, lo), Vector512.LoadUnsafe(ref cxr, hi));
        cy = Vector512.Narrow(Vector512.LoadUnsafe(ref cyr, lo), Vector512.LoadUnsafe(ref cyr, hi));
        cz = Vector512.Narrow(Vector512.LoadUnsafe(ref czr, lo), Vector512.LoadUnsafe(ref czr, hi));
        qx = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qx), lo);
        qy = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qy), lo);
        qz = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qz), lo);
        qw = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qw), lo);
        s = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_stretch), lo);
    }

    /// <summary>
    /// The poses of the 16 plain free bodies from <paramref name="first"/> at <paramref name="time"/> (before the step
    /// end), as <see cref="PoseAt"/> evaluates them from the running segment, one vector per component; returns the
    /// lanes it leaves to <see cref="PoseAt"/>: segments that start after <paramref name="time"/> (re-based in the
    /// step: blended from the captured pose) and paths back through an apex or steep near it (<see cref="AlongPathLanes512(Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector512{float}, Vector3, float)"/>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private uint PlainFreeAt512(int first, double time, out Vector512<float> cx, out Vector512<float> cy, out Vector512<float> cz, out Vector512<float> qx, out Vector512<float> qy, out Vector512<float> qz, out Vector512<float> qw, out Vector512<float> s)
    {
        nuint lo = (nuint)first, hi = lo + 8;
        Vector512<double> timeV = Vector512.Create(time);
        Vector512<double> otLo = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_ot), lo), otHi = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_ot), hi);
        uint scalar = ~((uint)Vector512.GreaterThanOrEqual(timeV, otLo).ExtractMostSignificantBits() | ((uint)Vector512.GreaterThanOrEqual(timeV, otHi).ExtractMostSignificantBits() << 8)) & 0xFFFF;
        Vector512<float> t = Vector512.Narrow(timeV - otLo, timeV - otHi);
        Vector512<float> gx = Vector512.Create(_gravity.X), gy = Vector512.Create(_gravity.Y), gz = Vector512.Create(_gravity.Z);
        Vector512<float> v0x = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_ovx), lo);
        Vector512<float> v0y = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_ovy), lo);
        Vector512<float> v0z = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_ovz), lo);
        Vector512<float> vx = v0x + (gx * t), vy = v0y + (gy * t), vz = v0z + (gz * t);

        // Back along the path from the current state (gravity reversed): Alignment.AlignAlongPath lane by lane.
        Vector512<float> fx = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_vx), lo);
        Vector512<float> fy = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_vy), lo);
        Vector512<float> fz = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_vz), lo);
        Vector3 back = -_gravity;
        float gg = (back.X * back.X) + (back.Y * back.Y) + (back.Z * back.Z);
        if (gg > 0f)
        {
            scalar |= AlongPathLanes512(fx, fy, fz, vx, vy, vz, back, gg);
        }

        Vector512<float> speedSq = ((vx * vx) + (vy * vy)) + (vz * vz);
        Vector512<float> speed = Vector512.Sqrt(speedSq);
        qx = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qx), lo);
        qy = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qy), lo);
        qz = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qz), lo);
        qw = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_qw), lo);
        Vector512<float> sign = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_sign), lo);
        Align512(ref qx, ref qy, ref qz, ref qw, ref sign, vx, vy, vz, speedSq, speed);

        // Centre: origin (double) + (v0 + (t / 2) g) t, rounded to float; stretch from the speed there.
        Vector512<float> ht = Vector512.Create(0.5f) * t;
        (Vector512<double> dxLo, Vector512<double> dxHi) = Vector512.Widen((v0x + (ht * gx)) * t);
        (Vector512<double> dyLo, Vector512<double> dyHi) = Vector512.Widen((v0y + (ht * gy)) * t);
        (Vector512<double> dzLo, Vector512<double> dzHi) = Vector512.Widen((v0z + (ht * gz)) * t);
        ref double oxr = ref MemoryMarshal.GetArrayDataReference(_ox), oyr = ref MemoryMarshal.GetArrayDataReference(_oy), ozr = ref MemoryMarshal.GetArrayDataReference(_oz);
        cx = Vector512.Narrow(Vector512.LoadUnsafe(ref oxr, lo) + dxLo, Vector512.LoadUnsafe(ref oxr, hi) + dxHi);
        cy = Vector512.Narrow(Vector512.LoadUnsafe(ref oyr, lo) + dyLo, Vector512.LoadUnsafe(ref oyr, hi) + dyHi);
        cz = Vector512.Narrow(Vector512.LoadUnsafe(ref ozr, lo) + dzLo, Vector512.LoadUnsafe(ref ozr, hi) + dzHi);
        Vector512<float> k = Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_stretchRate), lo) * speed;
        Vector512<float> one = Vector512.Create(1f);
        s = ((k * Vector512.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_maxStretch), lo)) + one) / (k + one);
        return scalar;
    }

    /// <summary>
    /// <see cref="ModelMatrix"/> of 16 poses given one vector per component into <paramref name="dst"/>..+15: the 16
    /// matrix entries are computed as 16 vectors over the bodies (entry-major) and transposed into one 64-byte matrix
    /// per body (4 rounds of 16 shuffles).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void WriteMatrices512(ref Matrix4x4 dst, DeformationMode deformation, Vector512<float> m41, Vector512<float> m42, Vector512<float> m43, Vector512<float> x, Vector512<float> y, Vector512<float> z, Vector512<float> w, Vector512<float> s)
    {
        Vector512<float> one = Vector512.Create(1f), two = Vector512.Create(2f);
        Vector512<float> sy, sz;
        if (deformation == DeformationMode.Volume)
        {
            sy = one / Vector512.Sqrt(s);
            sz = sy;
        }
        else
        {
            sy = one / s;
            sz = one;
        }

        Vector512<float> xx = x * x, yy = y * y, zz = z * z;
        Vector512<float> xy = x * y, wz = z * w, xz = z * x, wy = y * w, yz = y * z, wx = x * w;
        Vector512<float> m11 = s * (one - (two * (yy + zz))), m12 = s * (two * (xy + wz)), m13 = s * (two * (xz - wy));
        Vector512<float> m21 = sy * (two * (xy - wz)), m22 = sy * (one - (two * (zz + xx))), m23 = sy * (two * (yz + wx));
        Vector512<float> m31 = sz * (two * (xz + wy)), m32 = sz * (two * (yz - wx)), m33 = sz * (one - (two * (yy + xx)));
        Vector512<float> zero = Vector512<float>.Zero;

        // Round 1: interleave pairs of entries (within 128-bit lanes).
        Vector512<float> a0 = Avx512F.UnpackLow(m11, m12), a1 = Avx512F.UnpackHigh(m11, m12);
        Vector512<float> a2 = Avx512F.UnpackLow(m13, zero), a3 = Avx512F.UnpackHigh(m13, zero);
        Vector512<float> a4 = Avx512F.UnpackLow(m21, m22), a5 = Avx512F.UnpackHigh(m21, m22);
        Vector512<float> a6 = Avx512F.UnpackLow(m23, zero), a7 = Avx512F.UnpackHigh(m23, zero);
        Vector512<float> a8 = Avx512F.UnpackLow(m31, m32), a9 = Avx512F.UnpackHigh(m31, m32);
        Vector512<float> a10 = Avx512F.UnpackLow(m33, zero), a11 = Avx512F.UnpackHigh(m33, zero);
        Vector512<float> a12 = Avx512F.UnpackLow(m41, m42), a13 = Avx512F.UnpackHigh(m41, m42);
        Vector512<float> a14 = Avx512F.UnpackLow(m43, one), a15 = Avx512F.UnpackHigh(m43, one);

        // Round 2: one matrix row (4 entries) per 128-bit lane: rows of bodies 4g + {0, 1, 2, 3} in lane g.
        Vector512<float> r0b0 = Avx512F.UnpackLow(a0.AsDouble(), a2.AsDouble()).AsSingle(), r0b1 = Avx512F.UnpackHigh(a0.AsDouble(), a2.AsDouble()).AsSingle();
        Vector512<float> r0b2 = Avx512F.UnpackLow(a1.AsDouble(), a3.AsDouble()).AsSingle(), r0b3 = Avx512F.UnpackHigh(a1.AsDouble(), a3.AsDouble()).AsSingle();
        Vector512<float> r1b0 = Avx512F.UnpackLow(a4.AsDouble(), a6.AsDouble()).AsSingle(), r1b1 = Avx512F.UnpackHigh(a4.AsDouble(), a6.AsDouble()).AsSingle();
        Vector512<float> r1b2 = Avx512F.UnpackLow(a5.AsDouble(), a7.AsDouble()).AsSingle(), r1b3 = Avx512F.UnpackHigh(a5.AsDouble(), a7.AsDouble()).AsSingle();
        Vector512<float> r2b0 = Avx512F.UnpackLow(a8.AsDouble(), a10.AsDouble()).AsSingle(), r2b1 = Avx512F.UnpackHigh(a8.AsDouble(), a10.AsDouble()).AsSingle();
        Vector512<float> r2b2 = Avx512F.UnpackLow(a9.AsDouble(), a11.AsDouble()).AsSingle(), r2b3 = Avx512F.UnpackHigh(a9.AsDouble(), a11.AsDouble()).AsSingle();
        Vector512<float> r3b0 = Avx512F.UnpackLow(a12.AsDouble(), a14.AsDouble()).AsSingle(), r3b1 = Avx512F.UnpackHigh(a12.AsDouble(), a14.AsDouble()).AsSingle();
        Vector512<float> r3b2 = Avx512F.UnpackLow(a13.AsDouble(), a15.AsDouble()).AsSingle(), r3b3 = Avx512F.UnpackHigh(a13.AsDouble(), a15.AsDouble()).AsSingle();

        // Rounds 3 and 4: gather the four rows of each body into one vector (128-bit lane shuffles).
        ref float d = ref Unsafe.As<Matrix4x4, float>(ref dst);
        StoreMatrices(ref d, 0, r0b0, r1b0, r2b0, r3b0);
        StoreMatrices(ref d, 1, r0b1, r1b1, r2b1, r3b1);
        StoreMatrices(ref d, 2, r0b2, r1b2, r2b2, r3b2);
        StoreMatrices(ref d, 3, r0b3, r1b3, r2b3, r3b3);
    }

    /// <summary>
    /// Stores the matrices of bodies <paramref name="k"/>, 4 + k, 8 + k and 12 + k of a block, given their four rows
    /// (row r of body 4g + k in 128-bit lane g of <paramref name="r0"/>..<paramref name="r3"/>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void StoreMatrices(ref float dst, nuint k, Vector512<float> r0, Vector512<float> r1, Vector512<float> r2, Vector512<float> r3)
    {
        // (r0, r1) lanes 0 and 1 then (r2, r3) lanes 0 and 1 → bodies k and 4 + k; lanes 2 and 3 → bodies 8 + k and 12 + k.
        Vector512<float> r01Low = Avx512F.Shuffle4x128(r0, r1, 0b01_00_01_00), r01High = Avx512F.Shuffle4x128(r0, r1, 0b11_10_11_10);
        Vector512<float> r23Low = Avx512F.Shuffle4x128(r2, r3, 0b01_00_01_00), r23High = Avx512F.Shuffle4x128(r2, r3, 0b11_10_11_10);
        Avx512F.Shuffle4x128(r01Low, r23Low, 0b10_00_10_00).StoreUnsafe(ref dst, k * 16);
        Avx512F.Shuffle4x128(r01Low, r23Low, 0b11_01_11_01).StoreUnsafe(ref dst, (4 + k) * 16);
        Avx512F.Shuffle4x128(r01High, r23High, 0b10_00_10_00).StoreUnsafe(ref dst, (8 + k) * 16);
        Avx512F.Shuffle4x128(r01High, r23High, 0b11_01_11_01).StoreUnsafe(ref dst, (12 + k) * 16);
    }
}
