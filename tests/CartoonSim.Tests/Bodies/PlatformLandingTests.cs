using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// Bodies dropped onto a wide kinematic platform already moving at 1 m/s: a body it picks up slides on it undeformed
/// and can hold a body (docs/model.md, "Decision (picked up by a moving collider)"); hand-built from a traced failure of
/// <c>StackProperties.SmallStacks_AreCarried_WhenDroppedOnAMovingPlatform</c>.
/// </summary>
[TestFixture]
public sealed class PlatformLandingTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    private static void DropOnPlatform(ShapeDef lower, float lowerHalf, ShapeDef upper, float upperHalf, out CartoonWorld w, out BodyId a, out BodyId b, out int busiest, float lowerGap = 1e-3f, float upperGap = 1e-3f, float speed = 1f)
    {
        DropOnPlatform(lower, lowerHalf, upper, upperHalf, out w, out _, out a, out b, out busiest, lowerGap, upperGap, speed);
    }

    private static void DropOnPlatform(ShapeDef lower, float lowerHalf, ShapeDef upper, float upperHalf, out CartoonWorld w, out ColliderId platform, out BodyId a, out BodyId b, out int busiest, float lowerGap, float upperGap, float speed)
    {
        busiest = 0;
        w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        platform = w.AddCollider(platformDef);
        a = w.CreateBody(new BodyDef { Shape = lower, Position = new Vector3(0f, lowerGap + lowerHalf, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        b = w.CreateBody(new BodyDef { Shape = upper, Position = new Vector3(0f, lowerGap + 2f * lowerHalf + upperGap + upperHalf, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        for (int k = 1; k <= 360; k++)
        {
            w.MoveKinematic(platform, new Vector3(speed * k * Dt, -0.25f, 0f));
            w.Step(Dt);
            busiest = Math.Max(busiest, w.Events.Length);
        }
    }

    /// <summary>
    /// Seed <c>0000c3-Xy051</c>. Before a body picked up by a moving collider slid undeformed (docs/model.md, "Decision
    /// (picked up by a moving collider)"): the sphere, sliding on the platform stretched and turned onto its line, could
    /// not hold the box, so each landing was an impact whose push turned the sphere's squash into a take-off into the
    /// platform; from 0.05 s to 0.25 s the pair churned (collision, slide, free flight, 8-20 events a step) while the
    /// box hovered in free flight at x = 0, and the platform carried the sphere off under it (the box ended 3.3 m away).
    /// </summary>
    [Test]
    public void BoxDroppedOnASphereLandingOnAMovingPlatform_RestsOnIt()
    {
        DropOnPlatform(ShapeDef.Sphere(0.1944f), 0.1944f, ShapeDef.Box(new Vector3(0.1042f, 0.4516f, 0.4516f)), 0.1042f, out CartoonWorld w, out BodyId a, out BodyId b, out _);
        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetMode(b), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.SignedDistance(b, a), Is.InRange(-1e-4f, 2e-3f));
    }

    /// <summary>
    /// Seed <c>0000c3-Xy0d5</c>: a box lands on a sphere squashing on the platform, in a collision that ends in a
    /// slide. The box's push drove the sphere into the platform, yet made its squash a take-off: it hit the platform
    /// again at once, slid, was freed by the box and pushed again, all at one instant (0.195 s) until its event budget
    /// ran out. It has passed since a pair that touches without closing no longer frees a sliding body pressed onto its
    /// support (docs/model.md, "Decision (a contact that does not close)"), which cut the loop; and since a settling
    /// squash the push presses onto its support is not made a take-off at all (docs/model.md, "Decision (a settling
    /// squash pressed onto its support)"), the box's push at its first landing (0.067 s) is taken by the platform and the
    /// sphere's squash goes on to its slide.
    /// </summary>
    [Test]
    public void BoxDroppedOnASphereSquashingOnAMovingPlatform_RestsOnIt_WithoutALoopAtOneInstant()
    {
        // The seed's sizes and gaps exactly (rounded, the world settles).
        DropOnPlatform(ShapeDef.Sphere(0.34146342f), 0.34146342f, ShapeDef.Box(new Vector3(0.12909171f, 0.21875f, 0.21875f)), 0.12909171f, out CartoonWorld w, out BodyId a, out BodyId b, out int busiest, 0.001469828f, 0.0012638131f);
        Assert.That(busiest, Is.LessThan(24), "events in the busiest step");
        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetMode(b), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.SignedDistance(b, a), Is.InRange(-1e-4f, 2e-3f));
    }

    /// <summary>
    /// Two bodies of a <c>StackProperties</c> stack (its seed's sizes and gaps exactly) after the 6 s of
    /// <see cref="DropOnPlatform(ShapeDef, float, ShapeDef, float, out CartoonWorld, out BodyId, out BodyId, out int, float, float, float)"/>:
    /// both rest, the upper one stands on the lower one within the contact skin, and for one more second each moves
    /// exactly with the platform in every step.
    /// </summary>
    private static void AssertCarriedStack(ShapeDef lower, float lowerHalf, ShapeDef upper, float upperHalf, float lowerGap, float upperGap, float speed)
    {
        DropOnPlatform(lower, lowerHalf, upper, upperHalf, out CartoonWorld w, out ColliderId platform, out BodyId a, out BodyId b, out _, lowerGap, upperGap, speed);
        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.Rest), "the lower body after 6 s");
        Assert.That(w.GetMode(b), Is.EqualTo(BodyMode.Rest), "the upper body after 6 s");
        for (int k = 361; k <= 420; k++)
        {
            Vector3 beforeA = w.GetPose(a).Center, beforeB = w.GetPose(b).Center;
            w.MoveKinematic(platform, new Vector3(speed * k * Dt, -0.25f, 0f));
            w.Step(Dt);
            Assert.That(w.GetPose(a).Center.X - beforeA.X, Is.EqualTo(speed * Dt).Within(1e-5f), $"the lower body in step {k}");
            Assert.That(w.GetPose(b).Center.X - beforeB.X, Is.EqualTo(speed * Dt).Within(1e-5f), $"the upper body in step {k}");
        }

        Assert.That(w.SignedDistance(b, a), Is.InRange(-1e-4f, 2e-3f), "the upper body on the lower one");
    }

    /// <summary>
    /// Seed <c>0000c3-Xy0xf</c> (a 0.37 m sphere dropped on a 0.36 m box, platform 1 m/s). The box's squash on the
    /// platform, planned to end in the slide by which the platform picks it up, turned its axis onto the slide's line
    /// (90 degrees: the box would stand on its side); the turn's rise took the slide's speed back and the box rested at
    /// once, carried at 1 m/s, while the sphere above, falling at 0 m/s along the platform, met it and was pushed up off
    /// it: it landed 0.21 m behind the box's centre (half-width 0.24 m), slid back off its edge and fell (3.06 m off
    /// after 8 s). A squash that ends in a picked-up slide now keeps its axis on the normal line (docs/model.md,
    /// "Decision (picked up by a moving collider)"): the box slides, picked up by friction, and the sphere, pushed up
    /// off it at 0.17 m/s, lands on it while it is still slow, slides on it and rests on it.
    /// </summary>
    [Test]
    public void SphereDroppedOnABoxLandingOnAMovingPlatform_IsCarriedOnIt()
    {
        AssertCarriedStack(ShapeDef.Box(new Vector3(0.18181819f, 0.24121565f, 0.24121565f)), 0.18181819f, ShapeDef.Sphere(0.37349397f), 0.37349397f, 0.0019330495f, 0.0012667285f, 1f);
    }

    /// <summary>
    /// Seed <c>0000c3-Xy0Zt</c> (a 0.53 m box on a 0.41 m box, platform 1.07 m/s). The lower box's squash, turned onto
    /// the slide's line, rested at once, carried; the upper box, squashing against it from above with no speed along the
    /// platform, was not, fell off behind it and rested on the platform, 0.86 m clear of it after 8 s. With the axis
    /// kept through the squash (as above) both pick up the platform's speed together.
    /// </summary>
    [Test]
    public void BoxDroppedOnABoxLandingOnAMovingPlatform_IsCarriedOnIt()
    {
        AssertCarriedStack(ShapeDef.Box(new Vector3(0.26622173f, 0.3193252f, 0.3193252f)), 0.26622173f, ShapeDef.Box(new Vector3(0.20604794f, 0.25497448f, 0.25497448f)), 0.20604794f, 0.0019021982f, 0.0015666874f, 1.0731945f);
    }

    /// <summary>
    /// An upright box (0.36 m tall, 0.48 m wide) dropped 2 mm onto a platform moving at 1 m/s lands at 0.09 m/s, too
    /// slowly to bounce, moving back 1 m/s relative to the platform: its collision ends in the slide by which the
    /// platform picks it up (docs/model.md, "Decision (picked up by a moving collider)"). Its axis stays upright in
    /// every step of its squash and of its slide (before, the squash turned it onto the slide's line, 90 degrees, and
    /// the turn's rise took the slide's speed back: it rested at once, carried, with no slide), and the slide lasts
    /// v / (mu g) for its speed v relative to the platform, then it rests, carried at 1 m/s.
    /// </summary>
    [Test]
    public void BoxPickedUpByAMovingPlatform_KeepsItsAxisThroughItsSquash_AndSlidesToItsSpeed()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.18f, 0.24f, 0.24f)), Position = new Vector3(0f, 0.182f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        double started = double.NaN, ended = double.NaN;
        float speed = float.NaN;
        for (int k = 1; k <= 60; k++)
        {
            w.MoveKinematic(platform, new Vector3(k * Dt, -0.25f, 0f));
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == box && e.Kind == CartoonEventKind.SlideStarted && double.IsNaN(started))
                {
                    started = e.Time;
                    speed = e.Speed;
                }
                else if (e.Body == box && e.Kind == CartoonEventKind.SlideEnded)
                {
                    ended = e.Time;
                }
            }

            Assert.That(MathF.Abs(Quaternion.Dot(w.GetPose(box).Orientation, Upright)), Is.EqualTo(1f).Within(1e-6f), $"upright in step {k} ({w.GetMode(box)})");
        }

        Assert.That(speed, Is.EqualTo(1f).Within(1e-3f), "it slides back at the platform's speed relative to it");
        Assert.That(ended - started, Is.EqualTo(speed / (0.5 * 9.81)).Within(1e-4), "slide time v / (mu g)");
        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetMotion(box).Velocity.X, Is.EqualTo(1f).Within(1e-5f), "carried by the platform");
    }

    /// <summary>
    /// A sphere (r 0.2 m) dropped 1 mm onto a platform moving at 1 m/s is picked up by it: it slides on it undeformed
    /// (stretch 1) with its axis held while friction brings it to the platform's speed, which under 9.81 m/s² with
    /// μ = 0.5 takes v / (μ |g|) from the slide's start (0.204 s for the whole 1 m/s; its squash has already carried it
    /// part of the way), then it rests on the platform and moves with it.
    /// </summary>
    [Test]
    public void SpherePickedUpByAMovingPlatform_SlidesUndeformed_UntilItHasTheSpeed()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(0f, 0.201f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        double started = double.NaN, ended = double.NaN;
        float speed = float.NaN;
        Quaternion axis = default;
        int sliding = 0;
        for (int k = 1; k <= 60 && double.IsNaN(ended); k++)
        {
            w.MoveKinematic(platform, new Vector3(k * Dt, -0.25f, 0f));
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == ball && e.Kind == CartoonEventKind.SlideStarted && double.IsNaN(started))
                {
                    started = e.Time;
                    speed = e.Speed;
                    axis = w.GetPose(ball, e.Time).Orientation;
                }
                else if (e.Body == ball && e.Kind == CartoonEventKind.SlideEnded)
                {
                    ended = e.Time;
                }
            }

            if (w.GetMode(ball) == BodyMode.Slide)
            {
                sliding++;
                BodyPose pose = w.GetPose(ball);
                Assert.That(pose.Stretch, Is.EqualTo(1f), $"undeformed in step {k}");
                Assert.That(Quaternion.Dot(pose.Orientation, axis), Is.EqualTo(1f).Within(1e-6f), $"its axis held in step {k}");
            }
        }

        Assert.That(sliding, Is.GreaterThan(5), "it slides on the platform");
        // The slide starts at its speed relative to the platform (the event's), which friction takes in v / (mu g).
        Assert.That(speed, Is.InRange(0.5f, 1f), "it slides back relative to the platform");
        Assert.That(ended - started, Is.EqualTo(speed / (0.5 * 9.81)).Within(1e-4), "slide time v / (mu g)");
        for (int k = 61; k <= 120; k++)
        {
            w.MoveKinematic(platform, new Vector3(k * Dt, -0.25f, 0f));
            w.Step(Dt);
        }

        Assert.That(w.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetMotion(ball).Velocity.X, Is.EqualTo(1f).Within(1e-5f), "carried by the platform");
    }
}
