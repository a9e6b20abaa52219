using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A pending contact is kept as the plane its box or hull presented when it was queued. A plane the body was queued
/// with while inside the collider (the way out of a ramp's thin tip, straight down through the floor) stands for the
/// collider only while the body is in it: once the body has left the collider, the plane no longer holds it.
/// </summary>
public class StalePendingPlaneTests
{
    // Soak world 6YyS-mmpRkG2, cut down to its one failing body (planar, a closed 3.3 m box with two floor ramps): a thin
    // hull body (0.66 m long, s_min 0.91) slides off the big ramp onto the floor and stretches, 0.96 m long, between the
    // right wall and the ramp's tip (0.82 m of room): squeezed, its left end 3 cm inside the tip. At 1.434 s it slides
    // into the right wall; that collision queues the floor and the ramp, the ramp with the plane of the way out of its
    // tip, n = (0.066, -0.998), down through the floor. Squashing against the wall the body moved right, off the ramp
    // (9 cm clear of it at 1.46 s), but the plane still held it down, and facing the floor's plane it shared the overlap
    // with it: the body lay 2.7 cm inside the floor for 0.06 s. The plane is now measured against the ramp itself
    // where it is not one of the ramp's faces: clear of the ramp, it does not hold.
    [Test]
    public void BodyQueuedInsideARampsTip_StaysOutOfTheFloor_OnceItHasLeftTheRamp()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        const float Half = 1.645828f;
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-Half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(Half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -Half, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, Half, 0f)));
        // Two floor ramps, upright on the left, sloping down to the right (the small one inside the big one).
        scene.Add(ColliderDef.ConvexHull(
            [new(-0.822914f, 0f, -1f), new(0.822914f, 0f, -1f), new(-0.822914f, 0f, 1f), new(0.822914f, 0f, 1f), new(-0.822914f, 0.94306415f, -1f), new(-0.822914f, 0.94306415f, 1f)],
            new Vector3(0f, -Half, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(
            [new(-0.52901614f, 0f, -1f), new(0.52901614f, 0f, -1f), new(-0.52901614f, 0f, 1f), new(0.52901614f, 0f, 1f), new(-0.52901614f, 0.15870485f, -1f), new(-0.52901614f, 0.15870485f, 1f)],
            new Vector3(7.537563E-20f, -Half, 0f), Quaternion.Identity));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull([new(-0.3285124f, 0f, 0f), new(0f, 0f, 0.042983755f), new(0f, 0.04761905f, 0f), new(0.3285124f, 0f, 0f), new(0f, 0f, -0.042983755f), new(0f, -0.04761905f, 0f), new(-0.02893113f, -0.023239233f, -0.019150294f)]),
            Position = new Vector3(0.071147315f, -0.034193102f, 0f),
            Velocity = new Vector3(1.2796351E-22f, -4.029327E-22f, 0f),
            Style = new CartoonStyle(9.58E-28f, 2f, 0.9117647f, 0.60765946f, 6.821429f, 3.449E-32f).WithFriction(0.13786006f),
        });

        // The soak's steps: 1/60 s with one hitch of 0.409 s (step 18), to 1.62 s.
        double worst = double.PositiveInfinity, at = 0.0;
        for (int k = 0; k < 73; k++)
        {
            scene.World.Step(k == 18 ? 0.40860215f : 1f / 60f);
            double floor = scene.Gap(body, 2);
            // (Squeezed between the right wall and the ramp's tip, before 1.44 s, it may press into either: not counted.)
            if (scene.World.Time > 1.45 && floor < worst)
            {
                worst = floor;
                at = scene.World.Time;
            }
        }

        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"deepest in the floor at t = {at:F4} s");
    }
}
