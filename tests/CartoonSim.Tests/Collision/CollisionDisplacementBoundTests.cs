using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// The bound on how far any point of a colliding body moves over an interval (<c>CollisionTrajectory.MaxDisplacement</c>),
/// which culls the colliders a second-surface search need not look at and sizes every step of that search: a value
/// worked by hand on a straight bounce, and a property that every point of random collisions, sampled densely, stays
/// within it.
/// </summary>
[TestFixture]
public sealed class CollisionDisplacementBoundTests
{
    /// <summary>Round-off of a pose's points at these scales (m).</summary>
    private const double RoundOff = 1e-6;

    [Test]
    public void DisplacementBound_IsTwiceTheRadiusTimesTheChangeOfScale_ForAStraightBounce()
    {
        // A 0.5 m ball falling straight onto the floor without gravity: no turn and no stick, so with no pending push
        // the centre sits at R s over the contact point and a point moves by at most 2 R times the larger change of
        // the axis' stretch s and the lateral scale 1/sqrt(s) (1.001 x that, + 1e-7 m). The top of the ball, at 2 R s,
        // moves by exactly 2 R |ds|: the bound is within 0.1 % of the real motion (it was 3 R, plus a turn term).
        const float Radius = 0.5f;
        (CartoonWorld world, BodyId ball) = CollisionApproachBoundTests.StraightBounce(Radius);

        double t0 = world.Time;
        double t1 = Math.Min(t0 + 0.02, world.CollisionEndTime(ball));
        double lat0 = -world.CollisionExtentAlong(ball, Vector3.UnitX, t0) / Radius;
        double lat1 = -world.CollisionExtentAlong(ball, Vector3.UnitX, t1) / Radius;
        double s0 = 1.0 / (lat0 * lat0), s1 = 1.0 / (lat1 * lat1);
        Assert.That(s1, Is.LessThan(s0 - 0.05), "the interval lies in the squash half, the ball flattening");
        Assert.That(Math.Abs(s1 - s0), Is.GreaterThan(Math.Abs(lat1 - lat0)), "the axis changes more than the lateral scale near s = 1");

        float bound = world.CollisionDisplacementBound(ball, t0, t1);
        Assert.That(bound, Is.EqualTo(1.001 * 2.0 * Radius * Math.Abs(s1 - s0) + 1e-7).Within(2e-6));

        // The top of the ball is the local stretch axis' end that lies higher.
        Vector3 top = world.CollisionPointAt(ball, Radius * Vector3.UnitX, t0).Y > world.CollisionPointAt(ball, -Radius * Vector3.UnitX, t0).Y ? Radius * Vector3.UnitX : -Radius * Vector3.UnitX;
        Double3 a = world.CollisionPointAt(ball, top, t0), b = world.CollisionPointAt(ball, top, t1);
        Assert.That(a.Y, Is.EqualTo(2.0 * Radius * s0).Within(1e-5));
        double moved = (b - a).Length();
        Assert.That(moved, Is.EqualTo(2.0 * Radius * (s0 - s1)).Within(1e-5));
        Assert.That(moved, Is.LessThanOrEqualTo(bound));
    }

    [Test]
    public void DisplacementBound_CoversEveryPointsMotion_InRandomCollisions()
    {
        // Random throws at a static plane (any direction, slant, gravity, style, shape; planar or not), a third at a
        // ball at rest, whose contact frame moves with the pair. In every collision step, over random intervals from
        // the step's start to the collision's end, points on the body's surface (each the support point of a random
        // local direction, a material point) are sampled at 24 times: each must lie within the bound over the interval
        // up to that time of where it was at the interval's start.
        int collisions = 0;
        long checks = 0;
        double tightest = 0.0;
        object gate = new();
        PropertySeeds.Sample(CollisionApproachBoundTests.Specs, spec =>
        {
            BodyId body = CollisionApproachBoundTests.Throw(spec, out CartoonWorld world, out _, out _);
            var random = new Random(spec.Seed);
            int local = 0;
            long localChecks = 0;
            double localTightest = 0.0;
            Span<Vector3> points = stackalloc Vector3[8];
            for (int step = 0; step < 240; step++)
            {
                world.Step(1f / 60f);
                if (world.GetMode(body) != BodyMode.Collision)
                {
                    if (local > 0)
                    {
                        break;
                    }

                    continue;
                }

                double now = world.Time;
                double end = world.CollisionEndTime(body);
                if (!(end > now))
                {
                    continue;
                }

                local++;
                for (int p = 0; p < points.Length; p++)
                {
                    points[p] = ShapeSupport.Support(spec.Shape, RandomUnit(random));
                }

                for (int interval = 0; interval < 6; interval++)
                {
                    double t0 = interval == 0 ? now : now + (end - now) * random.NextDouble();
                    double t1 = interval == 1 ? end : t0 + (end - t0) * random.NextDouble();
                    for (int p = 0; p < points.Length; p++)
                    {
                        Double3 x0 = world.CollisionPointAt(body, points[p], t0);
                        for (int k = 1; k <= 24; k++)
                        {
                            double t = t0 + (t1 - t0) * (k == 24 ? 1.0 : k / 24.0 + random.NextDouble() / 24.0);
                            float bound = world.CollisionDisplacementBound(body, t0, t);
                            double moved = (world.CollisionPointAt(body, points[p], t) - x0).Length();
                            localChecks++;
                            if (bound > 1e-3f)
                            {
                                localTightest = Math.Max(localTightest, moved / bound);
                            }

                            if (!(moved <= bound + RoundOff))
                            {
                                throw new Exception($"point {points[p]} from t0 {t0:R} to {t:R} (collision ends {end:R}) moved {moved:E3} m, over the bound {bound:E3} m");
                            }
                        }
                    }
                }
            }

            lock (gate)
            {
                collisions += local > 0 ? 1 : 0;
                checks += localChecks;
                tightest = Math.Max(tightest, localTightest);
            }
        }, count: 400, print: s => s.ToString());

        TestContext.Out.WriteLine($"{collisions} collisions, {checks} samples, the furthest point came to {tightest:P4} of its bound");
        Assert.That(collisions, Is.GreaterThan(200), "most random throws collide");
        // The bound is tight: some point comes within a tenth of it (a straight bounce's top moves by 2 R ds).
        Assert.That(tightest, Is.GreaterThan(0.9));
    }

    private static Vector3 RandomUnit(Random random)
    {
        var v = new Vector3(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f);
        return v.LengthSquared() > 1e-4f ? Vector3.Normalize(v) : Vector3.UnitX;
    }
}
