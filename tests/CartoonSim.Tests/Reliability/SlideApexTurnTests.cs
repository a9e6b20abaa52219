using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide's segment start turns the body's axis onto its new line with its lowest point kept on the support, so the
/// centre moves along the support's normal by the change of the body's extent there; the turn is cut where it would
/// carry the body into another collider, and that check must see every collider the moved pose can reach, not only the
/// ones within the body's reach of the centre before the move.
/// </summary>
public class SlideApexTurnTests
{
    [Test]
    public void RigidCylinderStoppingOnASlopeAboveTheFloor_TurnsOntoItsLineWithoutEnteringTheFloor()
    {
        // Soak world 1_gGaGd9MHg2 cut down to its failing body and the four colliders it meets (planar): a rigid cylinder
        // (r = 0.3333 m, half length 0.3698 m, bounding radius 0.4975 m) bounces between a wall, a tilted box and a
        // wedge's slope (normal (0.545, 0.838), 33 degrees), and from t = 0.453 s slides up the slope with its axis held
        // 86 degrees off the slope's line (the slide's start turn was cut at the floor then 0.6 mm below it). It stops
        // 3.3 cm above the floor at t = 0.5667 s, its centre 0.518 m above it; the segment sliding back down turns its
        // axis onto the line, its lowest point kept on the slope, so the centre moves 5.9 cm along -n and the lower end
        // went 1.21 cm into the floor: the turn's check had culled the floor as beyond the body's reach of the centre
        // before the move. Now the turn is cut where the body touches the floor, and it comes to rest in the crease.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId wall = world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1.5f, 0f, 0f)));
        ColliderId floor = world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -1.5f, 0f)));
        const float W = 0.47553304f, H = 0.6181929f;
        ColliderId wedge = world.AddCollider(ColliderDef.ConvexHull(new[]
        {
            new Vector3(-W, 0f, -1f), new Vector3(W, 0f, -1f), new Vector3(-W, 0f, 1f), new Vector3(W, 0f, 1f),
            new Vector3(-W, H, -1f), new Vector3(-W, H, 1f),
        }, new Vector3(0.51550466f, -1.5f, 0f), Quaternion.Identity));
        ColliderId box = world.AddCollider(ColliderDef.Box(new Vector3(0.52625674f, 0f, 0f), new Vector3(0.25423416f, 0.15f, 1f), new Quaternion(0f, 0f, -0.8366157f, 0.5477903f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.33333334f, 0.36976412f),
            Position = new Vector3(0.67516077f, 0f, 0f),
            Velocity = new Vector3(4.878695f, 0f, 0f),
            Style = CartoonStyle.Rigid,
        });

        double slideOnSlope = double.NaN;
        float deepest = float.PositiveInfinity;
        for (int k = 0; k < 150; k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.SlideStarted && e.Collider == wedge && double.IsNaN(slideOnSlope))
                {
                    slideOnSlope = e.Time;
                }
            }

            foreach (ColliderId c in new[] { wall, floor, wedge, box })
            {
                deepest = MathF.Min(deepest, world.SignedDistance(body, c, out _));
            }
        }

        Assert.That(slideOnSlope, Is.EqualTo(0.453128).Within(1e-5), "the slide up the slope of the soak world (s)");
        Assert.Multiple(() =>
        {
            Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4f), "the deepest the cylinder reaches into any collider (m)");
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "at rest in the crease by t = 0.625 s");
            // Cut where it touches the floor, not before: the end lying on it within the contact tolerance.
            Assert.That(world.SignedDistance(body, floor, out _), Is.LessThanOrEqualTo(1e-4f), "the rest pose's gap to the floor (m)");
        });
    }
}
