using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The take-off lift (docs/model.md, "take-off lift"): held off the plane it left until the centre starts back or is one
/// reach plus <see cref="CartoonWorld.LiftEndMargin"/> from it, measured from the plane.
/// </summary>
public class TakeOffLiftTests
{
    private const float Dt = 1f / 60f;

    // A Figure 1 ball of radius 0.5: reach 0.5 x s_max 2 = 1 m, so the lift ends 1 m + 4e-5 m + 1 mm from the plane.
    private const double ClearHeight = 1.0 + (4.0 * 1e-5) + 1e-3;

    [TestCase("wall across gravity")]
    [TestCase("floor, a bounce higher than a reach")]
    public void Lift_EndsOneReachFromThePlane_WhenTheBallLeaves(string surface)
    {
        // The wall x = 0 with gravity along it (the centre leaves at a constant normal speed: every step predicts the
        // lift's end anew), or the floor y = 0 with a bounce from 5 m (take-off at ~4.7 m/s, a rise of ~1.1 m > 0.5 m).
        bool wall = surface.StartsWith("wall", StringComparison.Ordinal);
        var scene = new Scene();
        scene.Add(wall ? ColliderDef.HalfSpace(Vector3.UnitX, Vector3.Zero) : ColliderDef.Floor());
        BodyId ball = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.5f),
            Position = wall ? new Vector3(3f, 100f, 0f) : new Vector3(0f, 5f, 0f),
            Velocity = wall ? new Vector3(-4f, 0f, 0f) : Vector3.Zero,
            Style = CartoonStyle.Figure1,
        });
        Vector3 n = wall ? Vector3.UnitX : Vector3.UnitY;
        bool tookOff = false;
        int liftedSteps = 0;
        double lastLiftedHeight = double.NaN;
        for (int k = 0; k < 240; k++)
        {
            scene.World.Step(Dt);
            foreach (CartoonEvent e in scene.World.Events)
            {
                tookOff |= e.Kind == CartoonEventKind.TakeOff;
            }

            if (!tookOff || scene.World.GetMode(ball) != BodyMode.FreeSpace)
            {
                continue;
            }

            double height = Vector3.Dot(scene.World.GetPose(ball).Center, n);
            if (scene.World.IsLifted(ball))
            {
                liftedSteps++;
                lastLiftedHeight = height;
                continue;
            }

            // The first step end without the lift: it ended in this step, one reach (and the margin) from the plane...
            TestContext.Out.WriteLine($"{surface}: lifted at {liftedSteps} step ends, the last at {lastLiftedHeight:F4} m; unlifted at {height:F4} m");
            Assert.That(liftedSteps, Is.GreaterThan(0), "the ball is lifted after its take-off");
            Assert.That(lastLiftedHeight, Is.LessThan(ClearHeight), "still lifted beyond one reach");
            Assert.That(height, Is.GreaterThanOrEqualTo(ClearHeight), "the lift ended before one reach");
            // ...and the step's end clearance hands it to the free pass at once (the plane is a reach and 4 tolerances away).
            Assert.That(scene.World.CountClear(scene.World.Time + Dt), Is.EqualTo(1), "handed to the free pass");
            return;
        }

        Assert.Fail($"{surface}: the lift never ended (took off: {tookOff}, lifted at {liftedSteps} step ends, the last at {lastLiftedHeight:F4} m)");
    }

    [TestCaseSource(typeof(TakeOffTests), nameof(TakeOffTests.Bodies))]
    public void TurningBody_NeverDipsIntoWall_WhenItTakesOffAcrossGravity(string name, ShapeDef shape, string style)
    {
        // Thrown obliquely at a wall with gravity along it: after take-off the body falls faster and faster, so its stretch
        // grows and its axis turns toward the wall's plane while the lift holds it; watched every millisecond.
        var scene = new Scene();
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, Vector3.Zero));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = shape,
            Position = new Vector3(1.5f, 50f, 0f),
            Velocity = new Vector3(-3f, 2f, 1f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(0.3f, 0.2f, 1f)), 0.9f),
            Style = style switch { "Soft" => CartoonStyle.Soft, "Stiff" => CartoonStyle.Stiff, _ => CartoonStyle.Figure1 },
        });
        double minGap = double.PositiveInfinity;
        int takeOffs = 0, liftedAfter = 0;
        for (int k = 0; k < 1500; k++)
        {
            scene.World.Step(1e-3f);
            takeOffs += scene.Count(body, CartoonEventKind.TakeOff);
            liftedAfter += takeOffs > 0 && scene.World.IsLifted(body) ? 1 : 0;
            minGap = Math.Min(minGap, scene.MinGap(body));
        }

        TestContext.Out.WriteLine($"{name} {style}: take-offs {takeOffs}, lifted at {liftedAfter} ms after, min gap {minGap:E3} m");
        Assert.That(takeOffs, Is.GreaterThan(0));
        Assert.That(liftedAfter, Is.GreaterThan(0));
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "dig into the wall");
    }
}
