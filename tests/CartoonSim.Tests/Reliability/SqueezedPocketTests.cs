using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (soak world <c>2_w47PcjFP61</c>): a planar sphere (r = 0.369 m, <c>s_min</c> 0.061) dropped onto a floor
/// wedge's slope, n = (−0.83, 0.55), squashes to s = 0.07: 13.6 times as wide, 10 m across in a 6 m room. Its collision
/// pose lies in the left wall and the floor, and it queues the left wall, a box's side, the floor and a diamond hull
/// (whose plane the pose is 0.71 m clear of). Squeezed, the pending planes were served one after the other, each
/// by whatever overlap it had after the pushes before it: pushed up out of the floor, the body entered the diamond's
/// plane by metres, and the push back out of it carried the centre down-left to (−5.68, −3.12), 2.7 m outside the room
/// and 5.34 m through the left wall, at t = 0.633 s. Each squeezed plane now takes back at most the overlap the pose
/// itself has with it (docs/model.md, "Pending contacts").
/// </summary>
public class SqueezedPocketTests
{
    [Test]
    public void SphereSquashedWiderThanTheRoom_KeepsItsCentreInTheRoom_WhenThePushesOutOfTheWallAndFloorEnterAnotherPlane()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-3f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(3f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -3f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 3f, 0f)));
        // The soak world's colliders: a wedge on the floor (its slope rises 1.26 m over 3 m to the left: n = (-0.83, 0.55)),
        // a diamond hull up and to the left of the middle, and a 0.69 x 0.61 m box in the middle.
        scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(-1.5f, 0f, -1f), new Vector3(1.5f, 0f, -1f), new Vector3(-1.5f, 0f, 1f), new Vector3(1.5f, 0f, 1f),
            new Vector3(-1.5f, 1.2605948f, -1f), new Vector3(-1.5f, 1.2605948f, 1f),
        }, new Vector3(0f, -3f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.3599112f, 0f, 0f), new Vector3(-0.3599112f, 0f, 0f), new Vector3(0f, 0.20000002f, 0f), new Vector3(0f, -0.20000002f, 0f),
            new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.1799556f, 0.10000001f, 0.5f),
        }, new Vector3(-0.8347374f, 0.078947365f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(Vector3.Zero, new Vector3(0.34361917f, 0.3035236f, 1f), Quaternion.Identity));
        BodyId ball = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.36923078f),
            Position = new Vector3(-1.7777408f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, -0.47942555f, 0.87758255f),
            Style = new CartoonStyle(0f, 1.0760293f, 0.06133145f, 0.84486985f, 19.559803f, 0f),
        });

        // It falls 1.2 m onto the slope (5.4 m/s at 0.554 s) and its collision runs to 0.725 s.
        double worstOutside = 0.0;
        double worstAt = double.NaN;
        for (int k = 0; k < 24; k++)
        {
            scene.World.Step(1f / 30f);
            Vector3 c = scene.World.GetPose(ball).Center;
            double outside = Math.Max(Math.Max(Math.Abs(c.X), Math.Abs(c.Y)) - 3.0, 0.0);
            if (outside > worstOutside)
            {
                worstOutside = outside;
                worstAt = scene.World.Time;
            }
        }

        TestContext.Out.WriteLine($"centre at most {worstOutside:E3} m outside the room (t = {worstAt})");
        // Before, the centre was 2.68 m past the left wall's plane at t = 0.633 s (x = -5.68); now never past a wall.
        Assert.That(worstOutside, Is.EqualTo(0.0).Within(1e-3), $"the centre left the room at t = {worstAt}");
    }
}
