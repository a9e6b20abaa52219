using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.MonoGame;
using NUnit.Framework;
using XnaMatrix = Microsoft.Xna.Framework.Matrix;
using XnaQuaternion = Microsoft.Xna.Framework.Quaternion;
using XnaVector3 = Microsoft.Xna.Framework.Vector3;

namespace CartoonSim.Engines.Tests;

public class MonoGameTests
{
    [Test]
    public void ToXnaMatrix_TransformsRestPointsLikeNumerics_WhenPoseIsStretchedOrSquashed()
    {
        Vector3[] points = Samples.RestPoints(1);
        foreach (BodyPose pose in Samples.StretchedPoses(11))
        {
            XnaMatrix m = pose.ToXnaMatrix();
            foreach (Vector3 p in points)
            {
                Vector3 actual = XnaVector3.Transform(p.ToXna(), m).ToNumerics();
                Samples.AssertClose(actual, Vector3.Transform(p, pose.Matrix), $"stretch {pose.Stretch}");
            }
        }
    }

    [Test]
    public void ToXnaMatrix_ComposesWithParentLikeNumerics_WhenMultipliedOnTheRight()
    {
        Matrix4x4 parent = Matrix4x4.CreateFromYawPitchRoll(0.3f, -0.7f, 1.1f) * Matrix4x4.CreateTranslation(1f, 2f, 3f);
        foreach (BodyPose pose in Samples.StretchedPoses(12))
        {
            XnaMatrix world = pose.ToXnaMatrix() * parent.ToXna();
            Samples.AssertClose(world.ToNumerics(), pose.Matrix * parent, "pose * parent");
        }
    }

    [Test]
    public void ToXna_RoundTripsQuaternionsExactly_ForRandomUnitQuaternions()
    {
        var random = new Random(2);
        for (int i = 0; i < 100; i++)
        {
            Quaternion q = Samples.RandomRotation(random);
            Assert.That(q.ToXna().ToNumerics(), Is.EqualTo(q));
        }
    }

    [Test]
    public void ToXna_RotatesVectorsLikeNumerics_ForRandomUnitQuaternions()
    {
        var random = new Random(3);
        for (int i = 0; i < 100; i++)
        {
            Quaternion q = Samples.RandomRotation(random);
            var v = new Vector3(Samples.Signed(random), Samples.Signed(random), Samples.Signed(random));
            Samples.AssertClose(XnaVector3.Transform(v.ToXna(), q.ToXna()).ToNumerics(), Vector3.Transform(v, q), "rotated vector");
        }
    }

    [Test]
    public void ToXna_RoundTripsVectorsExactly_ForRandomVectors()
    {
        var random = new Random(4);
        for (int i = 0; i < 100; i++)
        {
            var v = new Vector3(Samples.Signed(random) * 1e4f, Samples.Signed(random), Samples.Signed(random) * 1e-4f);
            XnaVector3 x = v.ToXna();
            Assert.That((x.X, x.Y, x.Z), Is.EqualTo((v.X, v.Y, v.Z)));
            Assert.That(x.ToNumerics(), Is.EqualTo(v));
        }
    }

    [TestCase(0f)]
    [TestCase(0.25f)]
    [TestCase(0.6f)]
    [TestCase(1f)]
    public void Interpolate_WritesPoseAtAlpha_BetweenPreviousTimeAndTime(float alpha)
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 20);
        var bodies = new CartoonBodies(world);
        bodies.Add(ball);
        bodies.Add(other);

        bodies.Interpolate(alpha);

        double time = world.PreviousTime + alpha * (world.Time - world.PreviousTime);
        Samples.AssertClose(bodies.GetWorldMatrix(ball).ToNumerics(), world.GetPose(ball, time).Matrix, "ball");
        Samples.AssertClose(bodies.GetWorldMatrix(other).ToNumerics(), world.GetPose(other, time).Matrix, "other");
        Assert.That(bodies.WorldMatrices[1], Is.EqualTo(bodies.GetWorldMatrix(other)));
    }

    [Test]
    public void AddDriven_FeedsTheBodyFromItsHost_BeforeEveryStep_AndANewContactSquashesIt()
    {
        // The game's own physics: a ball falling at 10 m/s that bounces off the floor (object 1) in its third tick.
        var world = new CartoonWorld(new WorldDef());
        BodyId ball = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 1f, 0f), Velocity = new Vector3(0f, -10f, 0f) });
        var bodies = new CartoonBodies(world);
        var stepper = new FixedStepper(world, 1f / 60f);
        stepper.BeforeStep += _ => bodies.DriveHosts(); // what CartoonWorldComponent wires
        int tick = 0;
        var heights = new[] { 0.8f, 0.6f, 0.5f, 0.58f };
        HostContacts contacts = bodies.AddDriven(ball, host =>
        {
            if (tick == 2)
            {
                host.Touch(1, Vector3.Zero, Vector3.UnitY, Vector3.Zero);
            }

            host.Drive(new Vector3(0f, heights[tick], 0f), new Vector3(0f, tick < 2 ? -10f : 5f, 0f), Quaternion.Identity);
            tick++;
        });

        Assert.That(bodies.Contains(ball), Is.True);
        Assert.That(contacts.Body, Is.EqualTo(ball));
        stepper.Advance(1.0 / 60.0);
        Assert.That(world.GetPose(ball).Center, Is.EqualTo(new Vector3(0f, 0.8f, 0f)), "in free flight the drawn centre is the host's");
        Assert.That(world.GetPose(ball).Stretch, Is.EqualTo(1.5f).Within(1e-6f), "s(10 m/s) of the default style");
        stepper.Advance(1.0 / 60.0);
        stepper.Advance(1.0 / 60.0);
        Assert.That(tick, Is.EqualTo(3), "one feed per step");
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Collision));
        bodies.Interpolate(1f);
        Samples.AssertClose(bodies.GetWorldMatrix(ball).ToNumerics(), world.GetPose(ball).Matrix, "the matrix draws the squash");
    }

    [Test]
    public void AddDriven_Rejects_PlainBodiesAndASecondFeed_AndRemoveEndsTheFeed()
    {
        var world = new CartoonWorld(new WorldDef());
        BodyId plain = world.CreateBody(new BodyDef());
        BodyId driven = world.CreateDrivenBody(new DrivenBodyDef());
        var bodies = new CartoonBodies(world);
        int fed = 0;
        Assert.That(Assert.Throws<ArgumentException>(() => bodies.AddDriven(plain, _ => fed++))!.ParamName, Is.EqualTo("body"));
        Assert.That(bodies.Contains(plain), Is.False, "nothing tracked after a rejected call");
        bodies.AddDriven(driven, h => { fed++; h.Drive(Vector3.Zero, Vector3.Zero, Quaternion.Identity); });
        Assert.That(Assert.Throws<ArgumentException>(() => bodies.AddDriven(driven, _ => fed++))!.ParamName, Is.EqualTo("body"));
        bodies.DriveHosts();
        Assert.That(fed, Is.EqualTo(1));
        bodies.Remove(driven);
        bodies.DriveHosts();
        Assert.That(fed, Is.EqualTo(1), "a removed body is no longer fed");
    }

    [Test]
    public void Interpolate_MovesTheMatrix_WhenAlphaGoesFromZeroToOne()
    {
        (CartoonWorld world, BodyId ball, _) = Samples.ThrownBalls(steps: 3);
        var bodies = new CartoonBodies(world);
        bodies.Add(ball);

        bodies.Interpolate(0f);
        XnaVector3 start = bodies.GetWorldMatrix(ball).Translation;
        bodies.Interpolate(1f);
        XnaVector3 end = bodies.GetWorldMatrix(ball).Translation;

        Samples.AssertClose(start.ToNumerics(), world.GetPose(ball, world.PreviousTime).Center, "start");
        Samples.AssertClose(end.ToNumerics(), world.GetPose(ball).Center, "end");
        Assert.That(XnaVector3.Distance(start, end), Is.GreaterThan(0.1f));
    }

    [Test]
    public void Remove_KeepsOtherBodiesMatrices_WhenABodyLeavesTheMiddle()
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 2);
        BodyId third = world.CreateBody(new BodyDef { Position = new Vector3(9f, 9f, 9f) });
        var bodies = new CartoonBodies(world);
        Assert.That(bodies.Add(ball) && bodies.Add(other) && bodies.Add(third), Is.True);
        Assert.That(bodies.Add(other), Is.False);

        Assert.That(bodies.Remove(other), Is.True);
        bodies.Interpolate(1f);

        Assert.That(bodies.Count, Is.EqualTo(2));
        Assert.That(bodies.Contains(other), Is.False);
        Samples.AssertClose(bodies.GetWorldMatrix(third).ToNumerics(), world.GetPose(third).Matrix, "third");
        Samples.AssertClose(bodies.GetWorldMatrix(ball).ToNumerics(), world.GetPose(ball).Matrix, "ball");
        Assert.Throws<KeyNotFoundException>(() => bodies.GetWorldMatrix(other));
    }

    [Test]
    public void Interpolate_KeepsLastMatrix_WhenBodyWasDestroyed()
    {
        (CartoonWorld world, BodyId ball, _) = Samples.ThrownBalls(steps: 2);
        var bodies = new CartoonBodies(world);
        bodies.Add(ball);
        bodies.Interpolate(1f);
        XnaMatrix before = bodies.GetWorldMatrix(ball);

        world.DestroyBody(ball);
        world.Step(1f / 30f);
        bodies.Interpolate(0.5f);

        Assert.That(bodies.GetWorldMatrix(ball), Is.EqualTo(before));
    }

    [Test]
    public void Advance_TakesWholeStepsAndKeepsTheFraction_WhenFedFrameTimes()
    {
        var world = new CartoonWorld();
        var stepper = new FixedStepper(world, 0.01f);
        int stepped = 0;
        stepper.Stepped += _ => stepped++;

        Assert.That(stepper.Advance(0.025), Is.EqualTo(2));
        Assert.That(stepped, Is.EqualTo(2));
        Assert.That(world.StepCount, Is.EqualTo(2));
        Assert.That(stepper.Alpha, Is.EqualTo(0.5f).Within(1e-4f));
        Assert.That(stepper.Advance(0.004), Is.Zero);
        Assert.That(stepper.Alpha, Is.EqualTo(0.9f).Within(1e-4f));
        Assert.That(stepper.Advance(0.002), Is.EqualTo(1));
        Assert.That(stepper.Alpha, Is.EqualTo(0.1f).Within(1e-4f));
        Assert.That(stepper.RenderTime(), Is.EqualTo(world.PreviousTime + 0.1 * (world.Time - world.PreviousTime)).Within(1e-6));
    }

    [Test]
    public void Advance_DropsTimeBeyondTheCap_WhenTheFrameHitches()
    {
        var world = new CartoonWorld();
        var stepper = new FixedStepper(world, 0.01f, maxStepsPerAdvance: 4);

        Assert.That(stepper.Advance(1.0051), Is.EqualTo(4));
        Assert.That(stepper.Accumulated, Is.LessThan(0.01));
        Assert.That(stepper.Advance(0.0), Is.Zero);
    }

    [TestCase(-0.1)]
    [TestCase(double.NaN)]
    [TestCase(double.PositiveInfinity)]
    public void Advance_Throws_WhenElapsedIsInvalid(double elapsed)
    {
        var stepper = new FixedStepper(new CartoonWorld());
        Assert.Throws<ArgumentOutOfRangeException>(() => stepper.Advance(elapsed));
    }

    [Test]
    public void Advance_TakesOneStepPerFrame_WhenFrameIsAHairShorterThanTheStep()
    {
        var world = new CartoonWorld();
        var stepper = new FixedStepper(world, 1f / 60f);
        for (int frame = 0; frame < 200; frame++)
        {
            Assert.That(stepper.Advance(0.0166666), Is.EqualTo(1), $"frame {frame}");
        }

        Assert.That(stepper.Alpha, Is.LessThan(0.01f));
    }
}
