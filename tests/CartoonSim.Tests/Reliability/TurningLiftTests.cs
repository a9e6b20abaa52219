using System;
using System.Numerics;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The take-off lift off a kinematic collider that turns too slowly to move its plane: refused for any turn at all, a
/// cylinder hanging under a kinematic box (soak world <c>eh_eM9yXrZD2</c>: rising at 5e-5 m/s, turning at 5.8e-39 rad/s)
/// left it at the bounce floor and was met again by its growing stretch the instant it left, every 0.58 ms: it never
/// fell, and spent its event budget every other step (lagging after the run).
/// </summary>
public class TurningLiftTests
{
    private const float G = HangingCylinder.G;

    // The soak world's turn, a slow one, and one whose plane, carried unturned, would be 1e-6 m off within a 1/30 s step
    // (after 1e-6 / (1e-5 x (1.085 + 4 x 0.528 x 2)) = 18.8 ms: the box's bounding radius with its half depth of 1 m, the
    // body's reach at s_max 2); the lift's plane turns with the box.
    [TestCase(5.781479e-39f, 2)]
    [TestCase(1e-6f, 2)]
    [TestCase(1e-5f, 1)]
    public void HangingCylinder_FallsFreely_WhenItsCeilingTurnsTooSlowlyToMoveItsPlane(float turn, int per30) => FallsFreely(turn, per30, 1e-3, 1e-3f);

    // Turns whose plane, carried unturned, left 1e-6 m within 1/60 s (from 1.9e-5 rad/s here: 1e-6 / (1/60 x 3.15 m)),
    // where the lift was refused: the body left, was met again by its growing stretch and hung under the box for the
    // whole half second, at y = -0.478 (38 events at 2e-5 rad/s, 26 at 1e-4). The lift's plane now turns with the box.
    // The take-off turns onto its velocity in the world (FastTurningCeilingTests): the one collision lasts 0.28 ms at
    // every rate, as under a still box (it lasted 2.0 and 9.8 ms here while the axis turned onto the underside's sweep).
    [TestCase(2e-5f, 2, 1e-3, 1e-3f)]
    [TestCase(1e-4f, 2, 1e-3, 1e-3f)]
    public void HangingCylinder_FallsFreely_WhenItsCeilingTurnsFasterThanItsUnturnedPlaneFollows(float turn, int per30, double leavesBy, float fromWithin) =>
        FallsFreely(turn, per30, leavesBy, fromWithin);

    private static void FallsFreely(float turn, int per30, double leavesBy, float fromWithin)
    {
        // Planar: a kinematic box (half extents 0.41 x 0.10 m) at the origin rising at 1e-4 m/s and turning at `turn`
        // rad/s; a cylinder (r 0.368, half length 0.378, stretch rate 0.1) created at rest across its centre is pushed out
        // of its underside at its first step (its top 0.1 m below the centre), touching it. Gravity pulls it off: its stretch grows with its
        // speed (its top rises at 0.378 x 0.1 x 9.81 = 0.37 m/s at first) while it falls, so only the lift keeps it off
        // the box. Once it has taken off (at t0, centre y0, speed v0 down) it falls freely: after 0.5 s (steps of 1/60 or 1/30 s) the
        // centre is at y0 - v0 (T - t0) - g (T - t0)^2 / 2, about 1.23 m lower. The lift, along the ceiling's normal,
        // ends one reach (1.06 m) below the box, with nothing left to hold (no point of the body near the plane), so the
        // path is the ballistic one exactly. Before, it hung at y = -0.478 for the whole second.
        CartoonWorld world = HangingCylinder.Under(0.41f, turn, out BodyId body);
        (double t0, Vector3 at, float v0, int events, int lagging) = HangingCylinder.Run(world, body, 1f / (30f * per30), 15 * per30);
        float y0 = at.Y;
        double u = world.Time - t0;
        double expected = y0 - (v0 * u) - (0.5 * G * u * u);
        TestContext.Out.WriteLine($"took off at {t0:F6} s from y = {y0:F6} at {v0:E3} m/s; y = {world.GetPose(body).Center.Y:F6} at {world.Time:F4} s (ballistic {expected:F6}); {events} events, lagging after {lagging} steps");
        Assert.That(t0, Is.LessThan(leavesBy), "it leaves the box");
        Assert.That(y0, Is.EqualTo(-0.1f - 0.378f).Within(fromWithin), "from under the box");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(world.GetPose(body).Center.Y, Is.EqualTo(expected).Within(1e-4), "falls freely from where it left");
        Assert.That(events, Is.EqualTo(3), "impact, maximum squash, take-off: nothing more");
        Assert.That(lagging, Is.EqualTo(0), "steps that ended with the body behind world time");
    }
}
