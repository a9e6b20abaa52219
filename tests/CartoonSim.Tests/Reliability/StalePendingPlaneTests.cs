using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A pending contact is kept as the plane its box or hull presented when it was queued. A plane the body was queued
/// with while inside the collider (the way out of a ramp's thin tip, straight down through the floor) stands for the
/// collider only while the body is in it: once the body has left the collider, the plane no longer holds it. Nor does a
/// corner's plane measure how deep the body is in the collider: a body the squash carries a little way into the corner
/// is pushed out of the corner itself, not out of the corner's plane.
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

    // Soak world 6tGnv_bFba92, cut down to its one failing body (planar, a closed 4 m box of box walls with two hull
    // diamonds in the middle): a ball (r = 0.362 m, s_min 0.159, restitution 0.66) flying right and up at 2.6 m/s hits the lower
    // diamond's lower-left face (n = (-0.821, -0.571)) at t = 1.124 s and squashes against it, 3.8 m wide along the face
    // at s = 0.189. At 1.146 s it touches the upper diamond's left corner, which stands 2.8 cm out of the face's plane,
    // queued with the corner's plane n = (-0.506, -0.863); at 1.164 s the floor. By 1.200 s the corner's plane read
    // 0.567 m deep, where the body was 2.4 cm into the diamond (its way out (-0.813, -0.582), 24 degrees off the plane's
    // normal, through no face): with the floor's plane (0.275 m deep) the push was squeezed, and the squeezed pushes,
    // served in queue order, left the body 0.249 m in the floor. A plane that is none of its collider's faces is now
    // replaced by the collider's own way out where that is clearly shorter and on the plane's side: the body leaves the
    // diamond's face by 2.8 cm, clear of the corner and the floor.
    [Test]
    public void BallSquashedPastADiamondsCorner_StaysOutOfTheFloor_WhenTheCornersPlaneOverstatesItsDepth()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // The room's walls, floor and ceiling: boxes 0.158 m thick whose inner faces are 2 m from the centre.
        scene.Add(ColliderDef.Box(new Vector3(-2.078782f, 0f, 0f), new Vector3(0.07878214f, 2.1575642f, 1f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(2.078782f, 0f, 0f), new Vector3(0.07878214f, 2.1575642f, 1f), Quaternion.Identity));
        int floor = scene.Colliders.Count;
        scene.Add(ColliderDef.Box(new Vector3(0f, -2.078782f, 0f), new Vector3(2.1575642f, 0.07878214f, 1f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 2.078782f, 0f), new Vector3(2.1575642f, 0.07878214f, 1f), Quaternion.Identity));
        // The upper diamond, turned 40.4 degrees (its left corner at (-0.358, -0.304)), and the lower one, upright.
        scene.Add(ColliderDef.ConvexHull(
            [new(0.46997282f, 0f, 0f), new(-0.46997282f, 0f, 0f), new(0f, 0.23333333f, 0f), new(0f, -0.23333333f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.23498641f, 0.11666667f, 0.5f)],
            Vector3.Zero, new Quaternion(0f, 0f, 0.34503186f, 0.938591f)));
        scene.Add(ColliderDef.ConvexHull(
            [new(0.2856137f, 0f, 0f), new(-0.2856137f, 0f, 0f), new(0f, 0.41025645f, 0f), new(0f, -0.41025645f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.14280684f, 0.20512822f, 0.5f)],
            new Vector3(0f, -0.35897437f, 0f), Quaternion.Identity));
        // The ball as it flew in the soak at t = 1.0833 s, 0.04 s before the impact.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.36206895f),
            Position = new Vector3(-0.46967923f, -0.8928884f, 0f),
            Velocity = new Vector3(2.5073993f, 0.6405206f, 0f),
            Orientation = new Quaternion(0f, 0f, -0.9921912f, 0.124726065f),
            Style = new CartoonStyle(0.6625011f, 1.0369344f, 0.1590909f, 9.284E-33f, 10.291667f, 4.08E-32f).WithFriction(1.1929824f),
        });

        // 0.25 s at 60 Hz: the whole collision (it ends at 1.299 s).
        double worst = double.PositiveInfinity, at = 0.0;
        int worstCollider = -1;
        bool queuedFloor = false;
        for (int k = 0; k < 15; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                queuedFloor |= e.Kind == CartoonEventKind.ContactQueued && e.Collider == scene.Colliders[floor].Id;
            }

            double gap = scene.MinGap(body, out int which);
            if (gap < worst)
            {
                (worst, at, worstCollider) = (gap, scene.World.Time, which);
            }
        }

        Assert.That(queuedFloor, Is.True, "the squash reaches the floor, queued while the ball squashes on the diamond");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"deepest {worst:F4} m in collider {worstCollider} at t = {at:F4} s (from t = 0 here: the soak's 1.0833 s)");
    }
}
