using System;
using System.Numerics;
using CartoonSim.Tests.Reliability;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

/// <summary>
/// <see cref="CartoonWorld.GetPose(BodyId, double)"/> inside the last step poses a free flight whose axis is held off
/// its velocity (a start turn cut beside a collider) as the step does: held, not turned onto its path. It turned it
/// onto the path, so a body freed mid-step with its axis held was drawn swung about 90 degrees from the pose the step
/// ends with, and jumped back at the step's end.
/// </summary>
public class HeldAxisPoseTests
{
    [Test]
    public void GetPose_KeepsTheHeldAxisTheStepEndsWith_WhenTheHeldFlightStartsInsideTheStep()
    {
        // The diamond of SteepEdgeRunOffTests slides off the ledge's top face at its apex, 0.1509 s in (240 Hz): its
        // upright start turn is cut by the face, and it keeps the ordinary start turn onto its velocity along the face,
        // held. That axis is along the face, 1.6258 degrees up from x: atan2(0.028371, 0.99960) = 0.0283748 rad, so the
        // orientation is (0, 0, sin 0.0141874, cos 0.0141874) = (0, 0, 0.0141869, 0.9998994).
        (Scene scene, BodyId body) = SteepEdgeRunOffTests.Build(1.6f);
        CartoonWorld world = scene.World;
        double freed = double.NaN;
        for (int k = 0; k < 240 && double.IsNaN(freed); k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body && e.Kind == CartoonEventKind.SlideEnded)
                {
                    freed = e.Time;
                }
            }
        }

        Assert.That(freed, Is.GreaterThan(world.PreviousTime).And.LessThan(world.Time), "freed inside the step");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(world.HoldsAxis(body), Is.True, "its axis held");
        Quaternion end = world.GetPose(body).Orientation;
        Assert.That(end.Z, Is.EqualTo(0.0141869f).Within(1e-6f), "held along the face");
        Assert.That(end.W, Is.EqualTo(0.9998994f).Within(1e-6f), "held along the face");
        for (int j = 0; j <= 8; j++)
        {
            double t = freed + ((world.Time - freed) * j / 8.0);
            // Held, the axis does not move: the same orientation, bit for bit (before: 89.7 degrees about z mid-step,
            // (0, 0, 0.7054, 0.7088), turned upright onto the steep path).
            Assert.That(world.GetPose(body, t).Orientation, Is.EqualTo(end), $"at {t:F6} s ({j}/8 of the flight in the step)");
        }
    }
}
