using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

[TestFixture]
public sealed class GjkTests
{
    // Agreement with the exact (double) oracle: 1e-4 relative to the distance, plus 1e-5 relative to the pair's size
    // for the near-zero cases where a relative test alone is meaningless.
    private const double RelativeTolerance = 1e-4;
    private const double SizeTolerance = 1e-5;

    private struct Case
    {
        public ConvexHull HullA, HullB;
        public Affine PoseA, PoseB;
        public string Kind;
    }

    private static ConvexHull RandomHull(Random rng) =>
        rng.Next(4) == 0
            ? RandomGeometry.Box(new Vector3(0.2f + rng.NextSingle(), 0.2f + rng.NextSingle(), 0.2f + rng.NextSingle()))
            : RandomGeometry.Hull(rng, 5 + rng.Next(25), 0.3f + rng.NextSingle());

    private static Affine Translated(Affine pose, Vector3 delta)
    {
        pose.T += delta;
        return pose;
    }

    private static Affine Rotated(Affine pose, Quaternion q) => new()
    {
        X = Vector3.Transform(pose.X, q),
        Y = Vector3.Transform(pose.Y, q),
        Z = Vector3.Transform(pose.Z, q),
        T = Vector3.Transform(pose.T, q),
    };

    private static Quaternion Between(Vector3 from, Vector3 to)
    {
        Vector3 axis = Vector3.Cross(from, to);
        float dot = Vector3.Dot(from, to);
        if (axis.LengthSquared() < 1e-12f)
        {
            Vector3 any = MathF.Abs(from.X) < 0.5f ? Vector3.UnitX : Vector3.UnitY;
            return dot > 0 ? Quaternion.Identity : Quaternion.CreateFromAxisAngle(Vector3.Normalize(Vector3.Cross(from, any)), MathF.PI);
        }

        return Quaternion.CreateFromAxisAngle(Vector3.Normalize(axis), MathF.Atan2(axis.Length(), dot));
    }

    // Moves B along the oracle's closest direction so the exact gap becomes `gap` (translation along the closest
    // direction changes the distance one-for-one while separated).
    private static Affine SetGap(ConvexHull a, Affine poseA, ConvexHull b, Affine poseB, double gap)
    {
        double d = ReferenceGeometry.Distance(new WorldPolytope(a, poseA), new WorldPolytope(b, poseB), out D3 pa, out D3 pb);
        if (d <= 0) return poseB;
        D3 u = (pa - pb) * (1.0 / d);
        return Translated(poseB, (u * (d - gap)).ToVector3());
    }

    private static Case MakeCase(Random rng, int index)
    {
        var c = new Case { HullA = RandomHull(rng), HullB = RandomHull(rng) };
        c.PoseA = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 5f));
        Vector3 offset = RandomGeometry.UnitVector(rng) * (3f * rng.NextSingle());
        c.PoseB = RandomGeometry.Deformation(rng, c.PoseA.T + offset);
        switch (index % 4)
        {
            case 0:
                c.Kind = "random";
                break;
            case 1:
            {
                // Tiny gaps down to touching.
                double[] gaps = { 0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2 };
                c.PoseB = Translated(c.PoseB, offset * 2f); // ensure separated first
                c.PoseB = SetGap(c.HullA, c.PoseA, c.HullB, c.PoseB, gaps[rng.Next(gaps.Length)]);
                c.Kind = "gap";
                break;
            }
            default:
            {
                // Nearly parallel faces: turn B so one of its faces opposes one of A's to within a small angle,
                // centre it over A's face, then close the gap.
                var wa = new WorldPolytope(c.HullA, c.PoseA);
                var wb = new WorldPolytope(c.HullB, c.PoseB);
                int ta = 3 * rng.Next(wa.Triangles.Length / 3), tb = 3 * rng.Next(wb.Triangles.Length / 3);
                Vector3 na = wa.TriangleNormal(ta).ToVector3(), nb = wb.TriangleNormal(tb).ToVector3();
                float tilt = MathF.Pow(10f, -1f - 4f * rng.NextSingle()) * (index % 8 == 2 ? 0f : 1f);
                Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.Normalize(Vector3.Cross(na, RandomGeometry.UnitVector(rng))), tilt) * Between(nb, -na);
                c.PoseB = Rotated(c.PoseB, q);
                wb = new WorldPolytope(c.HullB, c.PoseB);
                D3 faceA = (wa.Vertices[wa.Triangles[ta]] + wa.Vertices[wa.Triangles[ta + 1]] + wa.Vertices[wa.Triangles[ta + 2]]) * (1.0 / 3);
                D3 faceB = (wb.Vertices[wb.Triangles[tb]] + wb.Vertices[wb.Triangles[tb + 1]] + wb.Vertices[wb.Triangles[tb + 2]]) * (1.0 / 3);
                c.PoseB = Translated(c.PoseB, (faceA - faceB).ToVector3() + na * 0.5f);
                double[] gaps = { 0.0, 1e-6, 1e-5, 1e-4, 1e-3, 0.1 };
                c.PoseB = SetGap(c.HullA, c.PoseA, c.HullB, c.PoseB, gaps[rng.Next(gaps.Length)]);
                c.Kind = "parallel";
                break;
            }
        }

        return c;
    }

    [Test]
    public void Distance_AgreesWithBruteForce_OnRandomDeformedHullPairs()
    {
        var rng = new Random(12345);
        int overlaps = 0, separated = 0, tiny = 0;
        double worst = 0;
        for (int i = 0; i < 1200; ++i)
        {
            Case c = MakeCase(rng, i);
            var wa = new WorldPolytope(c.HullA, c.PoseA);
            var wb = new WorldPolytope(c.HullB, c.PoseB);
            double exact = ReferenceGeometry.Distance(wa, wb, out _, out _);
            var a = new MappedShape(ShapeDef.FromHull(c.HullA), c.PoseA);
            var b = new MappedShape(ShapeDef.FromHull(c.HullB), c.PoseB);
            DistanceResult r = Gjk.Distance(a, b);

            double size = Extent(wa) + Extent(wb);
            double tolerance = RelativeTolerance * exact + SizeTolerance * size;
            string where = $"case {i} ({c.Kind}): exact {exact:G9}, gjk {r.Distance:G9}, overlap {r.Overlap}, iterations {r.Iterations}";
            Assert.That(r.Distance, Is.EqualTo(exact).Within(tolerance), where);
            Assert.That(r.Distance, Is.GreaterThanOrEqualTo(0f));
            Assert.That(r.Iterations, Is.LessThanOrEqualTo(Gjk.MaxIterations));
            worst = Math.Max(worst, Math.Abs(r.Distance - exact) / size);
            if (exact == 0)
            {
                ++overlaps;
                Assert.That(r.Overlap || r.Distance <= SizeTolerance * size, Is.True, where);
                continue;
            }

            ++separated;
            if (exact < 1e-3) ++tiny;
            if (exact > SizeTolerance * size)
            {
                Assert.That(r.Overlap, Is.False, where);
                // Witnesses: the points realise the distance and the normal is their unit difference.
                Assert.That(Vector3.Distance(r.PointA, r.PointB), Is.EqualTo(r.Distance).Within(tolerance), where);
                Assert.That(Vector3.Distance(r.Normal, Vector3.Normalize(r.PointA - r.PointB)), Is.LessThan(1e-3 + 4e-6 * size / exact), where);
                // The normal separates: the slab between A's support along -n and B's along +n is a lower bound on
                // the distance, tight when n is right. In float the normal's direction is only known to about
                // ulp(|W|) / distance radians, which the slab error scales with.
                float slab = Vector3.Dot(r.Normal, a.Support(-r.Normal)) - Vector3.Dot(r.Normal, b.Support(r.Normal));
                Assert.That(slab, Is.LessThanOrEqualTo(exact + tolerance), where);
                Assert.That(slab, Is.GreaterThanOrEqualTo(exact - tolerance - 1e-6 * size * size / exact), where);
            }
        }

        TestContext.Out.WriteLine($"overlaps {overlaps}, separated {separated} (tiny {tiny}), worst error / size {worst:G3}");
        Assert.That(overlaps, Is.GreaterThan(100));
        Assert.That(separated, Is.GreaterThan(500));
        Assert.That(tiny, Is.GreaterThan(200));
    }

    private static double Extent(WorldPolytope p)
    {
        double best = 0;
        foreach (D3 v in p.Vertices) best = Math.Max(best, (v - p.Vertices[0]).Length);
        return best;
    }

    [Test]
    public void Distance_IsBracketedByDenseSampling_WhenEllipsoidFacesBox()
    {
        var rng = new Random(777);
        const int samples = 40000;
        var unit = new Vector3[samples];
        double golden = Math.PI * (3 - Math.Sqrt(5));
        for (int i = 0; i < samples; ++i)
        {
            double y = 1 - 2 * (i + 0.5) / samples, rr = Math.Sqrt(1 - y * y);
            unit[i] = new Vector3((float)(rr * Math.Cos(golden * i)), (float)y, (float)(rr * Math.Sin(golden * i)));
        }

        // Fibonacci spacing: neighbouring samples are within ~sqrt(4π/N) radians.
        double spacing = 2.0 * Math.Sqrt(4 * Math.PI / samples);
        for (int trial = 0; trial < 60; ++trial)
        {
            float radius = 0.2f + rng.NextSingle();
            Affine ellipsoidPose = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 2f));
            var h = new Vector3(0.1f + rng.NextSingle(), 0.1f + rng.NextSingle(), 0.1f + rng.NextSingle());
            Quaternion boxRotation = RandomGeometry.Rotation(rng);
            Vector3 boxCentre = ellipsoidPose.T + RandomGeometry.UnitVector(rng) * (radius * 2.5f + h.Length() * (0.5f + rng.NextSingle()));
            Affine boxPose = Affine.FromRotationScale(boxRotation, Vector3.One, boxCentre);
            var a = new MappedShape(ShapeDef.Sphere(radius), ellipsoidPose);
            var b = new MappedShape(ShapeDef.Box(h), boxPose);

            DistanceResult r = Gjk.Distance(a, b);

            double sampled = double.MaxValue;
            D3 u0 = D3.From(boxPose.X), u1 = D3.From(boxPose.Y), u2 = D3.From(boxPose.Z);
            foreach (Vector3 s in unit)
            {
                D3 p = D3.From(ellipsoidPose.Transform(s * radius));
                sampled = Math.Min(sampled, ReferenceGeometry.PointBoxDistance(p, D3.From(boxCentre), u0, u1, u2, D3.From(h)));
            }

            if (sampled == 0)
            {
                Assert.That(r.Overlap || r.Distance < 1e-3f, Is.True, $"trial {trial}");
                continue;
            }

            // Samples lie on the ellipsoid, so the true distance is <= sampled; it is >= sampled minus the largest
            // gap between samples, mapped by the largest stretch (2.5 for s <= 2.5).
            double slack = radius * 2.5 * spacing * spacing + radius * 2.5 * spacing;
            Assert.That(r.Distance, Is.LessThanOrEqualTo(sampled + 1e-5), $"trial {trial}");
            Assert.That(r.Distance, Is.GreaterThanOrEqualTo(sampled - slack), $"trial {trial}");
            // Certificate: the witness points are on the shapes and the normal's slab has the same width.
            Vector3 local = ellipsoidPose.Inverse().Transform(r.PointA);
            Assert.That(local.Length(), Is.EqualTo(radius).Within(1e-4f * radius), $"trial {trial}");
            float slab = Vector3.Dot(r.Normal, a.Support(-r.Normal)) - Vector3.Dot(r.Normal, b.Support(r.Normal));
            Assert.That(slab, Is.EqualTo(r.Distance).Within(1e-5f + 1e-5f * r.Distance), $"trial {trial}");
            Assert.That(Vector3.Distance(r.PointA, r.PointB), Is.EqualTo(r.Distance).Within(1e-5f + 1e-5f * r.Distance), $"trial {trial}");
        }
    }

    [Test]
    public void Distance_ReportsOverlap_WhenCentresCoincide()
    {
        var a = new MappedShape(ShapeDef.Box(Vector3.One), Affine.Identity);
        var b = new MappedShape(ShapeDef.Sphere(0.1f), Affine.Identity);

        DistanceResult r = Gjk.Distance(a, b);

        Assert.That(r.Overlap, Is.True);
        Assert.That(r.Distance, Is.Zero);
    }

    [Test]
    public void Distance_IsExactGap_WhenSpheresAreSeparatedAlongAxis()
    {
        var a = new MappedShape(ShapeDef.Sphere(0.5f), Affine.FromRotationScale(Quaternion.Identity, Vector3.One, new Vector3(3, 0, 0)));
        var b = new MappedShape(ShapeDef.Sphere(1f), Affine.Identity);

        DistanceResult r = Gjk.Distance(a, b);

        Assert.That(r.Overlap, Is.False);
        Assert.That(r.Distance, Is.EqualTo(1.5f).Within(1e-5f));
        Assert.That(Vector3.Distance(r.Normal, Vector3.UnitX), Is.LessThan(1e-3f));
        Assert.That(Vector3.Distance(r.PointA, new Vector3(2.5f, 0, 0)), Is.LessThan(1e-3f));
        Assert.That(Vector3.Distance(r.PointB, new Vector3(1f, 0, 0)), Is.LessThan(1e-3f));
    }
}
