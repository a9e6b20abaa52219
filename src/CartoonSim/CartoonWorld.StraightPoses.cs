using System;
using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The straight collision pose of many bodies at once: a head-on bounce on a still collider with no pending surface
/// (<see cref="StraightOnStill"/>) is <see cref="CollisionPose"/>'s shortest case, the stretch, the deformed map about
/// the contact point, the support along the normal and the push onto the plane. The collision pass gathers such bodies
/// and poses them here eight at a time in vector lanes, the stretch's sine or cosine too (<see cref="PhaseSine"/>), with
/// the same operations in the same order as the scalar pose, so the bits are the same.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Whether the vector pose may stand for the scalar one on this CPU: x86 with 256-bit vectors, where a
    /// <see cref="Vector3.Dot"/> is one <c>dpps</c>, whose sum (x + y) + (z + 0) the lanes repeat (elsewhere the batch
    /// is not gathered: the pass poses each body as it meets it, with <see cref="CollisionPose"/>).
    /// </summary>
    private static readonly bool s_straightLanes = Sse41.IsSupported && Vector256.IsHardwareAccelerated;

    /// <summary>
    /// Whether the collision pass poses straight collisions in vector lanes; off, it poses each quiet collision as it
    /// meets it (tests and the <c>floor-lanes</c> diagnostics loop switch it off to compare).
    /// </summary>
    internal bool StraightLanes { get; set; } = s_straightLanes;

    /// <summary>Lanes of <see cref="StraightPoses"/>: one 256-bit vector of floats.</summary>
    private const int StraightLaneCount = 8;

    // ShapeSupport's threshold below which a direction counts as zero.
    private const float StraightZeroDirectionSquared = 1e-30f;

    /// <summary>
    /// Gathers the pose inputs of quietly colliding body <paramref name="i"/> (<see cref="StraightOnStill"/>) at the
    /// step's end, <paramref name="time"/>, into slot <paramref name="slot"/> of <paramref name="lane"/>'s batch, as the
    /// collision pass meets it: its collision's lines were just read by the pass's tests, and the pose of the batch later
    /// reads only the batch.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void GatherStraight(StepLane lane, int slot, int i, double time)
    {
        Debug.Assert((uint)slot < StepLane.StraightBatch, "a slot of the batch");
        ref readonly CollisionState c = ref _collision[i];
        ref readonly CollisionInterpolation interpolation = ref c.Interpolation;
        ref readonly ShapeDef shape = ref _shape[i];
        ref float at = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(lane.StraightInput), slot);
        float tau = Math.Clamp((float)(time - c.StartTime), 0f, c.Duration);
        // The stretch: Unheld's parameters here, Unheld itself in the lanes, the hold's floor after.
        Put(ref at, InTau, tau);
        Put(ref at, InStretchIn, interpolation.StretchIn);
        Put(ref at, InStretchMid, interpolation.StretchMid);
        Put(ref at, InStretchOut, interpolation.StretchOut);
        Put(ref at, InOmegaIn, interpolation.OmegaIn);
        Put(ref at, InOmegaOut, interpolation.OmegaOut);
        Put(ref at, InTimeMid, interpolation.TimeMid);
        Put(ref at, InTimeOut, interpolation.TimeOut);
        Put(ref at, InHold, interpolation.HoldAt(tau));
        Put(ref at, InQx, c.OrientationAtImpact.X);
        Put(ref at, InQy, c.OrientationAtImpact.Y);
        Put(ref at, InQz, c.OrientationAtImpact.Z);
        Put(ref at, InQw, c.OrientationAtImpact.W);
        Put(ref at, InNx, c.Normal.X);
        Put(ref at, InNy, c.Normal.Y);
        Put(ref at, InNz, c.Normal.Z);
        Put(ref at, InOx, c.CenterOffset.X);
        Put(ref at, InOy, c.CenterOffset.Y);
        Put(ref at, InOz, c.CenterOffset.Z);
        // Sphere: radius; box: half extents; cylinder: radius and half length (a and b); the kind as -1/0 masks.
        bool box = shape.Kind == ShapeKind.Box;
        Put(ref at, InA, box ? shape.HalfExtents.X : shape.Radius);
        Put(ref at, InB, box ? shape.HalfExtents.Y : shape.HalfLength);
        Put(ref at, InC, box ? shape.HalfExtents.Z : 0f);
        Put(ref at, InSphere, shape.Kind == ShapeKind.Sphere ? AllBits : 0f);
        Put(ref at, InBox, box ? AllBits : 0f);
        // A still collider's frame is fixed at the anchor, unrotated (SurfaceFrameAt).
        lane.StraightAnchor[slot] = c.Surface.Anchor;
    }

    /// <summary>
    /// Sets each body of <paramref name="lane"/>'s batch (each <see cref="StraightOnStill"/>, gathered by
    /// <see cref="GatherStraight"/>) to its collision pose at the step's end, as <see cref="EvaluateCollision"/> does, bit
    /// for bit, eight at a time in vector lanes; returns how many were posed.
    /// </summary>
    private int StraightPoses(StepLane lane)
    {
        int count = lane.StraightCount;
        for (int k = 0; k < count; k += StraightLaneCount)
        {
            StraightPoseLanes(lane, k, Math.Min(StraightLaneCount, count - k));
        }

        return count;
    }

    /// <summary>Whether the vector lanes compute <paramref name="shape"/>'s support: a sphere, a box or an analytic cylinder (not a prism or a hull).</summary>
    private static bool LaneShape(in ShapeDef shape) => shape.Kind is ShapeKind.Sphere or ShapeKind.Box || (shape.Kind == ShapeKind.Cylinder && shape.Sides == 0);

    /// <summary>
    /// The straight pose of the <paramref name="count"/> bodies of <paramref name="lane"/>'s batch from slot
    /// <paramref name="group"/> (spheres, boxes and analytic cylinders) in the lanes of one vector; unused lanes repeat the
    /// group's first body and are not stored.
    /// </summary>
    private void StraightPoseLanes(StepLane lane, int group, int count)
    {
        ref float at = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(lane.StraightInput), group);
        if (count < StraightLaneCount)
        {
            for (int row = 0; row < StraightInputRows; row++)
            {
                // The unused lanes repeat the first body (their results are not stored).
                ref float first = ref Unsafe.Add(ref at, row * StepLane.StraightBatch);
                for (int k = count; k < StraightLaneCount; k++)
                {
                    Unsafe.Add(ref first, k) = first;
                }
            }
        }

        // CollisionInterpolation.StretchAt: max(Unheld, HoldAt), Unheld lane by lane (its sine or cosine PhaseSine's, the
        // scalar pose's bits), the max as MathF.Max takes it.
        Vector256<float> unheld = CollisionInterpolation.UnheldLanes(Load(ref at, InTau), Load(ref at, InStretchIn), Load(ref at, InStretchMid), Load(ref at, InStretchOut),
            Load(ref at, InOmegaIn), Load(ref at, InOmegaOut), Load(ref at, InTimeMid), Load(ref at, InTimeOut));
#if NET9_0_OR_GREATER
        // Since .NET 9 Vector256.Max is IEEE 754's maximum, as MathF.Max is: NaN kept, -0 below +0.
        Vector256<float> s8 = Vector256.Max(unheld, Load(ref at, InHold));
#else
        // .NET 8's Vector256.Max is the instruction's (the second operand for a NaN or two zeros): MathF.Max lane by lane.
        Span<float> lanes = stackalloc float[StraightLaneCount];
        ref float s = ref MemoryMarshal.GetReference(lanes);
        unheld.StoreUnsafe(ref s);
        ref float hold = ref Unsafe.Add(ref at, InHold * StepLane.StraightBatch);
        for (int k = 0; k < StraightLaneCount; k++)
        {
            Unsafe.Add(ref s, k) = MathF.Max(Unsafe.Add(ref s, k), Unsafe.Add(ref hold, k));
        }

        Vector256<float> s8 = Vector256.LoadUnsafe(ref s);
#endif
        Vector256<float> qx = Load(ref at, InQx), qy = Load(ref at, InQy), qz = Load(ref at, InQz), qw = Load(ref at, InQw);
        Vector256<float> nx = Load(ref at, InNx), ny = Load(ref at, InNy), nz = Load(ref at, InNz);
        Vector256<float> ox = Load(ref at, InOx), oy = Load(ref at, InOy), oz = Load(ref at, InOz);
        Vector256<float> one = Vector256.Create(1f);

        // Stretch.Scale.
        Vector256<float> sx = s8, sy, sz;
        if (_deformation == DeformationMode.Volume)
        {
            Vector256<float> lateral = one / Vector256.Sqrt(s8);
            sy = lateral;
            sz = lateral;
        }
        else
        {
            sy = one / s8;
            sz = one;
        }

        // Matrix4x4.CreateFromQuaternion (its rows), then Affine.FromRotationScale: the columns scaled.
        LaneRotation r = LaneRotation.From(qx, qy, qz, qw);
        Vector256<float> mxx = r.XX * sx, mxy = r.XY * sx, mxz = r.XZ * sx;
        Vector256<float> myx = r.YX * sy, myy = r.YY * sy, myz = r.YZ * sy;
        Vector256<float> mzx = r.ZX * sz, mzy = r.ZY * sz, mzz = r.ZZ * sz;

        // Affine.TransposeMultiply(-n): the support direction in the shape's frame.
        Vector256<float> mx = -nx, my = -ny, mz = -nz;
        Vector256<float> dx = Dot(mxx, mxy, mxz, mx, my, mz);
        Vector256<float> dy = Dot(myx, myy, myz, mx, my, mz);
        Vector256<float> dz = Dot(mzx, mzy, mzz, mx, my, mz);

        // ShapeSupport.Sphere, Box and Cylinder, each in every lane, the lane's own kept.
        Vector256<float> a = Load(ref at, InA), b = Load(ref at, InB), cz = Load(ref at, InC);
        Vector256<float> isSphere = Load(ref at, InSphere), isBox = Load(ref at, InBox);
        LaneSupport(isSphere, isBox, a, b, cz, dx, dy, dz, out Vector256<float> px, out Vector256<float> py, out Vector256<float> pz);

        // Affine.Transform (the map's translation is the centre's offset), then the push along n onto the plane.
        Vector256<float> deepX = (((mxx * px) + (myx * py)) + (mzx * pz)) + ox;
        Vector256<float> deepY = (((mxy * px) + (myy * py)) + (mzy * pz)) + oy;
        Vector256<float> deepZ = (((mxz * px) + (myz * py)) + (mzz * pz)) + oz;
        Vector256<float> depth = Dot(deepX, deepY, deepZ, nx, ny, nz);
        Vector256<float> centerX = ox - (depth * nx);
        Vector256<float> centerY = oy - (depth * ny);
        Vector256<float> centerZ = _deformation == DeformationMode.Planar ? oz : oz - (depth * nz);

        Span<float> output = stackalloc float[4 * StraightLaneCount];
        ref float result = ref MemoryMarshal.GetReference(output);
        centerX.StoreUnsafe(ref result, 0);
        centerY.StoreUnsafe(ref result, StraightLaneCount);
        centerZ.StoreUnsafe(ref result, 2 * StraightLaneCount);
        s8.StoreUnsafe(ref result, 3 * StraightLaneCount);
        ReadOnlySpan<int> bodies = lane.StraightBodies.AsSpan(group, count);
        ReadOnlySpan<Double3> anchors = lane.StraightAnchor.AsSpan(group, count);
        for (int k = 0; k < bodies.Length; k++)
        {
            int i = bodies[k];
            // The orientation at impact, as gathered (the straight pose keeps it).
            SetCenter(i, anchors[k] + new Vector3(Unsafe.Add(ref result, k), Unsafe.Add(ref result, StraightLaneCount + k), Unsafe.Add(ref result, (2 * StraightLaneCount) + k)));
            SetOrientation(i, new Quaternion(Row(ref at, InQx, k), Row(ref at, InQy, k), Row(ref at, InQz, k), Row(ref at, InQw, k)));
            _stretch[i] = Unsafe.Add(ref result, (3 * StraightLaneCount) + k);
        }
    }

    // The rows of a lane's gathered inputs (StepLane.StraightInput), each StepLane.StraightBatch floats.
    private const int InQx = 0, InQy = 1, InQz = 2, InQw = 3, InNx = 4, InNy = 5, InNz = 6, InOx = 7, InOy = 8, InOz = 9;
    private const int InA = 10, InB = 11, InC = 12, InSphere = 13, InBox = 14;
    private const int InTau = 15, InStretchIn = 16, InStretchMid = 17, InStretchOut = 18, InOmegaIn = 19, InOmegaOut = 20, InTimeMid = 21, InTimeOut = 22;
    private const int InHold = 23;

    /// <summary>Rows of <see cref="StepLane.StraightInput"/>.</summary>
    internal const int StraightInputRows = 24;

    // A float whose bits are all set: a lane mask for ConditionalSelect.
    private static readonly float AllBits = BitConverter.Int32BitsToSingle(-1);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Put(ref float slot, int row, float value) => Unsafe.Add(ref slot, row * StepLane.StraightBatch) = value;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static float Row(ref float group, int row, int lane) => Unsafe.Add(ref group, (row * StepLane.StraightBatch) + lane);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<float> Load(ref float group, int row) => Vector256.LoadUnsafe(ref group, (nuint)(row * StepLane.StraightBatch));

    /// <summary>
    /// <see cref="ShapeSupport.Support"/> lane by lane for a sphere (where <paramref name="isSphere"/> is set: radius
    /// <paramref name="a"/>), a box (<paramref name="isBox"/>: half extents <paramref name="a"/>, <paramref name="b"/>,
    /// <paramref name="c"/>) or else an analytic cylinder (radius <paramref name="a"/>, half length <paramref name="b"/>),
    /// in direction (<paramref name="dx"/>, <paramref name="dy"/>, <paramref name="dz"/>): each shape's formula in every
    /// lane, the lane's own kept.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static void LaneSupport(Vector256<float> isSphere, Vector256<float> isBox, Vector256<float> a, Vector256<float> b, Vector256<float> c,
        Vector256<float> dx, Vector256<float> dy, Vector256<float> dz, out Vector256<float> px, out Vector256<float> py, out Vector256<float> pz)
    {
        Vector256<float> zero = Vector256<float>.Zero;
        Vector256<float> tiny = Vector256.Create(StraightZeroDirectionSquared);
        Vector256<float> lengthSquared = Dot(dx, dy, dz, dx, dy, dz);
        Vector256<float> sphereTiny = Vector256.LessThan(lengthSquared, tiny);
        Vector256<float> sphereScale = a / Vector256.Sqrt(lengthSquared);
        Vector256<float> spx = Vector256.ConditionalSelect(sphereTiny, a, dx * sphereScale);
        Vector256<float> spy = Vector256.ConditionalSelect(sphereTiny, zero, dy * sphereScale);
        Vector256<float> spz = Vector256.ConditionalSelect(sphereTiny, zero, dz * sphereScale);
        Vector256<float> xUp = Vector256.GreaterThanOrEqual(dx, zero);
        Vector256<float> bpx = Vector256.ConditionalSelect(xUp, a, -a);
        Vector256<float> bpy = Vector256.ConditionalSelect(Vector256.GreaterThanOrEqual(dy, zero), b, -b);
        Vector256<float> bpz = Vector256.ConditionalSelect(Vector256.GreaterThanOrEqual(dz, zero), c, -c);
        Vector256<float> cpx = Vector256.ConditionalSelect(xUp, b, -b);
        Vector256<float> radialSquared = (dy * dy) + (dz * dz);
        Vector256<float> cylinderTiny = Vector256.LessThan(radialSquared, tiny);
        Vector256<float> cylinderScale = a / Vector256.Sqrt(radialSquared);
        Vector256<float> cpy = Vector256.ConditionalSelect(cylinderTiny, zero, dy * cylinderScale);
        Vector256<float> cpz = Vector256.ConditionalSelect(cylinderTiny, zero, dz * cylinderScale);
        px = Vector256.ConditionalSelect(isSphere, spx, Vector256.ConditionalSelect(isBox, bpx, cpx));
        py = Vector256.ConditionalSelect(isSphere, spy, Vector256.ConditionalSelect(isBox, bpy, cpy));
        pz = Vector256.ConditionalSelect(isSphere, spz, Vector256.ConditionalSelect(isBox, bpz, cpz));
    }

    /// <summary>The rows of <see cref="Matrix4x4.CreateFromQuaternion"/>'s rotation, lane by lane (the same sums and products).</summary>
    internal readonly struct LaneRotation
    {
        public readonly Vector256<float> XX, XY, XZ, YX, YY, YZ, ZX, ZY, ZZ;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private LaneRotation(Vector256<float> qx, Vector256<float> qy, Vector256<float> qz, Vector256<float> qw)
        {
            Vector256<float> one = Vector256.Create(1f), two = Vector256.Create(2f);
            Vector256<float> xx = qx * qx, yy = qy * qy, zz = qz * qz;
            Vector256<float> xy = qx * qy, wz = qz * qw, xz = qz * qx, wy = qy * qw, yz = qy * qz, wx = qx * qw;
            XX = one - (two * (yy + zz));
            XY = two * (xy + wz);
            XZ = two * (xz - wy);
            YX = two * (xy - wz);
            YY = one - (two * (zz + xx));
            YZ = two * (yz + wx);
            ZX = two * (xz + wy);
            ZY = two * (yz - wx);
            ZZ = one - (two * (yy + xx));
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static LaneRotation From(Vector256<float> qx, Vector256<float> qy, Vector256<float> qz, Vector256<float> qw) => new(qx, qy, qz, qw);
    }

    /// <summary>Vector3.Dot lane by lane as <c>dpps</c> sums it: (x x' + y y') + (z z' + 0).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Vector256<float> Dot(Vector256<float> x, Vector256<float> y, Vector256<float> z, Vector256<float> x2, Vector256<float> y2, Vector256<float> z2) =>
        ((x * x2) + (y * y2)) + ((z * z2) + Vector256<float>.Zero);
}
