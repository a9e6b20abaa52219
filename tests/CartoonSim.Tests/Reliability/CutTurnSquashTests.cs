using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collision whose turn is cut back in a slot squashes only by the part of the turn kept: squashed across an axis the
/// cut left off the normal, a body widens along the normal.
/// </summary>
public class CutTurnSquashTests
{
    // Soak world bZNAQ-kva8F1, cut down (planar, its five other bodies left out): a thin, never-resting cylinder (0.58 m
    // across, 7.8 cm long, s_min 0.19) thrown at 14 m/s along its axis under a box meets a diamond hull's lower right
    // face 48 degrees off its axis, with a second box beside it and the floor below. Its turn onto the normal swung it
    // into the box beside it, so the slot rule cut the turn whole; the squash still ran to s = 0.19 across the axis and
    // stood the disc 2.9 m tall: the centre was carried 0.8 m along the normal, 0.35 m into the floor and 0.22 m into the
    // box. With no turn it now plays no squash (a straight bounce off the face).
    [Test]
    public void ThinCylinderHittingAFaceOffItsAxis_StaysOutOfTheFloor_WhenTheSlotCutsItsTurn()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(2f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 2f, 0f)));
        scene.Add(ColliderDef.Box(new Vector3(0f, 0.50980395f, 0f), new Vector3(0.3166667f, 0.25572312f, 1f), Quaternion.Identity));
        Vector3[] diamond = [new(0.34285715f, 0f, 0f), new(-0.34285715f, 0f, 0f), new(0f, 0.32975578f, 0f), new(0f, -0.32975578f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.17142858f, 0.16487789f, 0.5f)];
        scene.Add(ColliderDef.ConvexHull(diamond, new Vector3(-0.4849354f, 0f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0.17910448f, 0f, 0f), new Vector3(0.4075472f, 0.32386065f, 1f), Quaternion.Identity));
        CartoonStyle style = new CartoonStyle(0f, 1f, 0.18934485f, 0f, 9.226557f, 0f).WithFriction(0.25f).WithNeverRest(true);
        // The world's state at 0.083 s, in flight just under the box.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.29213482f, 0.038961038f),
            Style = style,
            Position = new Vector3(-0.24586226f, -0.6175363f, 0f),
            Orientation = Quaternion.Normalize(new Quaternion(0f, 0f, -0.9999806f, 0.006220175f)),
            Velocity = new Vector3(-13.963255f, -0.17371786f, 0f),
        });

        double worst = double.PositiveInfinity;
        double at = 0.0;
        int which = -1;
        bool hit = false;
        for (int k = 0; k < 12; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                hit |= e.Body == body && e.Kind == CartoonEventKind.Impact && e.Collider == scene.Colliders[5].Id;
            }

            double gap = scene.MinGap(body, out int collider);
            if (gap < worst)
            {
                (worst, at, which) = (gap, scene.World.Time, collider);
            }
        }

        TestContext.Out.WriteLine($"smallest gap {worst:E3} m (collider {which}) at t = {at:F3} s");
        Assert.That(hit, Is.True, "the cylinder meets the diamond's face");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"penetration of collider {which} at t = {at:F3} s");
    }
}
