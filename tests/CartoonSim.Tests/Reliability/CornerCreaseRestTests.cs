using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A ball pinched between a collider's corner and a second collider's corner nearly facing it (its normals 167 degrees
/// apart) rests in the crease they make. Soak world 1cpmxjBxVHG2 (traced on ef3dcd6 and 5eeb616; main's motion since 872ccae no
/// longer reaches it): a ball (restitution 0.085) settling on a box's corner at 1 mm/s, a hull's vertex touching it on
/// the other side, skimmed off the corner at the bounce floor (a corner has no plane to slide along), met the hull at
/// once, was left from it at the bounce floor into the corner again, all at one instant: 128 events every step, its
/// clock stuck at 2.109 s for the rest of the run (CatchesUp).
/// </summary>
public class CornerCreaseRestTests
{
    // Box A's top right corner is at the origin. Ball of radius 0.1 touching it along n1 = (cos 25, sin 25): centre
    // P = 0.1 n1 = (0.090631, 0.042262). Box B (half extents 0.1 x 0.3, unturned) has its lower left corner at
    // Q = P - 0.1 n2 = (0.188444, 0.063053), touching the ball along n2 = (-cos 12, -sin 12) (P is below and left of Q:
    // the corner is B's nearest feature), so B's centre is Q + (0.1, 0.3). The two corners are |Q| = 0.19871 m apart,
    // narrower than the ball (0.2 m): it cannot drop between them without squashing.
    private const float Radius = 0.1f;
    private static readonly Vector3 N1 = new(MathF.Cos(25f * MathF.PI / 180f), MathF.Sin(25f * MathF.PI / 180f), 0f);
    private static readonly Vector3 N2 = new(-MathF.Cos(12f * MathF.PI / 180f), -MathF.Sin(12f * MathF.PI / 180f), 0f);
    private static readonly Vector3 Centre = Radius * N1;

    // The soak world's ball: restitution 0.0854, s_max 2.5, s_min 0.558, k_st 0, k_sq 3.08, rest speed 4.6e-24 (it
    // never rests for its speed), friction 0: neither the 65 degree corner below nor the overhanging one holds it alone.
    private static readonly CartoonStyle Style = new(0.08540392f, 2.5f, 0.5576923f, 0f, 3.0769231f, 4.6399998E-24f);

    [Test]
    public void Crease_Carries_TheBallBetweenTheTwoCorners()
    {
        // -g = a n1 + b n2 across the line (z): p1 = 9.81 sin 25 = 4.1459, p2 = -9.81 sin 12 = -2.0396,
        // c = n1.n2 = -cos 13 = -0.97437: a = (p1 - c p2) / (1 - c^2) = (4.1459 - 1.9873) / 0.050603 = 42.66 and
        // b = (p2 - c p1) / (1 - c^2) = (-2.0396 + 4.0397) / 0.050603 = 39.53, both positive (m/s^2).
        float p1 = 9.81f * N1.Y, p2 = 9.81f * N2.Y, c = Vector3.Dot(N1, N2);
        Assert.That(c, Is.EqualTo(-0.97437f).Within(1e-5f));
        Assert.That((p1 - c * p2) / (1f - c * c), Is.EqualTo(42.66f).Within(0.05f));
        Assert.That((p2 - c * p1) / (1f - c * c), Is.EqualTo(39.53f).Within(0.05f));
        var world = NewWorld(withFace: true);
        Assert.That(world.CreaseCarries(N1, N2, 1e-4f), Is.True);
        Assert.That(world.CreaseHolds(N1, N2, 0f), Is.True, "along the line (z) gravity pulls nothing");
    }

    [Test]
    public void Ball_RestsInTheCrease_WhenPinchedBetweenTwoNearlyFacingCorners()
    {
        CartoonWorld world = NewWorld(withFace: true);
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(Radius), Position = Centre, Style = Style });
        int lagging = 0, most = 0, events = 0;
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 30f);
            int n = 0;
            foreach (CartoonEvent e in world.Events)
            {
                n += e.Body == ball ? 1 : 0;
            }

            events += n;
            most = Math.Max(most, n);
            lagging += world.IsLagging(ball) ? 1 : 0;
        }

        Vector3 c = world.GetPose(ball).Center;
        TestContext.Out.WriteLine($"{events} events, at most {most} a step, lagging after {lagging} steps, {world.GetMode(ball)} at {c}, clock {world.BodyClock(ball)} s at {world.Time} s");
        // Before: 258 events every step (the budget, twice over for a lagging body), lagging all 60 steps, clock at 0.
        Assert.That(lagging, Is.EqualTo(0), "steps that ended with the ball behind world time");
        Assert.That(most, Is.LessThanOrEqualTo(6), "events in one step");
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        Assert.That(c.X, Is.EqualTo(Centre.X).Within(1e-4f), "at rest where it touches both");
        Assert.That(c.Y, Is.EqualTo(Centre.Y).Within(1e-4f), "at rest where it touches both");
    }

    [Test]
    public void Ball_SkimsOffTheCorner_WhenNoSecondColliderTouchesIt()
    {
        // Without box B the corner alone (65 degrees from level, friction 0) holds nothing: the ball leaves it and falls
        // past the box's right face (x = 0), its centre below the corner after 1 s.
        CartoonWorld world = NewWorld(withFace: false);
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(Radius), Position = Centre, Style = Style });
        for (int k = 0; k < 30; k++)
        {
            world.Step(1f / 30f);
        }

        Assert.That(world.IsLagging(ball), Is.False);
        Assert.That(world.GetMode(ball), Is.Not.EqualTo(BodyMode.Rest));
        Assert.That(world.GetPose(ball).Center.Y, Is.LessThan(-Radius), "fallen past the corner");
    }

    private static CartoonWorld NewWorld(bool withFace)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(-0.1f, -0.1f, 0f), new Vector3(0.1f, 0.1f, 1f), Quaternion.Identity));
        if (withFace)
        {
            Vector3 corner = Centre - Radius * N2;
            world.AddCollider(ColliderDef.Box(corner + new Vector3(0.1f, 0.3f, 0f), new Vector3(0.1f, 0.3f, 1f), Quaternion.Identity));
        }

        return world;
    }
}
