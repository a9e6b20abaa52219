using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 4: in planar mode a squash grows sideways by 1/s (not 1/sqrt s): a side wall it reaches is a contact.</summary>
public class PlanarCornerTests
{
    [TestCase(5f, 0.9f)]
    [TestCase(15f, 1.1f)]
    [TestCase(15f, 1.3f)]
    public void PlanarSquash_QueuesSideWall_WhenItGrowsIntoIt(float speed, float wallDistance)
    {
        // A soft 0.5 m ball (s_min 0.2) hits the floor beside a wall; squashed to s the planar ball is 0.5/s wide (1.12 m
        // at 5 m/s, 1.40 m at 15 m/s), while the volume bound 0.5/sqrt(s) (0.75 m, 0.84 m) stops short of the wall.
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Floor());
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(wallDistance, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 1.5f, 0f), Velocity = new Vector3(0f, -speed, 0f), Style = CartoonStyle.Soft });
        double minWall = double.PositiveInfinity;
        float minStretch = float.PositiveInfinity;
        int wallContacts = 0;
        for (int k = 0; k < 480; k++)
        {
            scene.World.Step(1f / 240f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body == ball && e.Collider == wall && (e.Kind == CartoonEventKind.ContactQueued || e.Kind == CartoonEventKind.Impact))
                {
                    wallContacts++;
                }
            }

            minWall = Math.Min(minWall, scene.Gap(ball, 1));
            minStretch = MathF.Min(minStretch, scene.World.GetPose(ball).Stretch);
        }

        TestContext.Out.WriteLine($"{speed} m/s, wall at {wallDistance}: deepest squash s {minStretch:F4} (planar half width {0.5f / minStretch:F4}), wall contacts {wallContacts}, min wall gap {minWall:E3} m");
        Assert.That(0.5f / minStretch, Is.GreaterThan(wallDistance), "the scenario must squash the ball into the wall's reach");
        Assert.That(wallContacts, Is.GreaterThan(0), "the wall reached by the squash is a contact");
        Assert.That(minWall, Is.GreaterThanOrEqualTo(-1e-4), "penetration of the side wall");
    }
}
