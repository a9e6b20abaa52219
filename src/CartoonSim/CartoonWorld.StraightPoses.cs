using System;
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
    /// Sets each of <paramref name="bodies"/> (each <see cref="StraightOnStill"/>) to its collision pose at
    /// <paramref name="time"/>, as <see cref="EvaluateCollision"/> does, bit for bit; returns how many were posed in
    /// vector lanes (all of them, unless <see cref="StraightLanes"/> is off).
    /// </summary>
    private int StraightPoses(ReadOnlySpan<int> bodies, double time)
    {
        if (!StraightLanes)
        {
            foreach (int i in bodies)
            {
                EvaluateCollision(i, time);
            }

            return 0;
        }

        Span<int> lanes = stackalloc int[StraightLaneCount];
        for (int k = 0; k < bodies.Length; k += StraightLaneCount)
        {
            int count = Math.Min(StraightLaneCount, bodies.Length - k);
            bodies.Slice(k, count).CopyTo(lanes);
            StraightPoseLanes(lanes, count, time);
        }

        return bodies.Length;
    }

    /// <summary>Whether the vector lanes compute <paramref name="shape"/>'s support: a sphere, a box or an analytic cylinder (not a prism or a hull).</summary>
    private static bool LaneShape(in ShapeDef shape) => shape.Kind is ShapeKind.Sphere or ShapeKind.Box || (shape.Kind == ShapeKind.Cylinder && shape.Sides == 0);

    /// <summary>
    /// The straight pose of the first <paramref name="count"/> bodies of <paramref name="bodies"/> (spheres, boxes and
    /// analytic cylinders) in the lanes of one vector; unused lanes repeat the first body and are not stored.
    /// </summary>
    private void StraightPoseLanes(Span<int> bodies, int count, double time)
    {
        // Per-lane inputs, gathered: the stretch's parts, the impact orientation, the normal, the centre's offset from
        // the contact point, the shape (row InS is the stretch, filled in below).
        Span<float> input = stackalloc float[StraightInputs * StraightLaneCount];
        for (int k = 0; k < count; k++)
        {
            int i = bodies[k];
            ref readonly CollisionState c = ref _collision[i];
            float tau = Math.Clamp((float)(time - c.StartTime), 0f, c.Duration);
            // The stretch: Unheld's parameters here, Unheld itself in the lanes below, the hold's floor after.
            ref readonly CollisionInterpolation interpolation = ref c.Interpolation;
            ref readonly ShapeDef shape = ref _shape[i];
            Set(input, InTau, k, tau);
            Set(input, InStretchIn, k, interpolation.StretchIn);
            Set(input, InStretchMid, k, interpolation.StretchMid);
            Set(input, InStretchOut, k, interpolation.StretchOut);
            Set(input, InOmegaIn, k, interpolation.OmegaIn);
            Set(input, InOmegaOut, k, interpolation.OmegaOut);
            Set(input, InTimeMid, k, interpolation.TimeMid);
            Set(input, InTimeOut, k, interpolation.TimeOut);
            Set(input, InHold, k, interpolation.HoldAt(tau));
            Set(input, InQx, k, c.OrientationAtImpact.X);
            Set(input, InQy, k, c.OrientationAtImpact.Y);
            Set(input, InQz, k, c.OrientationAtImpact.Z);
            Set(input, InQw, k, c.OrientationAtImpact.W);
            Set(input, InNx, k, c.Normal.X);
            Set(input, InNy, k, c.Normal.Y);
            Set(input, InNz, k, c.Normal.Z);
            Set(input, InOx, k, c.CenterOffset.X);
            Set(input, InOy, k, c.CenterOffset.Y);
            Set(input, InOz, k, c.CenterOffset.Z);
            // Sphere: radius; box: half extents; cylinder: radius and half length (a and b); the kind as -1/0 masks.
            bool box = shape.Kind == ShapeKind.Box;
            Set(input, InA, k, box ? shape.HalfExtents.X : shape.Radius);
            Set(input, InB, k, box ? shape.HalfExtents.Y : shape.HalfLength);
            Set(input, InC, k, box ? shape.HalfExtents.Z : 0f);
            Set(input, InSphere, k, shape.Kind == ShapeKind.Sphere ? AllBits : 0f);
            Set(input, InBox, k, box ? AllBits : 0f);
        }

        if (count < StraightLaneCount)
        {
            for (int row = 0; row < StraightInputs; row++)
            {
                // The unused lanes repeat the first body (their results are not stored).
                input.Slice((row * StraightLaneCount) + count, StraightLaneCount - count).Fill(input[row * StraightLaneCount]);
            }
        }

        ref float at = ref MemoryMarshal.GetReference(input);

        // CollisionInterpolation.StretchAt: max(Unheld, HoldAt), Unheld lane by lane (its sine or cosine PhaseSine's, the
        // scalar pose's bits), the max scalar as StretchAt takes it.
        Vector256<float> unheld = CollisionInterpolation.UnheldLanes(Load(ref at, InTau), Load(ref at, InStretchIn), Load(ref at, InStretchMid), Load(ref at, InStretchOut),
            Load(ref at, InOmegaIn), Load(ref at, InOmegaOut), Load(ref at, InTimeMid), Load(ref at, InTimeOut));
        unheld.StoreUnsafe(ref at, (nuint)(InS * StraightLaneCount));
        for (int k = 0; k < StraightLaneCount; k++)
        {
            int lane = (InS * StraightLaneCount) + k;
            input[lane] = MathF.Max(input[lane], input[(InHold * StraightLaneCount) + k]);
        }

        Vector256<float> s8 = Load(ref at, InS);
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

        Span<float> output = stackalloc float[3 * StraightLaneCount];
        ref float result = ref MemoryMarshal.GetReference(output);
        centerX.StoreUnsafe(ref result, 0);
        centerY.StoreUnsafe(ref result, StraightLaneCount);
        centerZ.StoreUnsafe(ref result, 2 * StraightLaneCount);
        for (int k = 0; k < count; k++)
        {
            int i = bodies[k];
            ref readonly CollisionState c = ref _collision[i];
            // A still collider's frame is fixed at the anchor, unrotated (SurfaceFrameAt).
            SetCenter(i, c.Surface.Anchor + new Vector3(output[k], output[StraightLaneCount + k], output[(2 * StraightLaneCount) + k]));
            SetOrientation(i, c.OrientationAtImpact);
            _stretch[i] = input[(InS * StraightLaneCount) + k];
        }
    }

    // The rows of StraightPoseLanes' gathered inputs, each StraightLaneCount floats.
    private const int InS = 0, InQx = 1, InQy = 2, InQz = 3, InQw = 4, InNx = 5, InNy = 6, InNz = 7, InOx = 8, InOy = 9, InOz = 10;
    private const int InA = 11, InB = 12, InC = 13, InSphere = 14, InBox = 15;
    private const int InTau = 16, InStretchIn = 17, InStretchMid = 18, InStretchOut = 19, InOmegaIn = 20, InOmegaOut = 21, InTimeMid = 22, InTimeOut = 23;
    private const int InHold = 24, StraightInputs = 25;

    // A float whose bits are all set: a lane mask for ConditionalSelect.
    private static readonly float AllBits = BitConverter.Int32BitsToSingle(-1);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Set(Span<float> input, int row, int lane, float value) => input[(row * StraightLaneCount) + lane] = value;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<float> Load(ref float at, int row) => Vector256.LoadUnsafe(ref at, (nuint)(row * StraightLaneCount));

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
