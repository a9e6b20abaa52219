using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The take-off lift moves the centre across gravity (docs/model.md, "Decision (take-off lift)"): held out of the plane
/// it left along the normal, a body leaving a steep face kept the height the normal's upward part gave it after the
/// lift ended (soak world <c>aXUEemnuQAQ2</c>).
/// </summary>
public class LiftAcrossGravityTests
{
    private static readonly Vector3 Down = new(0f, -9.81f, 0f);

    [Test]
    public void Direction_IsTheNormalsPartAcrossGravityOverItsSquaredLength_WhenTheNormalIsAtLeast30DegreesFromUp()
    {
        // n = (cos 19, sin 19): its part across gravity is (cos 19, 0), of squared length cos^2 19 = 0.8940, so the
        // direction is (1 / cos 19, 0) = (1.05762, 0): its dot with n is 1 (it clears the overlap exactly) and it rises
        // nothing. A 45 degree slope: (1 / cos 45, 0) = (1.41421, 0). Gravity along -z and n = (0.6, 0, 0.8) (36.9 degrees
        // from up): (0.6, 0, 0) / 0.36 = (1.66667, 0, 0).
        float phi = 19f * MathF.PI / 180f;
        AssertDirection(new Vector3(MathF.Cos(phi), MathF.Sin(phi), 0f), Down, new Vector3(1.05762f, 0f, 0f));
        AssertDirection(Vector3.Normalize(new Vector3(-1f, 1f, 0f)), Down, new Vector3(-1.41421f, 0f, 0f));
        AssertDirection(new Vector3(0.6f, 0f, 0.8f), new Vector3(0f, 0f, -9.81f), new Vector3(1.66667f, 0f, 0f));
    }

    [TestCase(0f, 1f, "a floor")]
    [TestCase(0.34202015f, 0.9396926f, "a slope 20 degrees from level: across gravity it would take 1 / sin 20 = 2.9 times the overlap")]
    [TestCase(1f, 0f, "a wall across gravity")]
    [TestCase(0.8f, -0.6f, "an overhang")]
    [TestCase(0f, -1f, "a ceiling")]
    public void Direction_IsTheNormal_WhenLiftingAlongItRaisesNothingOrCrossingGravityTakesMoreThanTwiceTheOverlap(float x, float y, string surface)
    {
        var n = new Vector3(x, y, 0f);
        Assert.That(LiftState.Direction(n, Down), Is.EqualTo(n), surface);
        Assert.That(LiftState.Direction(n, Vector3.Zero), Is.EqualTo(n), surface + " without gravity");
    }

    [Test]
    public void DiamondLeavingASteepCornerStraightUp_KeepsItsTakeOffEnergy_WhenItWidensBackIntoTheCornersPlane()
    {
        // Soak world aXUEemnuQAQ2 cut down to its one failing body: planar, a closed 10 m box of half-spaces with a
        // 0.94 x 0.95 m box in the middle; a never-rest diamond hull (0.77 m wide, 0.58 m tall, s_max 2.16, s_min 0.27,
        // restitution 0.2) created inside the box and thrown up at 3.3 m/s; 1/30 s steps. Pushed out to the box's right
        // face, it slides up it and runs off its top, meets the box's top-right corner (n = (0.946, 0.325), 19 degrees
        // above level) and after its collision takes off from it at t = 0.794 s straight up at 0.85 m/s. Rising, it
        // un-stretches from 1.46 to 1 and widens across its axis (lateral scale 1/s) back into the corner's plane, and
        // the take-off lift holds it out of that plane until its apex, 0.85 / 9.81 = 0.087 s later (the centre's apex
        // along n too: the velocity is vertical). Before, the lift was along n: 7.7 cm by the apex, 0.325 x 7.7 =
        // 2.5 cm up, kept when the lift ended: +0.246 J/kg from t = 0.90 s. Now it moves the centre along (1 / 0.946, 0):
        // 8.1 cm out, nothing up, so the centre's height at the apex is the take-off height plus v^2 / 2|g| and the
        // energy is the take-off's.
        var scene = new Scene(new WorldDef { Gravity = Down, Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-5f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(5f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -5f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 5f, 0f)));
        // (The soak world's tiny turns are kept: without them the diamond leaves the box's face instead of sliding up it.)
        ColliderId box = scene.Add(ColliderDef.Box(Vector3.Zero, new Vector3(0.47191012f, 0.47733507f, 1f), new Quaternion(0f, 0f, 2.5804155E-32f, 1f)));
        BodyId diamond = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(new[]
            {
                new Vector3(-0.38268706f, 0f, 0f), new Vector3(0f, 0f, 0.16129032f), new Vector3(0f, 0.28930485f, 0f),
                new Vector3(0.38268706f, 0f, 0f), new Vector3(0f, 0f, -0.16129032f), new Vector3(0f, -0.28930485f, 0f),
            }),
            Position = new Vector3(2.9942546E-05f, 0f, 0f),
            Velocity = new Vector3(1.285425E-08f, 3.2782676f, 0f),
            Orientation = new Quaternion(0f, 0f, 1.3118689E-23f, 1f),
            Style = new CartoonStyle(0.2f, 2.1612904f, 0.27272728f, 0.84415585f, 9.257419f, 0.22033899f).WithFriction(9.704E-17f).WithNeverRest(true),
        });

        CartoonWorld world = scene.World;
        CartoonEvent takeOff = default;
        bool tookOff = false;
        double t0 = double.NaN, y0 = double.NaN, vy0 = double.NaN, x0 = double.NaN, e0 = double.NaN;
        int lifted = 0, checkedSteps = 0;
        double worstHeight = 0.0, worstEnergy = double.NegativeInfinity, minGap = double.PositiveInfinity, xAtLiftEnd = double.NaN;
        for (int k = 0; k < 30; k++)
        {
            world.Step(1f / 30f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == diamond && e.Kind == CartoonEventKind.TakeOff && e.Collider == box && e.Time > 0.7)
                {
                    takeOff = e;
                    tookOff = true;
                }
            }

            if (!tookOff || world.GetMode(diamond) != BodyMode.FreeSpace)
            {
                continue;
            }

            BodyPose pose = world.GetPose(diamond);
            Vector3 v = world.GetMotion(diamond).Velocity;
            double energy = (0.5 * v.LengthSquared()) + (9.81 * pose.Center.Y);
            minGap = Math.Min(minGap, scene.MinGap(diamond));
            if (double.IsNaN(t0))
            {
                // The first step end after the take-off (events carry the contact point, not the centre).
                t0 = world.Time;
                y0 = pose.Center.Y;
                vy0 = v.Y;
                x0 = pose.Center.X;
                e0 = energy;
                Assert.That(MathF.Abs(v.X), Is.LessThan(1e-4f), "leaves straight up");
                Assert.That(world.IsLifted(diamond), Is.True, "lifted after the take-off");
                continue;
            }

            // Along the ballistic path, lifted or not: y = y0 + v_y0 tau - |g| tau^2 / 2.
            double tau = world.Time - t0;
            double expected = y0 + (vy0 * tau) - (0.5 * 9.81 * tau * tau);
            worstHeight = Math.Max(worstHeight, Math.Abs(pose.Center.Y - expected));
            worstEnergy = Math.Max(worstEnergy, energy - e0);
            checkedSteps++;
            if (world.IsLifted(diamond))
            {
                lifted++;
            }
            else if (double.IsNaN(xAtLiftEnd))
            {
                xAtLiftEnd = pose.Center.X;
            }
        }

        TestContext.Out.WriteLine($"take-off at {takeOff.Time:F4} s, n = {takeOff.Normal}, {takeOff.Speed:F4} m/s; from {t0:F4} s: {checkedSteps} step ends checked ({lifted} lifted), off the path by at most {worstHeight:E2} m, energy at most {worstEnergy:E2} J/kg above; moved out {xAtLiftEnd - x0:F4} m; min gap {minGap:E2} m");
        Assert.That(tookOff, Is.True, "took off from the box's corner after 0.7 s");
        // Straight up from the corner whose plane is 19 degrees off vertical.
        Assert.That(takeOff.Normal.X, Is.EqualTo(0.9458f).Within(1e-3f));
        Assert.That(takeOff.Normal.Y, Is.EqualTo(0.3247f).Within(1e-3f));
        Assert.That(checkedSteps, Is.GreaterThanOrEqualTo(5), "in free flight to 1 s");
        Assert.That(lifted, Is.GreaterThan(0), "lifted after the first step end");
        // Out across gravity by the overlap over n_x: the lift along n moved it 7.23 cm in x by the same step end, n_x
        // times an overlap of 7.64 cm, so now 7.64 / 0.9458 = 8.08 cm (the centre's own drift in x is under 0.1 mm).
        Assert.That(xAtLiftEnd - x0, Is.EqualTo(0.0808).Within(0.002), "held out of the corner's plane across gravity");
        Assert.That(worstHeight, Is.LessThan(1e-4), "off its ballistic height (before: 2.5 cm above from 0.9 s)");
        Assert.That(worstEnergy, Is.LessThan(1e-3), "energy above the take-off's (before: +0.246 J/kg)");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "dug into a collider");
    }

    private static void AssertDirection(Vector3 n, Vector3 gravity, Vector3 expected)
    {
        Vector3 d = LiftState.Direction(n, gravity);
        Assert.That(d.X, Is.EqualTo(expected.X).Within(1e-5f));
        Assert.That(d.Y, Is.EqualTo(expected.Y).Within(1e-5f));
        Assert.That(d.Z, Is.EqualTo(expected.Z).Within(1e-5f));
        Assert.That(Vector3.Dot(d, n), Is.EqualTo(1f).Within(1e-6f), "clears the overlap exactly");
        Assert.That(Vector3.Dot(d, gravity), Is.EqualTo(0f).Within(1e-5f), "rises nothing");
    }
}
