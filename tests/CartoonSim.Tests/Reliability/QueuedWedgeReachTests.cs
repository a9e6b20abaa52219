using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Found by the pose-continuity probe (random world 2,544 of 3,000, 3D): a thin cylinder (r 0.286 m) created across two
/// small hulls in a closed 6 m box of box walls falls onto the lower hull's face (n = (0.074, 0.404, 0.912)) and squashes
/// there; a 0.2 x 0.2 x 0.3 m box added over it at step 8 is queued, the plane of its edge 7.5 degrees off facing the
/// hull's face, and the collision pose sinks 0.34 m into it. The hull's face holds the body, so the shortest push out of
/// the two ran along the thin wedge between them: 2.6 m up (y = 2.03 m, then 2.49 m; 2.41 m in this world without the other bodies) for two frames and back, 4.6 times
/// the body's width, past both queued colliders. A push along that wedge no longer runs farther than the body's width
/// plus the largest queued collider's diameter; the body is served as squeezed and stays under the box.
/// </summary>
public class QueuedWedgeReachTests
{
    [Test]
    public void PushAlongAPrimaryFacingAQueuedEdgePlane_StaysUnderTheQueuedBox_WhenTheWedgeIsThin()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Volume });
        const float wall = 3.0955431f;
        var thinX = new Vector3(0.09554318f, 3.1910863f, 3.1910863f);
        var thinY = new Vector3(3.1910863f, 0.09554318f, 3.1910863f);
        var thinZ = new Vector3(3.1910863f, 3.1910863f, 0.09554318f);
        scene.Add(ColliderDef.Box(new Vector3(-wall, 0f, 0f), thinX, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(wall, 0f, 0f), thinX, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, -wall, 0f), thinY, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, wall, 0f), thinY, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 0f, -wall), thinZ, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 0f, wall), thinZ, Quaternion.Identity));
        // A double pyramid 0.36 x 0.15 x 1.29 m at the origin.
        scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.18064517f, 0f, 0f), new Vector3(-0.18064517f, 0f, 0f), new Vector3(0f, 0.077419356f, 0f),
            new Vector3(0f, -0.077419356f, 0f), new Vector3(0f, 0f, 0.6461539f), new Vector3(0f, 0f, -0.6461539f),
            new Vector3(0.090322584f, 0.038709678f, 0.32307696f),
        }, new Vector3(0f, 0f, -1.2522E-06f), Quaternion.Identity));
        // The primary: a double pyramid 0.62 x 0.4 x 0.42 m, turned, below.
        scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.30810812f, 0f, 0f), new Vector3(-0.30810812f, 0f, 0f), new Vector3(0f, 0.20000002f, 0f),
            new Vector3(0f, -0.20000002f, 0f), new Vector3(0f, 0f, 0.21012889f), new Vector3(0f, 0f, -0.21012889f),
            new Vector3(0.15405406f, 0.10000001f, 0.105064444f),
        }, new Vector3(0f, -0.3f, 0.06666667f), new Quaternion(0.14938089f, -0.77552766f, 0.5694423f, 0.22798608f)));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.2857143f, 0.024679758f, 8),
            Position = new Vector3(0f, -0.13409092f, 0.21851853f),
            Style = new CartoonStyle(0.8f, 1.2f, 0.85f, 0.05f, 3f, 0.3f),
            Filter = BodySpec.Filter,
        });

        float highest = float.NegativeInfinity;
        for (int k = 0; k < 18; k++)
        {
            if (k == 8)
            {
                // Its bottom face at y = -0.2731.
                scene.Add(ColliderDef.Box(new Vector3(0f, -0.17307693f, 0.4846154f), new Vector3(0.1f, 0.1f, 0.15f), Quaternion.Identity));
            }

            scene.World.Step(1f / 30f);
            if (k >= 8)
            {
                highest = MathF.Max(highest, scene.World.GetMotion(body).Center.Y);
            }
        }

        // Its centre stays under the box's bottom face (2.41 m at its highest before).
        Assert.That(highest, Is.LessThan(-0.2731f));
    }
}
