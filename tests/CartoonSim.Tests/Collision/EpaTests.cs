using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

[TestFixture]
public sealed class EpaTests
{
    private static Affine At(Vector3 t) => Affine.FromRotationScale(Quaternion.Identity, Vector3.One, t);

    private static PenetrationResult Penetrate(in MappedShape a, in MappedShape b)
    {
        Simplex simplex = default;
        DistanceResult d = Gjk.Distance(a, b, ref simplex);
        Assert.That(d.Overlap, Is.True, "GJK must report the overlap first");
        return Epa.Penetration(a, b, simplex);
    }

    [Test]
    public void Penetration_IsRadiusSumMinusDistance_WhenSpheresOverlap()
    {
        var a = new MappedShape(ShapeDef.Sphere(1f), At(new Vector3(1.5f, 0.2f, -0.1f)));
        var b = new MappedShape(ShapeDef.Sphere(0.8f), At(Vector3.Zero));
        float centres = a.Pose.T.Length();

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Depth, Is.EqualTo(1.8f - centres).Within(2e-3f)); // polytope approximation of a sphere
        Assert.That(Vector3.Distance(p.Normal, Vector3.Normalize(a.Pose.T)), Is.LessThan(0.05f));
    }

    [Test]
    public void Penetration_IsSmallestAxisOverlap_WhenAxisAlignedBoxesOverlap()
    {
        var a = new MappedShape(ShapeDef.Box(new Vector3(1f, 1f, 1f)), At(new Vector3(1.9f, 0.3f, 0.1f)));
        var b = new MappedShape(ShapeDef.Box(new Vector3(1f, 2f, 1f)), At(Vector3.Zero));

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Converged, Is.True);
        Assert.That(p.Depth, Is.EqualTo(0.1f).Within(1e-5f));
        Assert.That(Vector3.Distance(p.Normal, Vector3.UnitX), Is.LessThan(1e-4f));
        Assert.That(Vector3.Distance(p.PointB, p.PointA + p.Depth * p.Normal), Is.LessThan(1e-4f));
    }

    [Test]
    public void Penetration_MatchesSatDepthAndSeparates_OnRandomOverlappingHulls()
    {
        var rng = new Random(31);
        int tested = 0;
        for (int trial = 0; trial < 400 && tested < 200; ++trial)
        {
            ConvexHull ha = RandomGeometry.Hull(rng, 6 + rng.Next(20), 0.5f + rng.NextSingle());
            ConvexHull hb = RandomGeometry.Hull(rng, 6 + rng.Next(20), 0.5f + rng.NextSingle());
            Affine pa = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 1f));
            Affine pb = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 1f));
            var wa = new WorldPolytope(ha, pa);
            var wb = new WorldPolytope(hb, pb);
            if (ReferenceGeometry.Separated(wa, wb)) continue;
            var a = new MappedShape(ShapeDef.FromHull(ha), pa);
            var b = new MappedShape(ShapeDef.FromHull(hb), pb);
            Simplex simplex = default;
            DistanceResult d = Gjk.Distance(a, b, ref simplex);
            Assert.That(d.Overlap, Is.True, $"trial {trial}");
            ++tested;

            PenetrationResult p = Epa.Penetration(a, b, simplex);
            double exact = ReferenceGeometry.PenetrationDepth(wa, wb);
            Assert.That(p.Converged, Is.True, $"trial {trial}");
            Assert.That(p.Depth, Is.EqualTo(exact).Within(1e-4 * (1 + exact)), $"trial {trial}");
            Assert.That(p.Normal.Length(), Is.EqualTo(1f).Within(1e-4f));

            // Moving A by depth (plus a hair) along the normal separates; by a bit less it still overlaps.
            var moved = a;
            moved.Pose.T += p.Normal * (p.Depth + 1e-3f);
            Assert.That(ReferenceGeometry.Separated(new WorldPolytope(ha, moved.Pose), wb), Is.True, $"trial {trial}");
            DistanceResult after = Gjk.Distance(moved, b);
            Assert.That(after.Distance, Is.EqualTo(1e-3f).Within(2e-4f), $"trial {trial}");
        }

        Assert.That(tested, Is.GreaterThanOrEqualTo(150));
    }

    [Test]
    public void Penetration_IsNearZero_WhenShapesJustTouch()
    {
        var a = new MappedShape(ShapeDef.Box(Vector3.One), At(new Vector3(2f, 0.5f, 0.25f)));
        var b = new MappedShape(ShapeDef.Box(Vector3.One), At(Vector3.Zero));

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Depth, Is.LessThan(1e-5f));
        Assert.That(float.IsFinite(p.Normal.X) && float.IsFinite(p.Normal.Y) && float.IsFinite(p.Normal.Z), Is.True);
    }

    [Test]
    public void Penetration_IsNearZero_WhenACylindersRimTouchesAHullsRidge()
    {
        // The pose of soak world 62_ELNsX_7z2 at 0.333 s (brought to the origin; Reliability/RidgeContactTests): a
        // stretched cylinder held on the contact plane of a wedge's ridge, its rim along the ridge. The plane passes
        // through a ridge point with a normal between the two faces' (0.264 n1 + 0.775 n2), so the wedge lies under it
        // and the two touch: the depth is 0 up to the float round-off of the points, 2 m from the origin (2.4e-7 m).
        // GJK stops on a sliver triangle of A - B (2 mm wide, 3.7 m long); its float face normal was 1e-4 rad off, and
        // the depth read 9.6e-5 m.
        const float L = 1.8384615f;
        Vector3[] wedge =
        {
            new(-L, 0f, -L), new(L, 0f, -L), new(-L, 0f, L), new(L, 0f, L), new(-L, 2.3824623f, -L), new(-L, 0.4934139f, L),
        };
        var orientation = new Quaternion(-0.21421066f, -0.21732692f, 0.70503706f, 0.6401606f);
        var center = new Double3(0.12229866842560835, -2.252383112907695, 0.16927704296799018);
        var a = new MappedShape(ShapeDef.Cylinder(0.2965216f, 0.17142858f),
            Affine.FromRotationScale(Quaternion.Normalize(orientation), CartoonSim.Model.Stretch.Scale(1.0671613f, DeformationMode.Volume), Vector3.Zero));
        var b = new MappedShape(ShapeDef.ConvexHull(wedge), At((new Double3(0.0, -3.676923f, 0.0) - center).ToVector3()));

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Depth, Is.LessThan(1e-6f));
        // The separating direction is the contact plane's normal, (0.2354, 0.9060, 0.3516), up to the sliver's tilt.
        Assert.That(Vector3.Distance(p.Normal, Vector3.Normalize(new Vector3(0.23542558f, 0.906046f, 0.35164687f))), Is.LessThan(2e-3f));
    }
    [Test]
    public void Penetration_IsTheShallowSidesDepth_WhenACylinderLiesAtABoxsCentre()
    {
        // Soak world 9Hq4zYiB6gR1 at its creation: a planar world's cylinder (r = 0.0253 m, half-length 0.357 m, its axis
        // along -y, 4.2 urad off) created at the centre of a 1.36 x 0.88 m box 2 m deep. A - B is a box with rounded
        // edges whose flat sides are coplanar to the float round-off of their support points (1e-7 m): at its ninth
        // expansion the polytope removed, besides the two faces about the closest one, a face of the -y side, apart from
        // them, that saw the new point (in that side's plane) by 7.6e-6 m, over the 1.5e-6 m removal threshold. The
        // horizon made two loops, the faces fanned to the point from both turned inward, one facing the origin (-0.80 m)
        // was taken as the closest, and the depth read 0 (unconverged): the body was never pushed out of the box.
        // The depth is the smaller of the two in-plane overlaps: along x the box's 0.68 m plus the body's reach,
        // 0.0253165 m across its axis plus 0.357 m times the axis' 4.25e-6 lean, 0.7053180 m; along y 0.7956 m; along
        // z 1.0253 m. (The box's centre is 3.2e-9 m off the body's: +x and -x are as deep.)
        var orientation = new Quaternion(0f, 0f, -0.7071053f, 0.7071082f);
        var a = new MappedShape(ShapeDef.Cylinder(0.025316456f, 0.35714287f), Affine.FromRotationScale(orientation, Vector3.One, Vector3.Zero));
        var b = new MappedShape(ShapeDef.Box(new Vector3(0.68f, 0.43846896f, 1f)), At(new Vector3(3.202935E-09f, 2.0069851E-28f, 0f)));

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Converged, Is.True);
        // Within the polytope's 1e-5 of the size of A - B (1.48 m).
        Assert.That(p.Depth, Is.EqualTo(0.7053180f).Within(1.5e-5f));
        Assert.That(MathF.Abs(p.Normal.X), Is.GreaterThan(1f - 1e-6f));
    }

    [Test]
    public void Penetration_IsTheShallowSidesDepth_WhenABoxLiesAtABoxsCentre()
    {
        // Found by a fuzz of bodies near a box's centre, turned by quarter turns give or take 5 urad (the kind of world of
        // 9Hq4zYiB6gR1): a 0.82 x 0.088 m box turned half a turn (its quaternion 3e-6 over unit, as a world stores it)
        // 2.4 um off the centre of a 1.62 x 2.0 m box. A - B's sides are coplanar to round-off, and the polytope was
        // left slightly non-convex by faces kept within the removal threshold: at its seventh expansion the closest
        // face's support was a vertex it had already, 1.9e-5 m beyond it. Added again, the fan about it folded a face to
        // face the origin (-1.04 m), taken as the closest from then on: depth 0 (with every face that saw a new point
        // removed, as before, the search broke by another way, depth 0 at the iteration cap). The search now ends on the
        // face from before a fold.
        // The depth is the smaller overlap, along y: the box's 1.0009152 m plus the body's reach, 0.044072583 x 1.000012
        // (the quaternion's excess) plus 0.41229248 m times the half turn's 3.25e-6 lean, less the 2.42e-6 m offset:
        // 1.0449872 m (along -y 4.8 um more; along x 1.224 m, along z 1.047 m).
        var orientation = new Quaternion(0f, 0f, 1.000003f, 1.6252187E-06f);
        var a = new MappedShape(ShapeDef.Box(new Vector3(0.41229248f, 0.044072583f, 0.04715821f)), Affine.FromRotationScale(orientation, Vector3.One, Vector3.Zero));
        var b = new MappedShape(ShapeDef.Box(new Vector3(0.81171703f, 1.0009152f, 1f)), At(new Vector3(-3.50227E-07f, -2.4216977E-06f, 0f)));

        PenetrationResult p = Penetrate(a, b);

        // Within the polytope's 1e-5 of the size of A - B (1.9 m).
        Assert.That(p.Depth, Is.EqualTo(1.0449872f).Within(2e-5f));
        Assert.That(MathF.Abs(p.Normal.Y), Is.GreaterThan(1f - 1e-6f));
    }

    [Test]
    public void Penetration_IsTheSmallestAxisOverlap_ForBodiesNearlySquareAtABoxsCentre()
    {
        // Bodies (boxes, cylinders, prisms) turned about z by quarter turns give or take 5 urad, some with the quaternion
        // 3e-6 over unit as a world stores it, 1e-9 to 1e-2 m off the centre of a box 0.6-2.6 m across: A - B's flat
        // sides are coplanar to round-off, where the polytope broke (9Hq4zYiB6gR1). Deep inside, the depth is the smallest
        // overlap along the three axes, from the two shapes' supports (to the square of the turn, 1e-11 m). Before the
        // removal walked from the closest face and the search stopped at a fold, 755 of these 4,000 read more than
        // 1e-4 m off (many 0); with the walk alone, 6; with both, the worst is 3.0e-5 m (a search ended at a fold,
        // within its support's gap).
        var rng = new Random(7);
        int tested = 0;
        double worst = 0.0;
        for (int trial = 0; trial < 4000; trial++)
        {
            float r = 0.01f + 0.3f * rng.NextSingle(), hl = 0.02f + 0.4f * rng.NextSingle();
            int kind = rng.Next(3);
            ShapeDef shape = kind == 0 ? ShapeDef.Cylinder(r, hl) : kind == 1 ? ShapeDef.Box(new Vector3(hl, r, 0.02f + 0.3f * rng.NextSingle())) : ShapeDef.Cylinder(r, hl, 3 + rng.Next(10));
            float angle = (MathF.PI / 2f) * rng.Next(4) + (float)(rng.NextDouble() - 0.5) * 1e-5f;
            var q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, angle);
            if (rng.Next(2) == 0)
            {
                q = new Quaternion(q.X, q.Y, q.Z * (1f + 3e-6f), q.W);
            }

            var a = new MappedShape(shape, Affine.FromRotationScale(q, Vector3.One, Vector3.Zero));
            var half = new Vector3(0.3f + rng.NextSingle(), 0.3f + rng.NextSingle(), rng.Next(2) == 0 ? 1f : 0.3f + rng.NextSingle());
            var offset = new Vector3((float)((rng.NextDouble() - 0.5) * Math.Pow(10, -2 - 7 * rng.NextDouble())), (float)((rng.NextDouble() - 0.5) * Math.Pow(10, -2 - 7 * rng.NextDouble())), 0f);
            var b = new MappedShape(ShapeDef.Box(half), At(offset));
            double expected = double.MaxValue;
            for (int axis = 0; axis < 3; axis++)
            {
                Vector3 d = Vector3.Zero;
                d[axis] = 1f;
                expected = Math.Min(expected, Vector3.Dot(a.Support(d), d) - Vector3.Dot(b.Support(-d), d));
                expected = Math.Min(expected, Vector3.Dot(b.Support(d), d) - Vector3.Dot(a.Support(-d), d));
            }

            if (expected <= 0.01)
            {
                continue;
            }

            PenetrationResult p = Penetrate(a, b);
            tested++;
            worst = Math.Max(worst, Math.Abs(p.Depth - expected));
            Assert.That(p.Depth, Is.EqualTo(expected).Within(5e-5), $"trial {trial}: {shape.Kind}, q {q}, box {half}, offset {offset}");
        }

        TestContext.Out.WriteLine($"{tested} bodies, worst {worst:E2} m");
        Assert.That(tested, Is.GreaterThan(3000));
    }
}
