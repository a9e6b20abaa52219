using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body pinched in a channel: a collider's corner touches one of its sides and another collider's vertex the side
/// opposite, the two normals exactly reversed, and gravity runs along the sides but presses the body a little onto
/// the corner. Soak world ekv7bQ9KMfx2 (23.5 km out, planar, gravity turned to +y): a box tilted 2.5 degrees between
/// a turned box's corner and a diamond hull's vertex met the corner at zero speed; the pinch rule left it along the
/// surface in free flight, gravity's part into the corner closed on it again at once, and so on: 128 events at one
/// instant every step, never moving, lagging world time for ever (CatchesUp). It now slides along the corner's contact
/// plane.
/// </summary>
public class ChannelPinchTests
{
    [Test]
    public void BoxPinchedBetweenACornerAndAVertex_SlidesAlongTheChannel_WhenGravityPressesItOntoTheCorner()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, 9.81f, 0f), Deformation = DeformationMode.Planar });
        // The soak world's diamond hull: its left vertex at x = -0.3286295.
        Vector3[] diamond =
        [
            new(0.6f, 0f, 0f), new(-0.6f, 0f, 0f), new(0f, 0.57956713f, 0f), new(0f, -0.57956713f, 0f),
            new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.3f, 0.28978357f, 0.5f),
        ];
        world.AddCollider(ColliderDef.ConvexHull(diamond, new Vector3(0.27137053f, 0f, 0f), Quaternion.Identity));
        // A box turned -56.3 degrees about z: its corner at (-0.6547292, -0.2712375) points right.
        world.AddCollider(ColliderDef.Box(new Vector3(-1.3846154f, 0f, 0f), new Vector3(0.63038075f, 0.45708188f, 1f), new Quaternion(0f, 0f, -0.47202244f, 0.88158655f)));
        // The soak world's box, set 7.3 cm into the hull moving at 2.25 m/s (its SetPosition), 10.5 ms past a 1/60 s step as
        // there: pushed out onto the hull's vertex it squashes and leaves it at the bounce floor, and meets the corner
        // 0.15 ms later. That collision turns it -2.48 degrees about the corner: its left side on the corner, its right
        // side on the vertex (the two normals reversed), both 2.48 degrees off gravity's line, so gravity
        // (9.81 sin 2.48 = 0.42 m/s²) presses it onto the corner.
        world.Step(0.0105265f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.15662651f, 0.28712654f, 0.048780486f)),
            Position = new Vector3(-0.413f, 0f, 0f),
            Orientation = Quaternion.Identity,
            Velocity = new Vector3(2.248125f, 0f, 0f),
            Style = new CartoonStyle(0f, 1.2413793f, 0.8767123f, 0f, 9.660714f, 0f),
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

        // Not held at the corner: it keeps world time and moves up the channel from the pinch (t = 0.0335 s). Sliding
        // from still, gravity along the sides (9.81 cos 2.48 = 9.80 m/s²) less friction's 0.5 of the 0.42 m/s² press
        // (9.59 m/s²) takes it 9.59 t² / 2 = 0.150 m in the 0.177 s left; it leaves the corner 1.6 cm up, where the
        // corner passes its lower side, and falls on at 9.81 m/s², at most 9.81 t² / 2 = 0.154 m.
        Assert.That(world.BodyClock(body), Is.EqualTo(world.Time), "the body's clock");
        Assert.That(most, Is.LessThanOrEqualTo(8), "events in one step");
        Assert.That(world.GetPose(body).Center.Y, Is.InRange(0.149f, 0.154f));
    }
}
