using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A push out of colliders never carries a body's centre through one: a body inside the room stays inside it.</summary>
public class CentrePathPushTests
{
    // Soak world 0_sFDrWNM-k2, cut down: a planar 5.4 m room of box walls 0.23 m thick, each wall box running the room's
    // full length plus the walls' thickness, so the right wall's box and the floor's overlap in the corner.
    private const float Inner = 2.7037036f;
    private const float Thick = 0.115384616f;
    private const float Long = 2.9344728f;

    [Test]
    public void ReVelocitiedCylinder_StaysInTheRoom_WhenItsStretchReachesThroughTheCornerWall()
    {
        // A cylinder (r = 0.039 m, half-length 0.393 m) lying on the floor 0.43 m from the right wall is given 7 m/s to the
        // left: its free-space stretch (2.73 at once) makes it 1.07 m long each side of its centre, through the whole
        // 0.23 m wall. The wall's shortest way out is then down (0.27 m, out of the wall box's underside), into the floor,
        // whose shortest way out is down again: the centre ended 0.31 m lower, under the floor (y = -2.974), out of the room.
        // Along -x the stretched body leaves the wall after 0.64 m but still dips into the floor (its axis tilts 1.4
        // degrees with the velocity): the shortest push along one direction that keeps the centre in the room is up and
        // to the left, 5 degrees above -x.
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(new Vector3(-Inner - Thick, 0f, 0f), new Vector3(Thick, Long, 1f)));
        scene.Add(ColliderDef.Box(new Vector3(Inner + Thick, 0f, 0f), new Vector3(Thick, Long, 1f)));
        scene.Add(ColliderDef.Box(new Vector3(0f, -Inner - Thick, 0f), new Vector3(Long, Thick, 1f)));
        scene.Add(ColliderDef.Box(new Vector3(0f, Inner + Thick, 0f), new Vector3(Long, Thick, 1f)));
        var style = new CartoonStyle(0.7306f, 2.9824562f, 0.84615386f, 1f, 2f, 0f);
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.039215688f, 0.39285713f),
            Style = style,
            Position = new Vector3(2.2746298f, -Inner + 0.039215688f + 1e-4f, 0f),
        });
        scene.World.SetVelocity(body, new Vector3(-6.9923215f, 0.16765106f, 0f));
        BodyPose placed = scene.World.GetPose(body);
        TestContext.Out.WriteLine($"pushed to {placed.Center}, s = {placed.Stretch}; gaps {scene.Gap(body, 1):E3} (right), {scene.Gap(body, 2):E3} (floor)");
        Assert.That(placed.Stretch, Is.GreaterThan(2.7f), "the new velocity stretches the body at once");
        Assert.That(placed.Center.Y, Is.GreaterThan(-Inner), "the centre stays above the floor's top face");
        Assert.That(placed.Center.X, Is.LessThan(Inner));
        Assert.That(scene.MinGap(body, out _), Is.GreaterThanOrEqualTo(-1e-4));

        double worst = double.PositiveInfinity;
        for (int k = 0; k < 30; k++)
        {
            scene.World.Step(1f / 144f);
            worst = Math.Min(worst, scene.MinGap(body, out _));
            Vector3 c = scene.World.GetPose(body).Center;
            Assert.That(MathF.Abs(c.X) < Inner && MathF.Abs(c.Y) < Inner, Is.True, $"centre {c} left the room after step {k}");
        }

        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
