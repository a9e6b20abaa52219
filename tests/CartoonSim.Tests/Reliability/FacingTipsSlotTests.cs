using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body squeezed between two diamonds' tips that nearly face each other across it is not turned off the lower tip
/// into the upper diamond. Soak world 07c-VBmN3bR2: a cylinder created stretched inside the lower diamond, placed onto its
/// top tip, collided there at zero normal speed, the upper diamond's tip 0.27 m above queued; its take-off lift ended
/// 0.1 ms later and re-contacted at the body's lowest point on the tip's plane, 19 cm beside the tip, in the air, and
/// the collision's turn about that point (through the normal line, the unturned squash alone reaching deeper into the
/// upper tip) lifted it 0.355 m off the lower diamond into the upper one, where no push out of the upper plane could
/// serve it (0.125 m in at t = 0.05 s). Now the lift re-contacts where the collider is, and a turn in the slot may not
/// lift the body off its primary while it is in the facing collider (the seed still fails later: docs/reliability.md,
/// Open defects).
/// </summary>
public class FacingTipsSlotTests
{
    // The soak world's two thin diamond hulls (planar cross-sections; their apexes lie off the plane).
    private static readonly Vector3[] Upper =
    [
        new(0.05714286f, 0f, 0f), new(-0.05714286f, 0f, 0f), new(0f, 0.31428573f, 0f), new(0f, -0.31428573f, 0f),
        new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.02857143f, 0.15714286f, 0.5f),
    ];

    private static readonly Vector3[] Lower =
    [
        new(0.17142858f, 0f, 0f), new(-0.17142858f, 0f, 0f), new(0f, 0.30769232f, 0f), new(0f, -0.30769232f, 0f),
        new(0.08571429f, 0.15384616f, 0.5f),
    ];

    private static CartoonWorld Build(out ColliderId upper, out ColliderId lower, out BodyId body)
    {
        // The lower diamond's top tip at (0.1111, 0.3077); the upper one turned 66.2 degrees about z, its lower tip at
        // (-0.2875, 0.5781): 0.27 m above the lower tip's plane and 0.40 m to its left. The cylinder (0.69 m across,
        // s_min 1) fits between the two only stretched along its axis.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        upper = world.AddCollider(ColliderDef.ConvexHull(Upper, new Vector3(0f, 0.7036618f, 0f), new Quaternion(0f, 0f, -0.54600334f, 0.83778304f)));
        lower = world.AddCollider(ColliderDef.ConvexHull(Lower, new Vector3(0.11111111f, 0f, 0f), Quaternion.Identity));
        body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.3448276f, 0.32f),
            Position = new Vector3(-0.07595093f, 0f, 0f),
            Velocity = new Vector3(-12.109919f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, -0.50491935f, 0.8631665f),
            Style = new CartoonStyle(0f, 3f, 1f, 0.9673195f, 8f, 1f),
        });
        return world;
    }

    [Test]
    public void SqueezedCylinder_StaysOnTheLowerTip_WhenTheUpperTipFacesItAcrossTheSlot()
    {
        CartoonWorld world = Build(out ColliderId upper, out ColliderId lower, out BodyId body);
        float worstHeld = float.PositiveInfinity;
        double worstAt = 0.0;
        float worstLower = 0f;
        for (int step = 0; step < 60; step++)
        {
            world.Step(1f / 60f);
            float inUpper = world.SignedDistance(body, upper, out _);
            float offLower = world.SignedDistance(body, lower, out _);
            // In the upper diamond it may only be where it is squeezed: touching the lower one too (within 1 mm, the
            // invariant's touch), its width across the slot more than the room. Clear of the lower one, nothing holds it.
            if (offLower > 1e-3f && inUpper < worstHeld)
            {
                worstHeld = inUpper;
                worstAt = world.Time;
                worstLower = offLower;
            }
        }

        TestContext.Out.WriteLine($"deepest in the upper diamond while clear of the lower: {worstHeld} m at t = {worstAt} ({worstLower} m off the lower)");
        // Before (here at the origin; 58.6 km out the soak world went in at t = 0.05 s): the first collision's turn, the
        // upper plane queued 1.6 degrees off facing, stood the body 0.200 m off the lower diamond 0.272 m inside the
        // upper one at t = 1/60 s.
        Assert.That(worstHeld, Is.GreaterThanOrEqualTo(-1e-4f), "in the upper diamond while clear of the lower one");
    }

    [Test]
    public void LiftEnd_ReContactsAtTheTip_WhenItsPlaneIsNoFace()
    {
        CartoonWorld world = Build(out _, out _, out BodyId body);
        int impacts = 0;
        Vector3 second = default;
        for (int step = 0; step < 6 && impacts < 2; step++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body)
                {
                    TestContext.Out.WriteLine($"{e.Kind} t = {e.Time:F6} at {e.Point}, n {e.Normal}, {e.Speed} m/s");
                }

                if (e.Body == body && e.Kind == CartoonEventKind.Impact && ++impacts == 2)
                {
                    second = e.Point;
                }
            }
        }

        // The take-off along the tip's plane (0.038 s) is re-contacted by its lift's end 0.1 ms later: at the tip itself,
        // (0.1111, 0.3077) in the lower diamond's cross-section, not at the body's lowest point 19 cm beside it (x = -0.0772
        // with the slot rule alone; on main the first collision already turned the body up
        // into the upper diamond, whose face it met at x = 0.472).
        Assert.That(impacts, Is.EqualTo(2), "impacts");
        Assert.That(second.X, Is.EqualTo(0.11111111f).Within(1e-5f), "re-contact point x");
        Assert.That(second.Y, Is.EqualTo(0.30769232f).Within(1e-5f), "re-contact point y");
    }
}
