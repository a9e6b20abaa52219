using System;
using System.Numerics;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body at rest under a kinematic box turning fast: its take-off measured v_out relative to the box's underside, which
/// sweeps by at the contact, so the axis was turned onto that sweep (45 degrees at 0.01 rad/s, 90 at 1 rad/s) about the
/// contact point at the floor speed, and the one collision held it under the box, gravity off, for 0.77 s and 1.53 s;
/// and it left at the box's velocity at its centre, not at the contact, flung sideways.
/// </summary>
public class FastTurningCeilingTests
{
    private const float G = HangingCylinder.G;

    [TestCase(0.01f, 60)]
    [TestCase(1f, 60)]
    [TestCase(1f, 30)]
    public void HangingCylinder_FallsAtOnce_WhenItsCeilingTurnsFast(float turn, int perSecond)
    {
        // Planar: a kinematic box (half extents 2 x 0.1 m) at the origin rising at 1e-4 m/s and turning at `turn` rad/s
        // about z; a cylinder (r 0.368, half length 0.378, k_st 0.1, k_sq 1, r 0.5) created at rest across its centre is
        // pushed out of its underside, its top on p = (0, -0.1), touching it. The underside moves at p at (0.1 w, 1e-4), so
        // v_in = -(0.1 w, 1e-4): it does not close (the squash has no depth, t_mid = 0) and leaves at the 1 mm/s bounce floor
        // along the normal, v_out = (-0.1 w, -1e-3) relative, (0, -9e-4) in the world adding the underside's velocity at p:
        // straight down, as under a still box, and the axis (along the normal) does not turn. The stretch half lasts
        // t_out = pi l (s_out - 1) / (2 k_sq v_vis) with l = 0.756, s_out = 1 + 0.1 x 9e-4 and v_vis = sqrt(2 g 0.00756)
        // = 0.3851 m/s (the floor of the timing speed, h_vis 1 % of l): 2.776e-4 s, its top held on p, its centre carried
        // with the box (turned w t_out about the box's centre at an arm of 0.478 m: x = 0.478 w t_out, 1.3e-4 m at 1 rad/s)
        // and lowered by its stretch, y0 = -0.1 - 0.378 s_out = -0.478034. From there it falls freely, straight down:
        // after 0.5 s the centre is at y0 - v0 u - g u^2 / 2 (u = 0.5 - t_out), -1.703373. Before, it took off after
        // 0.77 s at 0.01 rad/s (x = -0.26, at 6.4 mm/s), and not within 1.5 s at 1 rad/s.
        CartoonWorld world = HangingCylinder.Under(2f, turn, out BodyId body);
        (double t0, Vector3 at, float v0, int events, _) = HangingCylinder.Run(world, body, 1f / perSecond, perSecond / 2);

        double tOut = Math.PI * 0.756 * (0.1 * 9e-4) / (2.0 * Math.Sqrt(2.0 * G * 0.00756));
        double u = world.Time - tOut;
        double y0 = -0.1 - (0.378 * (1.0 + (0.1 * 9e-4)));
        double x0 = 0.478 * turn * tOut;
        double expected = y0 - (9e-4 * u) - (0.5 * G * u * u);
        BodyPose pose = world.GetPose(body);
        TestContext.Out.WriteLine($"took off at {t0:E4} s from {at} at {v0:E4} m/s; centre {pose.Center} at {world.Time:F4} s (ballistic y {expected:F6}); {events} events");
        Assert.That(t0, Is.EqualTo(tOut).Within(2e-6), "takes off at the end of its stretch half, the axis not turned");
        Assert.That(v0, Is.EqualTo(9e-4f).Within(1e-6f), "straight down at the floor less the box's rise: the underside's velocity at p");
        Assert.That(at.Y, Is.EqualTo(y0).Within(1e-6), "from under the box");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(pose.Center.X, Is.EqualTo(x0).Within(1e-6), "not flung sideways: where the collision carried it");
        Assert.That(pose.Center.Y, Is.EqualTo(expected).Within(1e-4), "falls freely from the box at once");
        Assert.That(events, Is.EqualTo(3), "impact, maximum squash, take-off: nothing more");
    }
}
