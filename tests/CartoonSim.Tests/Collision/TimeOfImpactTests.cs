using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>c(t) = c0 + v0 t + g t²/2 with a fixed orientation and stretch.</summary>
internal struct BallisticTrajectory : ITrajectory
{
    public Vector3 C0, V0, G;
    public Quaternion Orientation;
    public Vector3 Scale;

    public static BallisticTrajectory Stretched(Vector3 c0, Vector3 v0, Vector3 g, float s)
    {
        // Principal (local x) axis along the initial velocity, volume-preserving stretch s.
        Vector3 u = Vector3.Normalize(v0);
        Quaternion q = RotationFromX(u);
        return new BallisticTrajectory { C0 = c0, V0 = v0, G = g, Orientation = q, Scale = new Vector3(s, 1f / MathF.Sqrt(s), 1f / MathF.Sqrt(s)) };
    }

    public static Quaternion RotationFromX(Vector3 u)
    {
        Vector3 axis = Vector3.Cross(Vector3.UnitX, u);
        float sin = axis.Length(), cos = u.X;
        if (sin < 1e-7f) return cos > 0 ? Quaternion.Identity : Quaternion.CreateFromAxisAngle(Vector3.UnitY, MathF.PI);
        return Quaternion.CreateFromAxisAngle(axis / sin, MathF.Atan2(sin, cos));
    }

    public readonly void PoseAt(float t, out Affine pose) =>
        pose = Affine.FromRotationScale(Orientation, Scale, C0 + V0 * t + 0.5f * t * t * G);

    public readonly float MaxDisplacement(float t0, float t1)
    {
        float h = t1 - t0;
        return (V0 + G * t0).Length() * h + 0.5f * G.Length() * h * h;
    }
}

/// <summary>Falling while spinning about z at Omega and pulsing: s(t) = 1 + 0.4 sin(5 t).</summary>
internal struct TumblingTrajectory : ITrajectory
{
    public Vector3 C0, V0, G;
    public float Omega, BodyRadius;

    public static float Stretch(float t) => 1f + 0.4f * MathF.Sin(5f * t);

    public readonly void PoseAt(float t, out Affine pose)
    {
        float s = Stretch(t);
        pose = Affine.FromRotationScale(Quaternion.CreateFromAxisAngle(Vector3.UnitZ, Omega * t), new Vector3(s, 1f / MathF.Sqrt(s), 1f / MathF.Sqrt(s)), C0 + V0 * t + 0.5f * t * t * G);
    }

    public readonly float MaxDisplacement(float t0, float t1)
    {
        // Centre: |v(t0)| h + |g| h²/2. Stretch: |ds/dt| <= 2 and |d(1/√s)/dt| <= 0.5 · 0.6^-1.5 · 2 < 2.2, times |p|.
        // Spin: ω h times the largest stretched radius (max(s, 1/√s) <= 1.4).
        float h = t1 - t0;
        return (V0 + G * t0).Length() * h + 0.5f * G.Length() * h * h + BodyRadius * (2.2f + 1.4f * MathF.Abs(Omega)) * h;
    }
}

[TestFixture]
public sealed class TimeOfImpactTests
{
    private const float Skin = TimeOfImpact.LinearSlop;
    private static readonly Vector3 Gravity = new(0, -9.81f, 0);

    [TestCase(0.5f, 0f, -5f, 0f)]
    [TestCase(1f, 0f, -5f, 0f)]
    [TestCase(1.7f, 4f, -2f, 1f)]
    [TestCase(2.5f, 1f, 6f, 0f)]
    [TestCase(2.5f, 0f, -200f, 0f)]
    [TestCase(1.3f, -3f, 0.5f, 2f)]
    public void Solve_MatchesClosedFormDropTime_WhenStretchedSphereFallsOnPlane(float s, float vx, float vy, float vz)
    {
        const float r = 0.4f, h = 3f;
        var v0 = new Vector3(vx, vy, vz);
        var trajectory = BallisticTrajectory.Stretched(new Vector3(1, h, -2), v0, Gravity, s);
        var floor = TimeOfImpactCollider.FromPlane(new HalfSpace(Vector3.UnitY, 0f));

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(r), ref trajectory, floor, 0f, 5f);

        // Ellipsoid extent along n for principal axis u: r sqrt(s² (u·n)² + (1 - (u·n)²) / s).
        double un = Vector3.Normalize(v0).Y;
        double extent = r * Math.Sqrt(s * s * un * un + (1 - un * un) / s);
        double g = 9.81;
        double TimeAtGap(double gap) => (vy + Math.Sqrt((double)vy * vy + 2 * g * (h - extent - gap))) / g;

        Assert.That(result.Hit, Is.True);
        Assert.That(result.State, Is.EqualTo(ImpactState.Hit));
        Assert.That(result.Distance, Is.GreaterThan(0f).And.LessThanOrEqualTo(2f * Skin));
        Assert.That(result.Time, Is.EqualTo(TimeAtGap(result.Distance)).Within(1e-5));
        Assert.That(result.Time, Is.LessThanOrEqualTo(TimeAtGap(0) + 1e-6), "reported after the true contact");
        Assert.That(result.Normal, Is.EqualTo(Vector3.UnitY));
        Assert.That(result.Point.Y, Is.EqualTo(0f).Within(1e-6f));
        Assert.That(result.Iterations, Is.LessThan(TimeOfImpact.MaxIterations));
    }

    [TestCase(1f / 60f, 1f)]
    [TestCase(1f / 60f, 2.5f)]
    [TestCase(10f, 1f)]
    [TestCase(10f, 2.5f)]
    public void Solve_StopsAtWallWithoutPenetrating_WhenBodyMovesAt1000MetresPerSecondInto1cmWall(float frame, float s)
    {
        const float r = 0.05f;
        var trajectory = BallisticTrajectory.Stretched(Vector3.Zero, new Vector3(1000f, 0, 0), Vector3.Zero, s);
        var wallPose = Affine.FromRotationScale(Quaternion.Identity, Vector3.One, new Vector3(5f, 0, 0));
        var wall = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.005f, 1f, 1f)), wallPose);

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(r), ref trajectory, wall, 0f, frame);

        double contact = (5.0 - 0.005 - r * s) / 1000.0;
        Assert.That(result.Hit, Is.True);
        Assert.That(result.State, Is.EqualTo(ImpactState.Hit));
        Assert.That(result.Distance, Is.GreaterThan(0f).And.LessThanOrEqualTo(2f * Skin));
        Assert.That(result.Time, Is.EqualTo(contact - result.Distance / 1000.0).Within(1e-5));
        Assert.That(Vector3.Distance(result.Normal, -Vector3.UnitX), Is.LessThan(1e-3f));
        trajectory.PoseAt(result.Time, out Affine pose);
        DistanceResult check = Gjk.Distance(new MappedShape(ShapeDef.Sphere(r), pose), new MappedShape(wall.Shape, wallPose));
        Assert.That(check.Overlap, Is.False, "penetrating at the reported time");
        Assert.That(check.Distance, Is.GreaterThan(0f));
    }

    [Test]
    public void Solve_StopsAtWallWithoutPenetrating_WhenCubeTumblesAt1000MetresPerSecond()
    {
        var trajectory = new TumblingTrajectory { C0 = Vector3.Zero, V0 = new Vector3(1000f, 0, 0), G = Gravity, Omega = 40f, BodyRadius = new Vector3(0.1f).Length() };
        var shape = ShapeDef.Box(new Vector3(0.1f));
        var wallPose = Affine.FromRotationScale(Quaternion.Identity, Vector3.One, new Vector3(5f, 0, 0));
        var wall = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.005f, 2f, 2f)), wallPose);

        TimeOfImpactResult result = TimeOfImpact.Solve(shape, ref trajectory, wall, 0f, 1f / 60f);

        Assert.That(result.Hit, Is.True);
        Assert.That(result.Distance, Is.GreaterThan(0f).And.LessThanOrEqualTo(2f * Skin));
        trajectory.PoseAt(result.Time, out Affine pose);
        Assert.That(pose.T.X, Is.LessThan(5f), "centre went past the wall");
        Assert.That(Gjk.Distance(new MappedShape(shape, pose), new MappedShape(wall.Shape, wallPose)).Overlap, Is.False);
    }

    [Test]
    public void Solve_HitsAtClosedFormTime_WhenThrownAtDistantWallWithinTenSecondFrame()
    {
        const float r = 0.25f;
        var trajectory = BallisticTrajectory.Stretched(new Vector3(0, 100f, 0), new Vector3(5f, 0, 0), Gravity, 1f);
        var wallPose = Affine.FromRotationScale(Quaternion.Identity, Vector3.One, new Vector3(30f, 0, 0));
        // A 400 m tall wall: GJK resolves separations to ~1e-7 of the pair's size, 4e-5 m here, under the skin.
        var wall = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.005f, 200f, 200f)), wallPose);

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(r), ref trajectory, wall, 0f, 10f);

        // x(t) = 5 t exactly, so the gap left at the reported time fixes the expected time.
        Assert.That(result.Hit, Is.True);
        Assert.That(result.Distance, Is.GreaterThan(0f).And.LessThanOrEqualTo(2f * Skin));
        Assert.That(result.Time, Is.EqualTo((30.0 - 0.005 - r - result.Distance) / 5.0).Within(1e-5));
        Assert.That(result.Time, Is.LessThanOrEqualTo((30.0 - 0.005 - r) / 5.0));
    }

    [Test]
    public void Solve_FindsFirstContact_WhenTumblingPulsingBoxFallsOnPlane()
    {
        var trajectory = new TumblingTrajectory { C0 = new Vector3(0, 2f, 0), V0 = new Vector3(0.5f, 1f, 0), G = Gravity, Omega = 7f, BodyRadius = new Vector3(0.3f, 0.2f, 0.1f).Length() };
        var shape = ShapeDef.Box(new Vector3(0.3f, 0.2f, 0.1f));
        var floor = new HalfSpace(Vector3.UnitY, 0f);

        TimeOfImpactResult result = TimeOfImpact.Solve(shape, ref trajectory, TimeOfImpactCollider.FromPlane(floor), 0f, 3f);

        // Reference: dense time sampling of the exact plane distance, then bisection on the first crossing.
        float Gap(float t)
        {
            trajectory.PoseAt(t, out Affine pose);
            return PlaneDistance.Signed(new MappedShape(shape, pose), floor, out _);
        }

        float first = float.NaN;
        for (float t = 0f; t <= 3f; t += 1e-4f)
        {
            if (Gap(t) <= 0f)
            {
                float lo = t - 1e-4f, hi = t;
                for (int i = 0; i < 40; ++i) { float m = 0.5f * (lo + hi); if (Gap(m) > 0f) lo = m; else hi = m; }
                first = hi;
                break;
            }
        }

        Assert.That(float.IsNaN(first), Is.False, "reference found no contact");
        Assert.That(result.Hit, Is.True);
        Assert.That(result.Time, Is.LessThanOrEqualTo(first));
        Assert.That(first - result.Time, Is.LessThan(1e-3f));
        Assert.That(result.Distance, Is.GreaterThan(0f).And.LessThanOrEqualTo(2f * Skin));
        Assert.That(Gap(result.Time), Is.EqualTo(result.Distance).Within(1e-6f));
    }

    [Test]
    public void Solve_MatchesClosedForm_WhenPaddleMovesUpIntoRestingBody()
    {
        const float r = 0.2f;
        var still = BallisticTrajectory.Stretched(new Vector3(0, 1f, 0), Vector3.UnitX, Vector3.Zero, 1f);
        still.V0 = Vector3.Zero;
        var paddle = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.5f, 0.05f, 0.5f)), Affine.Identity, new Vector3(0, 3f, 0));

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(r), ref still, paddle, 0f, 1f);

        Assert.That(result.Hit, Is.True);
        Assert.That(result.Distance, Is.GreaterThan(0f).And.LessThanOrEqualTo(2f * Skin));
        Assert.That(result.Time, Is.EqualTo((1.0 - r - 0.05 - result.Distance) / 3.0).Within(1e-5));
        Assert.That(Vector3.Distance(result.Normal, Vector3.UnitY), Is.LessThan(1e-3f));
        Assert.That(result.Point.Y, Is.EqualTo(0.05f + 3f * result.Time).Within(1e-4f));
    }

    [Test]
    public void Solve_ReportsPenetrationAtStart_WhenAlreadyOverlappingBox()
    {
        var trajectory = BallisticTrajectory.Stretched(new Vector3(0.55f, 0, 0), new Vector3(1, 0, 0), Vector3.Zero, 1f);
        var box = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.5f)), Affine.Identity);

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(0.5f), ref trajectory, box, 0.25f, 1f);

        Assert.That(result.Hit, Is.True);
        Assert.That(result.State, Is.EqualTo(ImpactState.Overlapping));
        Assert.That(result.Time, Is.EqualTo(0.25f));
        trajectory.PoseAt(0.25f, out Affine pose);
        Assert.That(result.Distance, Is.EqualTo(-(0.5f + 0.5f - pose.T.X)).Within(3e-3f));
        Assert.That(Vector3.Distance(result.Normal, Vector3.UnitX), Is.LessThan(0.05f));
    }

    [Test]
    public void Solve_ReportsExactDepthAtStart_WhenAlreadyBelowPlane()
    {
        var trajectory = BallisticTrajectory.Stretched(new Vector3(0, 0.3f, 0), new Vector3(0, -1, 0), Gravity, 1f);

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(0.5f), ref trajectory, TimeOfImpactCollider.FromPlane(new HalfSpace(Vector3.UnitY, 0f)), 0f, 1f);

        Assert.That(result.State, Is.EqualTo(ImpactState.Overlapping));
        Assert.That(result.Distance, Is.EqualTo(-0.2f).Within(1e-6f));
        Assert.That(result.Time, Is.Zero);
    }

    [Test]
    public void Solve_ReportsSeparatedAtEnd_WhenMovingAway()
    {
        var trajectory = BallisticTrajectory.Stretched(new Vector3(0, 1f, 0), new Vector3(0, 0, 3f), Vector3.Zero, 1.5f);
        var box = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.5f)), Affine.Identity);

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(0.2f), ref trajectory, box, 0f, 2f);

        Assert.That(result.Hit, Is.False);
        Assert.That(result.State, Is.EqualTo(ImpactState.Separated));
        Assert.That(result.Time, Is.EqualTo(2f));
        Assert.That(result.Distance, Is.GreaterThan(1f));
    }

    [Test]
    public void Solve_MissesNarrowlyWithoutFalseHit_WhenGrazingPastBoxCorner()
    {
        // Passes 1 mm beside the box's edge: close approach, no contact.
        var trajectory = BallisticTrajectory.Stretched(new Vector3(-3f, 0.5f + 0.2f + 1e-3f, 0), new Vector3(4f, 0, 0), Vector3.Zero, 1f);
        var box = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.5f)), Affine.Identity);

        TimeOfImpactResult result = TimeOfImpact.Solve(ShapeDef.Sphere(0.2f), ref trajectory, box, 0f, 2f);

        Assert.That(result.Hit, Is.False);
        Assert.That(result.Time, Is.EqualTo(2f));
    }
}
