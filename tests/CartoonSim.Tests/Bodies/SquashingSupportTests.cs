using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class SquashingSupportTests
{
    /// <summary>
    /// Regression (the 200-body crowd, body 3 on body 74 at step 84): a box lands on the side of a ball squashing on the
    /// floor, its face 20 degrees off level, its centre 6 cm up the face from where the ball touches it, and slides on
    /// the ball. Its plane turned with the ball's turn only, so as the ball rose out of its squash (s 0.71 to 1) the
    /// ball's surface turned through it and the box sank 1.7 mm into the ball; and its support was anchored under the
    /// box's centre, off the ball, which the squash carries as if the ball reached out to it. The plane now turns with
    /// the ball's surface normal where it touches, anchored there, and the box stays out of the ball.
    /// </summary>
    [Test]
    public void BoxOnASquashingBall_StaysOutOfTheBall_WhenTheBallRisesOutOfItsSquash()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        const float r = 0.12f;
        // A ball that squashes on the floor and comes to rest there (no bounce).
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r + 0.01f, 0f), Velocity = new Vector3(0f, -2f, 0f), Style = CartoonStyle.Figure1.WithRestitution(0f) });
        bool squashed = false;
        for (int k = 0; k < 30 && !squashed; k++)
        {
            w.Step(1f / 240f);
            foreach (CartoonEvent e in w.Events)
            {
                squashed |= e.Kind == CartoonEventKind.MaxSquash && e.Body == ball;
            }
        }

        Assert.That(squashed, Is.True, "the ball reaches its deepest squash on the floor");
        BodyPose pose = w.GetPose(ball);
        Assert.That(pose.Stretch, Is.LessThan(0.8f), "deeply squashed");
        // The point of the squashed ball whose normal is n: u = r S Rᵀ n / |S Rᵀ n| in its rest frame.
        float angle = 20f * MathF.PI / 180f;
        var n = new Vector3(-MathF.Sin(angle), MathF.Cos(angle), 0f);
        var along = new Vector3(MathF.Cos(angle), MathF.Sin(angle), 0f);
        Vector3 local = pose.Scale * Vector3.Transform(n, Quaternion.Conjugate(pose.Orientation));
        Vector3 touch = pose.Center + Vector3.Transform(pose.Scale * (r * Vector3.Normalize(local)), pose.Orientation);
        // The box's end face (its axis, half length 0.12 m, along -n: a free body's axis follows its velocity) lies on the
        // tangent plane there, 0.05 mm above it, 6 cm up the face, moving onto it at 5 m/s
        // (not a steep path: its axis keeps to its velocity).
        BodyId box = w.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.12f, 0.1f, 0.1f)),
            Position = touch + (0.12f + 5e-5f) * n + 0.06f * along,
            Velocity = -5f * n,
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, angle - 0.5f * MathF.PI),
            Style = CartoonStyle.Rigid.WithRestitution(0f).WithFriction(0.8f),
        });
        Assert.That(w.SignedDistance(ball, box), Is.EqualTo(5e-5f).Within(1e-5f), "created just above the ball's surface");
        bool heldBySquash = false;
        float deepest = float.PositiveInfinity;
        for (int k = 0; k < 60; k++)
        {
            BodyMode under = w.GetMode(ball);
            w.Step(1f / 240f);
            heldBySquash |= w.GetMode(box) is BodyMode.Slide or BodyMode.Rest && under == BodyMode.Collision && w.GetMode(ball) == BodyMode.Collision;
            deepest = MathF.Min(deepest, w.SignedDistance(ball, box));
        }

        Assert.That(deepest, Is.GreaterThan(-1e-4f), "the box stays out of the ball");
        Assert.That(heldBySquash, Is.True, "the box slides on the ball while the ball rises out of its squash");
        Assert.That((w.GetMode(ball), w.GetMode(box)), Is.EqualTo((BodyMode.Rest, BodyMode.Rest)), "both end at rest, the box on the ball");
    }

    /// <summary>
    /// Regression (the 200-body crowd, body 122 on body 99 at step 59): a ball that starts to slide on a box squashing on
    /// the floor early in a step is bounded by the box's motion. The speed bound of a squashing support spreads two
    /// steps of its motion over one (10 m/s here, for a box landing at 0.7 m/s), and the island stopped the ball where
    /// that speed would carry it out of the bounds drawn at the step's start (t = 0.0328 s of 1/30 s), so it lagged
    /// and was compared at its own clock with the box at the step's end. The box's displacement bound over the rest of
    /// the step (0.17 m, under the 0.29 m of room) now stands for it, and the ball reaches the step's end.
    /// </summary>
    [Test]
    public void BallSlidingOnASquashingBox_ReachesTheStepEnd_WhenItsSlideStartsEarlyInTheStep()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        // A box 1 cm over the floor falling at 0.7 m/s, squashing to rest there (no bounce); a ball 5 cm over its top
        // falling 1 m/s faster and moving 0.5 m/s along it, which meets it at t = 0.0042 s, in the box's squash, and slides.
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.12f, 0.1f, 0.1f)), Position = new Vector3(0f, 0.11f, 0f), Velocity = new Vector3(0f, -0.7f, 0f), Style = CartoonStyle.Figure1.WithRestitution(0f) });
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.12f), Position = new Vector3(0.03f, 0.38f, 0f), Velocity = new Vector3(0.5f, -1.7f, 0f), Style = CartoonStyle.Rigid.WithRestitution(0f).WithFriction(0.8f) });
        w.Step(1f / 30f);
        double slideStart = double.NaN;
        foreach (CartoonEvent e in w.Events)
        {
            if (e.Kind == CartoonEventKind.SlideStarted && e.Body == ball)
            {
                slideStart = e.Time;
            }
        }

        Assert.That(slideStart, Is.LessThan(0.01), "the ball starts to slide on the box early in the step");
        Assert.That((w.GetMode(box), w.GetMode(ball)), Is.EqualTo((BodyMode.Collision, BodyMode.Slide)), "the box still squashes under the sliding ball");
        Assert.That(w.IsLagging(ball), Is.False, "the ball is not stopped short of the step's end");
        Assert.That(w.BodyClock(ball), Is.EqualTo(w.Time), "the ball's clock is the world's");
        Assert.That(w.SignedDistance(box, ball), Is.GreaterThan(-1e-4f), "the ball stays out of the box");
    }
}
