using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9, item 12: every guarantee holds within ±100 km of the origin. The published pose is float: at 10 km a float
/// step is 1/1024 m, at 100 km 1/128 m (7.8 mm). In contact modes the core rounds the published centre away from the
/// surface, so the contact bound stays 1e-4 m; in free flight the rounding is to nearest, so a free pose may appear up to
/// half a float step deeper than it is: that much (and nothing more) is allowed there.
/// </summary>
public class FarCoordinateTests
{
    private static double HalfFloatStep(float coordinate) => 0.5 * (MathF.BitIncrement(MathF.Abs(coordinate)) - MathF.Abs(coordinate));

    private static (double MinGap, BodyMode Mode, float RestHeight, int Impacts) DropOnBox(Vector3 origin, Vector3 halfExtents, float seconds)
    {
        // Figure 1: a 0.5 m ball dropped from 10 m onto a box floor whose top face is at origin.Y.
        var scene = new Scene();
        scene.Add(ColliderDef.Box(origin - new Vector3(0f, halfExtents.Y, 0f), halfExtents));
        BodyId ball = scene.Body(new BodyDef { Position = origin + new Vector3(0f, 10.5f, 0f), Style = CartoonStyle.Figure1 });
        double minGap = double.PositiveInfinity;
        int impacts = 0;
        for (int k = 0; k < (int)(seconds * 60f); k++)
        {
            scene.World.Step(1f / 60f);
            impacts += scene.Count(ball, CartoonEventKind.Impact);
            double gap = scene.Gap(ball, 0);
            BodyPose pose = scene.World.GetPose(ball);
            double allowed = pose.Mode == BodyMode.FreeSpace ? HalfFloatStep(pose.Center.Y) : 0.0;
            minGap = Math.Min(minGap, gap + allowed);
        }

        BodyPose end = scene.World.GetPose(ball);
        return (minGap, end.Mode, end.Center.Y - origin.Y, impacts);
    }

    [TestCase(0f, 10_000f, 0f)]
    [TestCase(0f, 100_000f, 0f)]
    [TestCase(100_000f, 0f, -100_000f)]
    [TestCase(70_000f, 70_000f, 0f)]
    public void Figure1Drop_OnBoxFloor_NeverPenetrates_FarFromOrigin(float x, float y, float z)
    {
        (double minGap, BodyMode mode, float restHeight, int impacts) = DropOnBox(new Vector3(x, y, z), new Vector3(8f, 0.5f, 8f), 20f);
        TestContext.Out.WriteLine($"at ({x}, {y}, {z}): {impacts} impacts, min gap {minGap:E3} m, final mode {mode}, centre {restHeight} m above the floor");
        Assert.That(impacts, Is.GreaterThan(0));
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(mode, Is.EqualTo(BodyMode.Rest));
        // At rest the centre is 0.5 m above the floor, rounded up by at most one float step.
        Assert.That(restHeight, Is.InRange(0.5f - 1e-4f, 0.5f + 2f * (float)HalfFloatStep(y) + 1e-4f));
    }

    [TestCase(0f)]
    [TestCase(2500f)]
    public void Figure1Drop_OnSixKilometreWideBox_NeverPenetrates(float x)
    {
        (double minGap, BodyMode mode, float restHeight, int impacts) = DropOnBox(new Vector3(x, 0f, -x), new Vector3(3000f, 0.5f, 3000f), 20f);
        TestContext.Out.WriteLine($"6 km box, ball at x {x}: {impacts} impacts, min gap {minGap:E3} m, final mode {mode}, centre {restHeight} m above the floor");
        Assert.That(impacts, Is.GreaterThan(0));
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(mode, Is.EqualTo(BodyMode.Rest));
        Assert.That(restHeight, Is.InRange(0.5f - 1e-4f, 0.5f + 1e-3f));
    }
}
