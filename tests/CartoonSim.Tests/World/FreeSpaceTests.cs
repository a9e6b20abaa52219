using System;
using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class FreeSpaceTests
{
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    private static (CartoonWorld World, BodyId Body) Throw(Vector3 position, Vector3 velocity)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        BodyId body = world.CreateBody(new BodyDef { Position = position, Velocity = velocity });
        return (world, body);
    }

    [Test]
    public void Step_MatchesClosedForm_After600StepsOf60Hz()
    {
        Vector3 c0 = new(1f, 2f, -3f);
        Vector3 v0 = new(4f, 12f, -2f);
        var (world, body) = Throw(c0, v0);
        for (int k = 0; k < 600; k++)
        {
            world.Step(1f / 60f);
        }

        // t = 10 s: c = c0 + v0 t + g t^2 / 2 = (41, -368.5, -23); v = v0 + g t = (4, -86.1, -2).
        // (600 float steps of 1/60 sum to 10 s within 1e-6 s: dt is a float, the world clock a double.)
        BodyMotion motion = world.GetMotion(body);
        Assert.That(world.Time, Is.EqualTo(10.0).Within(1e-6));
        Assert.That(motion.Center.X, Is.EqualTo(41f).Within(41f * 1e-6f));
        Assert.That(motion.Center.Y, Is.EqualTo(-368.5f).Within(368.5f * 1e-6f));
        Assert.That(motion.Center.Z, Is.EqualTo(-23f).Within(23f * 1e-6f));
        Assert.That(motion.Velocity.Y, Is.EqualTo(-86.1f).Within(86.1f * 1e-6f));
    }

    [Test]
    public void Step_GivesSamePosition_At30And60And144Hz()
    {
        Vector3 c0 = new(0f, 5f, 0f);
        Vector3 v0 = new(3f, 7f, 1f);
        Vector3[] results = new Vector3[3];
        int[] rates = { 30, 60, 144 };
        for (int r = 0; r < rates.Length; r++)
        {
            var (world, body) = Throw(c0, v0);
            for (int k = 0; k < rates[r] * 3; k++)
            {
                world.Step(1f / rates[r]);
            }

            results[r] = world.GetMotion(body).Center;
        }

        Assert.That(Vector3.Distance(results[0], results[1]), Is.LessThan(1e-4f));
        Assert.That(Vector3.Distance(results[1], results[2]), Is.LessThan(1e-4f));
    }

    [Test]
    public void Step_SetsStretchFromSpeed_EveryFrame()
    {
        var (world, body) = Throw(Vector3.Zero, new Vector3(0f, 0f, 10f));
        world.Step(1f);
        // After 1 s: v = (0, -9.81, 10), |v| = 14.0086; s = (0.1 |v| 2 + 1) / (0.1 |v| + 1).
        float speed = new Vector3(0f, -9.81f, 10f).Length();
        float expected = (0.1f * speed * 2f + 1f) / (0.1f * speed + 1f);
        Assert.That(world.GetPose(body).Stretch, Is.EqualTo(expected).Within(1e-5f));
    }

    [Test]
    public void Step_DoesNotTurnBodyOver_AtApexOfVerticalThrow()
    {
        var (world, body) = Throw(Vector3.Zero, new Vector3(0f, 9.81f, 0f));
        Vector3 axisUp = world.GetPose(body).PrincipalAxis;
        float maxTurn = 0f;
        Vector3 previous = axisUp;
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
            Vector3 axis = world.GetPose(body).PrincipalAxis;
            maxTurn = MathF.Max(maxTurn, MathF.Acos(Math.Clamp(Vector3.Dot(axis, previous), -1f, 1f)));
            previous = axis;
        }

        // Passed the apex at t = 1 s and came back down: the axis never left the vertical.
        Assert.That(world.GetMotion(body).Velocity.Y, Is.LessThan(-9f));
        Assert.That(MathF.Abs(previous.Y), Is.EqualTo(1f).Within(1e-5f));
        Assert.That(maxTurn, Is.LessThan(1e-3f));
        Assert.That(world.GetDeformation(body).ForwardSign, Is.EqualTo(-1f));
    }

    [Test]
    public void Step_AlignsPrincipalAxisWithTravel_OnAParabola()
    {
        var (world, body) = Throw(Vector3.Zero, new Vector3(5f, 5f, 0f));
        for (int k = 0; k < 45; k++)
        {
            world.Step(1f / 60f);
            BodyMotion m = world.GetMotion(body);
            BodyDeformation d = world.GetDeformation(body);
            Vector3 travel = Vector3.Normalize(m.Velocity);
            Assert.That(Vector3.Dot(d.PrincipalAxis * d.ForwardSign, travel), Is.EqualTo(1f).Within(1e-5f));
        }
    }

    [Test]
    public void GetPose_Matrix_MapsPrincipalAxisToStretchedWorldDirection()
    {
        var (world, body) = Throw(new Vector3(1f, 2f, 3f), new Vector3(0f, 0f, 20f));
        BodyPose pose = world.GetPose(body);
        Matrix4x4 m = pose.Matrix;
        Vector3 tip = Vector3.Transform(Vector3.UnitX, m);
        // Local x is the principal axis, along +Z here, scaled by s and moved to the centre.
        Assert.That(Vector3.Distance(tip, pose.Center + pose.PrincipalAxis * pose.Stretch), Is.LessThan(1e-5f));
        Assert.That(MathF.Abs(pose.PrincipalAxis.Z), Is.EqualTo(1f).Within(1e-5f));
        Assert.That(m.GetDeterminant(), Is.EqualTo(1f).Within(1e-5f));
    }

    [Test]
    public void GetPose_AtTime_EqualsClosedForm_InsideLastStep()
    {
        var (world, body) = Throw(Vector3.Zero, new Vector3(2f, 10f, 0f));
        world.Step(0.5f);
        BodyPose mid = world.GetPose(body, 0.25);
        // c(0.25) = (0.5, 2.5 - 0.3065625, 0) = (0.5, 2.1934375, 0).
        Assert.That(mid.Center.X, Is.EqualTo(0.5f).Within(1e-6f));
        Assert.That(mid.Center.Y, Is.EqualTo(2.1934375f).Within(1e-5f));
        Assert.Throws<ArgumentOutOfRangeException>(() => world.GetPose(body, 0.75));
    }

    [Test]
    public void TimeAt_InterpolatesInsideLastStep_AndClampsAlpha()
    {
        var (world, _) = Throw(Vector3.Zero, Vector3.UnitX);
        world.Step(1f);
        world.Step(0.5f);
        Assert.That(world.TimeAt(0f), Is.EqualTo(1.0));
        Assert.That(world.TimeAt(0.5f), Is.EqualTo(1.25).Within(1e-9));
        Assert.That(world.TimeAt(1f), Is.EqualTo(1.5));
        Assert.That(world.TimeAt(3f), Is.EqualTo(1.5));
        Assert.That(world.TimeAt(-1f), Is.EqualTo(1.0));
    }

    [Test]
    public void Planar_PreservesArea_AndStaysInPlane()
    {
        var world = new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar });
        BodyId body = world.CreateBody(new BodyDef { Velocity = new Vector3(6f, 8f, 0f) });
        for (int k = 0; k < 90; k++)
        {
            world.Step(1f / 60f);
            BodyPose pose = world.GetPose(body);
            Vector3 scale = pose.Scale;
            Assert.That(scale.X * scale.Y, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(Vector3.Transform(Vector3.UnitZ, pose.Orientation).Z, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(pose.Center.Z, Is.EqualTo(0f));
        }
    }
}
