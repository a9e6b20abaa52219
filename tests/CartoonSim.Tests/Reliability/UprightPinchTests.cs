using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body pinched between a collider's upright edge and a box's face, with gravity along the edge, falls out of the
/// pinch. Soak world 3Y7PAr2SGpu2 (100 km up): a cylinder created wedged between a hull's upright edge and a box's face
/// 143 degrees from it met the edge at zero speed; left along the surface only (the pinch rule), it left from still,
/// touching the edge, met it again at once at zero speed, and so on: 129 events at one instant every step, never moving,
/// lagging world time for ever (CatchesUp). Where the gap opens away from the edge, the skim now runs along the far
/// collider's plane.
/// </summary>
public class UprightPinchTests
{
    [Test]
    public void UprightCylinderWedgedAgainstAnUprightEdge_FallsOutOfThePinch_WhenGravityRunsAlongTheEdge()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -4f, 0f)));
        // A hull filling x >= 0, z <= 0 near its upright edge along y at x = z = 0 (the edge a body at -x, +z touches).
        Vector3[] block =
        [
            new(0f, -1f, 0f), new(0f, 1f, 0f), new(1f, -1f, 0f), new(1f, 1f, 0f),
            new(0f, -1f, -1f), new(0f, 1f, -1f), new(1f, -1f, -1f), new(1f, 1f, -1f),
        ];
        world.AddCollider(ColliderDef.ConvexHull(block, Vector3.Zero, Quaternion.Identity));
        const float r = 0.04761905f;
        // The soak world's normal at the edge, 34 degrees from the hull's side face.
        Vector3 n = Vector3.Normalize(new Vector3(-0.5643163f, 0f, 0.82555866f));
        Vector3 centre = r * n;
        // A box whose lower face (normal -z) touches the cylinder on the far side: the two normals are 146 degrees apart.
        world.AddCollider(ColliderDef.Box(new Vector3(centre.X, 0f, centre.Z + r + 0.25f), new Vector3(0.5f, 1f, 0.25f), Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            // The soak world's cylinder, standing (its axis, local x, turned onto y), its side along the edge.
            Shape = ShapeDef.Cylinder(r, 0.13246845f),
            Position = centre,
            Orientation = new Quaternion(0.01209378f, 0.0120937815f, 0.70700336f, 0.7070033f),
            Velocity = Vector3.Zero,
            Style = new CartoonStyle(0.6413044f, 2f, 0.7615717f, 0f, 19.266441f, 0f),
        });

        int most = 0;
        for (int k = 0; k < 12; k++)
        {
            world.Step(1f / 60f);
            int events = 0;
            foreach (CartoonEvent e in world.Events)
            {
                events += e.Body == body ? 1 : 0;
            }

            most = Math.Max(most, events);
        }

        // Falling freely from still for 0.2 s it drops g t² / 2 = 0.196 m; it is not held at the edge.
        Assert.That(most, Is.LessThanOrEqualTo(6), "events in one step");
        Assert.That(world.GetPose(body).Center.Y, Is.LessThan(-0.19f));
    }
}
