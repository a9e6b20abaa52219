using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A body on a body that moves across under it: it slides on it in its frame, slowed by Coulomb friction (the style's,
/// as on a moving collider), rests on it once it has its speed, and is then carried; it falls where it leaves it.
/// </summary>
[TestFixture]
public sealed class BodyFrictionTests
{
    private const float Dt = 1f / 60f;
    private const float PlatformSpeed = 1f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    // The box is 0.5 m tall and 1 m wide (half extents 0.25 along its axis, stood upright, and 0.5 across).
    private static readonly ShapeDef Box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));

    // Worked by hand for the Figure 1 style (mu = 0.5) under g = 9.81 m/s^2 on a level box: friction decelerates the
    // sliding box relative to the box under it at mu g = 4.905 m/s^2, so a box picking up 1 m/s slides for
    // v / (mu g) = 0.20387 s and slips v^2 / (2 mu g) = 0.10194 m behind the box under it.
    private const float SlideTime = 1f / (0.5f * 9.81f);
    private const float Slip = 1f / (2f * 0.5f * 9.81f);

    /// <summary>
    /// A box resting on a kinematic platform that then moves at 1 m/s (the box is carried), and a second box created
    /// 1 mm above it at <paramref name="offsetX"/> (relative to the lower box's centre) once the platform moves.
    /// </summary>
    private static CartoonWorld CarriedBoxAndDrop(float offsetX, out ColliderId platform, out BodyId lower, out BodyId upper, out int step)
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(20f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        platform = w.AddCollider(platformDef);
        lower = w.CreateBody(new BodyDef { Shape = Box, Position = new Vector3(0f, 0.251f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        step = 0;
        for (; step < 60; step++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(lower), Is.EqualTo(BodyMode.Rest), "setup: the lower box rests");
        for (int k = 0; k < 30; k++)
        {
            Move(w, platform, ref step);
        }

        Assert.That(w.GetMotion(lower).Velocity.X, Is.EqualTo(PlatformSpeed).Within(1e-5f), "setup: the lower box is carried");
        Vector3 c = w.GetPose(lower).Center;
        upper = w.CreateBody(new BodyDef { Shape = Box, Position = new Vector3(c.X + offsetX, c.Y + 0.5f + 1e-3f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        return w;
    }

    /// <summary>Moves the platform on by one step at 1 m/s (from step 60) and steps the world.</summary>
    private static void Move(CartoonWorld w, ColliderId platform, ref int step)
    {
        step++;
        w.MoveKinematic(platform, new Vector3(PlatformSpeed * (step - 60) * Dt, -0.25f, 0f));
        w.Step(Dt);
    }

    [Test]
    public void BoxDroppedOnACarriedBox_SlidesAsFrictionAllows_ThenIsCarried()
    {
        CartoonWorld w = CarriedBoxAndDrop(0f, out ColliderId platform, out BodyId lower, out BodyId upper, out int step);
        double started = double.NaN, ended = double.NaN;
        float startOffset = float.NaN, lowerBefore = w.GetPose(lower).Center.X;
        bool rested = false;
        int moves = 0;
        for (int k = 0; k < 60 && !rested; k++)
        {
            Move(w, platform, ref step);
            moves++;
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == upper && e.Kind == CartoonEventKind.SlideStarted)
                {
                    started = e.Time;
                    // Where the upper box stood on the lower one as it began to slide: both poses at that instant.
                    startOffset = w.GetPose(upper, e.Time).Center.X - w.GetPose(lower, e.Time).Center.X;
                }

                if (e.Body == upper && e.Kind == CartoonEventKind.SlideEnded)
                {
                    ended = e.Time;
                }
            }

            rested = w.GetMode(upper) == BodyMode.Rest;
        }

        TestContext.Out.WriteLine($"slid from {started:F5} s to {ended:F5} s; offset {startOffset:F5} m -> {w.GetPose(upper).Center.X - w.GetPose(lower).Center.X:F5} m");
        Assert.That(rested, Is.True, "the upper box comes to rest on the lower one");
        Assert.That(ended - started, Is.EqualTo(SlideTime).Within(1e-4), "slide time v / (mu g)");
        float offset = w.GetPose(upper).Center.X - w.GetPose(lower).Center.X;
        Assert.That(offset - startOffset, Is.EqualTo(-Slip).Within(1e-4f), "slip v^2 / (2 mu g)");
        Assert.That(w.SignedDistance(upper, lower), Is.InRange(-1e-4f, 2e-3f), "on the lower box");

        // The lower box is not disturbed (its support takes the landing and the friction, as a collider would): it moves
        // with the platform exactly, and at its speed.
        Assert.That(w.GetPose(lower).Center.X - lowerBefore, Is.EqualTo(PlatformSpeed * moves * Dt).Within(1e-5f));
        Assert.That(w.GetMotion(lower).Velocity.X, Is.EqualTo(PlatformSpeed).Within(1e-5f));

        // Carried from then on: held still on the lower box, at the platform's speed, for 2 s.
        for (int k = 0; k < 120; k++)
        {
            Move(w, platform, ref step);
            Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), $"step {step}");
            Assert.That(w.GetPose(upper).Center.X - w.GetPose(lower).Center.X, Is.EqualTo(offset).Within(1e-5f), $"step {step}");
        }

        Assert.That(w.GetMotion(upper).Velocity.X, Is.EqualTo(PlatformSpeed).Within(1e-5f));
        Assert.That(w.GetPose(upper).Center.Y, Is.EqualTo(0.75f).Within(2e-3f), "stands on the lower box");
    }

    [Test]
    public void BoxSlidingOnACarriedBox_FallsOffItsEdge_WhenItSlipsPastIt()
    {
        // Dropped with 5 cm of its 1 m width over the lower box's trailing edge: the 0.102 m slip takes it off.
        CartoonWorld w = CarriedBoxAndDrop(-0.95f, out ColliderId platform, out BodyId lower, out BodyId upper, out int step);
        bool slid = false;
        float apart = float.NaN;
        for (int k = 0; k < 180; k++)
        {
            Move(w, platform, ref step);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == upper && e.Kind == CartoonEventKind.SlideStarted && float.IsNaN(apart))
                {
                    slid = true;
                }

                if (e.Body == upper && e.Kind == CartoonEventKind.SlideEnded && slid && float.IsNaN(apart))
                {
                    // Where it left the lower box: the two centres, at that instant, a box's width (1 m) apart.
                    apart = w.GetPose(lower, e.Time).Center.X - w.GetPose(upper, e.Time).Center.X;
                }
            }
        }

        TestContext.Out.WriteLine($"left the lower box with its centre {apart:F5} m behind the lower box's");
        Assert.That(slid, Is.True, "it slides on the lower box");
        Assert.That(apart, Is.InRange(1f, 1f + 1e-3f), "it falls where its face leaves the lower box's");
        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest));
        // (Sliding on the platform, a collider, it turned its axis onto its motion: it may rest on its side.)
        Assert.That(w.SignedDistance(upper, platform, out _), Is.InRange(-1e-4f, 2e-3f), "it rests on the platform");
        Assert.That(w.GetPose(upper).Center.X, Is.LessThan(w.GetPose(lower).Center.X - 0.75f), "behind the lower box");
        Assert.That(w.GetMotion(upper).Velocity.X, Is.EqualTo(PlatformSpeed).Within(1e-5f), "carried by the platform");
    }

    [Test]
    public void BoxOnACarriedBox_FallsWithTheCarriedVelocity_WhenTheBoxBelowIsKnockedAway()
    {
        CartoonWorld w = CarriedBoxAndDrop(0f, out ColliderId platform, out BodyId lower, out BodyId upper, out int step);
        for (int k = 0; k < 60; k++)
        {
            Move(w, platform, ref step);
        }

        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), "setup: carried");
        w.SetVelocity(lower, new Vector3(7f, 0f, 0f));
        Move(w, platform, ref step);
        float woke = float.NaN;
        foreach (CartoonEvent e in w.Events)
        {
            if (e.Body == upper && e.Kind == CartoonEventKind.WokeUp)
            {
                woke = e.Speed;
            }
        }

        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.FreeSpace), "it falls at once");
        Assert.That(woke, Is.EqualTo(PlatformSpeed).Within(1e-5f), "with the velocity it was carried at");
        for (int k = 0; k < 240; k++)
        {
            Move(w, platform, ref step);
        }

        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetPose(upper).Center.Y, Is.EqualTo(0.25f).Within(2e-3f), "on the platform");
    }
}
