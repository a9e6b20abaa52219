using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 4: in planar mode a squash grows sideways by 1/s (not 1/sqrt s): a side wall it reaches is a contact.</summary>
public class PlanarCornerTests
{
    [TestCase(0.62f)]
    [TestCase(0.7f)]
    [TestCase(0.8f)]
    public void PlanarSquash_QueuesSideWall_WhenItGrowsIntoIt(float wallDistance)
    {
        // A 0.5 m ball hits the floor at ~15 m/s beside a wall; squashed to s the planar ball is 0.5/s wide, the volume
        // bound 0.5/sqrt(s) would stop short of the wall at these distances.
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Floor());
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(wallDistance, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 1.5f, 0f), Velocity = new Vector3(0f, -15f, 0f) });
        double minWall = double.PositiveInfinity;
        float minStretch = float.PositiveInfinity;
        int wallContacts = 0;
        for (int k = 0; k < 240; k++)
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

        TestContext.Out.WriteLine($"wall at {wallDistance}: deepest squash s {minStretch:F4} (planar half width {0.5f / minStretch:F4}), wall contacts {wallContacts}, min wall gap {minWall:E3} m");
        Assert.That(0.5f / minStretch, Is.GreaterThan(wallDistance), "the scenario must squash the ball into the wall's reach");
        Assert.That(wallContacts, Is.GreaterThan(0), "the wall reached by the squash is a contact");
        Assert.That(minWall, Is.GreaterThanOrEqualTo(-1e-4), "penetration of the side wall");
    }
}
