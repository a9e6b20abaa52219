using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// The bound along a direction on how far a colliding body's lowest extent can move toward another collider
/// (<c>CollisionTrajectory.ApproachAlong</c>), which lets the search for a second surface prove a static half-space
/// apart without stepping: a formula worked by hand on a straight bounce, and a property over random collisions that
/// it covers the real motion of the collision pose.
/// </summary>
[TestFixture]
public sealed class CollisionApproachBoundTests
{
    /// <summary>Round-off of a pose's extent at these scales (m); the proof that uses the bound keeps a margin of at least 1e-4 m.</summary>
    private const double RoundOff = 1e-6;

    /// <summary>A ball of <paramref name="radius"/> dropped at 5 m/s onto a floor without gravity, stepped at 240 Hz into its collision.</summary>
    internal static (CartoonWorld World, BodyId Ball) StraightBounce(float radius)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(radius), Position = new Vector3(0f, 1.5f, 0f), Velocity = new Vector3(0f, -5f, 0f), Style = CartoonStyle.Figure1 });
        while (world.GetMode(ball) != BodyMode.Collision)
        {
            world.Step(1f / 240f);
        }

        return (world, ball);
    }

    [Test]
    public void ApproachBound_IsTheChangeOfShapeAlongTheDirection_ForAStraightBounce()
    {
        // A 0.5 m ball falling straight onto the floor without gravity: no turn, no stick, its axis stays vertical,
        // so along x its lowest extent is -0.5 lat(s) with lat = 1/sqrt(s), and the bound is 1.001 x 0.5 x the larger
        // of |ds| and |d lat| (+1e-7 m); along a direction at 45 degrees to the floor's normal the normal's part adds
        // (1 + cos 45°) times as much; straight up against the normal twice as much.
        const float Radius = 0.5f;
        (CartoonWorld world, BodyId ball) = StraightBounce(Radius);

        double t0 = world.Time;
        double t1 = Math.Min(t0 + 0.02, world.CollisionEndTime(ball));
        double e0 = world.CollisionExtentAlong(ball, Vector3.UnitX, t0);
        double e1 = world.CollisionExtentAlong(ball, Vector3.UnitX, t1);
        double lat0 = -e0 / Radius, lat1 = -e1 / Radius;
        double s0 = 1.0 / (lat0 * lat0), s1 = 1.0 / (lat1 * lat1);
        Assert.That(s1, Is.LessThan(s0 - 0.05), "the interval lies in the squash half, the ball widening");
        double shape = 1.001 * Radius * Math.Max(Math.Abs(s1 - s0), Math.Abs(lat1 - lat0));

        Assert.That(world.CollisionApproachBound(ball, Vector3.UnitX, t0, t1), Is.EqualTo(shape + 1e-7).Within(2e-6));
        Assert.That(world.CollisionApproachBound(ball, -Vector3.UnitZ, t0, t1), Is.EqualTo(shape + 1e-7).Within(2e-6));
        Assert.That(world.CollisionApproachBound(ball, Vector3.Normalize(new Vector3(1f, 1f, 0f)), t0, t1), Is.EqualTo((1.0 + Math.Sqrt(0.5)) * shape + 1e-7).Within(2e-6));
        Assert.That(world.CollisionApproachBound(ball, -Vector3.UnitY, t0, t1), Is.EqualTo(2.0 * shape + 1e-7).Within(2e-6));
        // And it covers the real widening: the extent along x moved by 0.5 (lat1 - lat0) towards a wall there.
        Assert.That(e0 - e1, Is.EqualTo(Radius * (lat1 - lat0)).Within(1e-6));
        Assert.That(e0 - e1, Is.LessThanOrEqualTo(world.CollisionApproachBound(ball, Vector3.UnitX, t0, t1)));
    }

    internal sealed record Spec(ShapeDef Shape, CartoonStyle Style, Vector3 Normal, Quaternion Orientation, float Speed, float Slant, Vector3 Tangent, Vector3 Gravity, bool Planar, int Seed, float Target)
    {
        public override string ToString() => $"{Shape.Kind} {Style.Restitution}/{Style.MaxStretch}/{Style.MinSquash}/{Style.SquashRate} n {Normal} q {Orientation} v {Speed} slant {Slant} g {Gravity} planar {Planar} seed {Seed} target ball {Target}";
    }

    /// <summary>Random throws of a body at a static plane or a ball at rest (shared with <see cref="CollisionDisplacementBoundTests"/>).</summary>
    internal static readonly Gen<Spec> Specs =
        from shape in WorldGen.BodyShape(0.05f, 0.5f)
        from style in WorldGen.Style
        from normal in WorldGen.UnitVector
        from orientation in WorldGen.Rotation
        from speed in Gen.Float[0.3f, 20f]
        from slant in Gen.Frequency((1, Gen.Const(0f)), (4, Gen.Float[0f, 1.4f]))
        from tangent in WorldGen.UnitVector
        from g in Gen.Frequency((1, Gen.Const(0f)), (3, Gen.Float[0f, 20f]))
        from gravity in WorldGen.UnitVector
        from planar in Gen.Frequency((3, Gen.Const(false)), (1, Gen.Const(true)))
        from seed in Gen.Int[0, 1_000_000]
        from target in Gen.Frequency((2, Gen.Const(0f)), (1, Gen.Float[0.05f, 0.5f]))
        select new Spec(shape, style, normal, orientation, speed, slant, tangent, g * gravity, planar, seed, target);

    [Test]
    public void ApproachBound_CoversTheCollisionPosesMotion_AlongAnyDirection_InRandomCollisions()
    {
        int collisions = 0, framed = 0;
        long checks = 0;
        double tightest = 0.0;
        object gate = new();
        PropertySeeds.Sample(Specs, spec =>
        {
            BodyId body = Throw(spec, out CartoonWorld world, out Vector3 n, out Vector3 tangent);
            bool ball = spec.Target > 0f;
            var random = new Random(spec.Seed);
            int local = 0, localFramed = 0;
            long localChecks = 0;
            double localTightest = 0.0;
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
                localFramed += ball && !float.IsNaN(world.CollisionApproachBound(body, n, now, end)) ? 1 : 0;
                for (int interval = 0; interval < 6; interval++)
                {
                    double t0 = interval == 0 ? now : now + (end - now) * random.NextDouble();
                    double t1 = interval == 1 ? end : t0 + (end - t0) * random.NextDouble();
                    for (int d = 0; d < 8; d++)
                    {
                        Vector3 m = d switch
                        {
                            0 => -n,
                            1 => tangent,
                            2 => -tangent,
                            3 => Vector3.Normalize(Vector3.Cross(n, tangent)),
                            _ => RandomUnit(random),
                        };
                        if (spec.Planar && d >= 4)
                        {
                            m = InPlane(m);
                        }

                        float bound = world.CollisionApproachBound(body, m, t0, t1);
                        if (float.IsNaN(bound))
                        {
                            continue;
                        }

                        double e0 = world.CollisionExtentAlong(body, m, t0);
                        for (int k = 1; k <= 24; k++)
                        {
                            double t = t0 + (t1 - t0) * (k == 24 ? 1.0 : random.NextDouble());
                            double approach = e0 - world.CollisionExtentAlong(body, m, t);
                            localChecks++;
                            if (bound > 1e-3f)
                            {
                                localTightest = Math.Max(localTightest, approach / bound);
                            }

                            if (!(approach <= bound + RoundOff))
                            {
                                throw new Exception($"along {m} from t0 {t0:R} to {t:R} (t1 {t1:R}, collision ends {end:R}) the lowest extent moved {approach:E3} m, over the bound {bound:E3} m");
                            }
                        }
                    }
                }
            }

            lock (gate)
            {
                collisions += local > 0 ? 1 : 0;
                framed += localFramed > 0 ? 1 : 0;
                checks += localChecks;
                tightest = Math.Max(tightest, localTightest);
            }
        }, count: 400, print: s => s.ToString());

        TestContext.Out.WriteLine($"{collisions} collisions ({framed} against a ball, in a moving frame), {checks} samples, the closest came to {tightest:P4} of its bound");
        Assert.That(collisions, Is.GreaterThan(200), "most random throws collide");
        Assert.That(framed, Is.GreaterThan(40), "a third of the throws hit a ball: the frame moves");
        // The bound is not vacuous: some motion comes within a fifth of it (a bound 5x looser would still pass the check above).
        Assert.That(tightest, Is.GreaterThan(0.2));
    }

    /// <summary>
    /// The world of one <see cref="Spec"/>: the body thrown at a static plane through the origin (normal
    /// <paramref name="n"/>) or, with a target, at a ball of that radius at rest there (the collision's frame then moves
    /// with the pair's centre of mass); <paramref name="tangent"/> is the direction along the plane it is thrown.
    /// </summary>
    internal static BodyId Throw(Spec spec, out CartoonWorld world, out Vector3 n, out Vector3 tangent)
    {
        n = spec.Normal;
        tangent = spec.Tangent;
        Vector3 gravity = spec.Gravity;
        Quaternion orientation = spec.Orientation;
        if (spec.Planar)
        {
            n = InPlane(n);
            tangent = InPlane(tangent);
            gravity.Z = 0f;
            orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 2f * MathF.Atan2(orientation.Z, orientation.W));
        }

        tangent = spec.Planar ? new Vector3(-n.Y, n.X, 0f) * (tangent.X >= 0f ? 1f : -1f) : Vector3.Normalize(tangent - Vector3.Dot(tangent, n) * n + 1e-3f * Perpendicular(n));
        // Against a static plane through the origin or, with a target, a ball of that radius at rest there (the
        // collision's frame then moves with the pair's centre of mass).
        bool ball = spec.Target > 0f;
        world = new CartoonWorld(new WorldDef { Gravity = ball ? Vector3.Zero : gravity, Deformation = spec.Planar ? DeformationMode.Planar : DeformationMode.Volume, BodyContacts = ball });
        float reach = WorldGen.Reach(spec.Shape) * spec.Style.MaxStretch;
        if (ball)
        {
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(spec.Target), Position = -spec.Target * n, Style = CartoonStyle.Figure1 });
        }
        else
        {
            world.AddCollider(ColliderDef.HalfSpace(n, Vector3.Zero));
        }

        Vector3 velocity = spec.Speed * (-MathF.Cos(spec.Slant) * n + MathF.Sin(spec.Slant) * tangent);
        BodyId body = world.CreateBody(new BodyDef { Shape = spec.Shape, Position = (reach + 0.05f + 0.02f * spec.Speed) * n, Velocity = velocity, Orientation = orientation, Style = spec.Style });
        return body;
    }

    private static Vector3 InPlane(Vector3 v)
    {
        var flat = new Vector3(v.X, v.Y, 0f);
        return flat.LengthSquared() > 1e-6f ? Vector3.Normalize(flat) : Vector3.UnitY;
    }

    private static Vector3 Perpendicular(Vector3 n) => MathF.Abs(n.X) < 0.9f ? Vector3.Normalize(Vector3.Cross(n, Vector3.UnitX)) : Vector3.Normalize(Vector3.Cross(n, Vector3.UnitY));

    private static Vector3 RandomUnit(Random random)
    {
        var v = new Vector3(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f);
        return v.LengthSquared() > 1e-4f ? Vector3.Normalize(v) : Vector3.UnitX;
    }
}
