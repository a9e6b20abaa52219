using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A take-off's path turns the axis onto its velocity at its first instant, unchecked (only a take-off from still has its
/// turn kept out of colliders): where the collision's turn was cut in a slot that turn can swing the body into the slot's
/// other side, and the push out of it then raises the centre. Such a turn is now kept out of the colliders and the axis
/// held (docs/model.md, "Decision (the take-off turn)"). The world of <c>CreaseEnergyProperties</c> seed 0000c3-Xy1vK: a
/// rigid hexagon hopping between a 76.4 degree slope and a box's face left the face at 0.32 m/s, its collision's turn cut
/// to 1.5 % in that slot, and was snapped 29 degrees onto its velocity, 17 mm into the slope; the slope's collision pushed
/// it out along the slope's normal, 13 mm into the face, and the push out of the face and then of the slope lifted it
/// 7.3 mm above the energy it met the face with. Held there, it then hopped between the face and the slope at the bounce
/// floor for ever, until a slide's meeting with the face was measured against the slide's own push into it (docs/model.md,
/// "Decision (a rest in a crease)").
/// </summary>
public class TakeOffTurnTests
{
    // The irregular hexagon of soak world 5upbysLn2Yk2 (0.2 m across, 0.1 m thick).
    private static readonly Vector3[] Hexagon =
    [
        new(0.1f, 0f, -0.05f), new(0.05f, 0.08f, -0.05f), new(-0.06f, 0.07f, -0.05f), new(-0.1f, -0.01f, -0.05f), new(-0.04f, -0.09f, -0.05f), new(0.06f, -0.07f, -0.05f),
        new(0.1f, 0f, 0.05f), new(0.05f, 0.08f, 0.05f), new(-0.06f, 0.07f, 0.05f), new(-0.1f, -0.01f, 0.05f), new(-0.04f, -0.09f, 0.05f), new(0.06f, -0.07f, 0.05f),
    ];

    [Test]
    public void RigidHull_LeavesTheFaceWithNoMoreEnergyThanItMetItWith_WhenItsTakeOffTurnWouldSwingItIntoTheSlope()
    {
        const float g = 9.81f;
        (CartoonWorld world, BodyId body, Vector3 start, _) = Build();
        // The energy (centre height plus v^2 / 2g) the body has where it meets a surface: still where set down, then what
        // the slide it ends or the flight it left a take-off on brought; a settling collision or a rest starts none known.
        int checkedTakeOffs = CartoonSim.Tests.Properties.CreaseEnergyProperties.CheckTakeOffEnergies(world, start.Y, g, 240);
        Assert.That(checkedTakeOffs, Is.GreaterThan(10), "take-offs from the face after a slide into it");
        // Never above where it was set down (it only loses energy): y <= -0.3502.
        Assert.That(world.GetPose(body).Center.Y, Is.LessThan(start.Y), "below where it was set down");
    }

    // Held in the crease, its take-off turn cut, the hexagon slid from still on the slope into the face 4 um away, met it
    // at 2 mm/s (over the 1 mm/s bounce floor), bounced off it at the floor onto the slope and slid again, every 1.3 ms, up
    // to 152 events a step, for ever. The slide pushes it into the face at a = g (sin 76.4 - 0.5 cos 76.4) cos 76.4 =
    // (9.535 - 1.154) 0.2352 = 1.97 m/s^2, so that bounce, 0.5 x 2 mm/s, rises (1 mm/s)^2 / (2 x 1.97) = 0.25 um against
    // it, far under the visible height (1 % of its extent, about 2 mm), and the rigid body cannot squash: it rests in the
    // crease instead (on the slope, which friction 0.5 alone does not hold at 76.4 degrees: the face holds it), and stays
    // there.
    [Test]
    public void RigidHull_ComesToRestInTheCrease_WhenItsSlideFromStillMeetsTheFaceTooSlowlyToBounceVisibly()
    {
        const float g = 9.81f;
        (CartoonWorld world, BodyId body, Vector3 start, ColliderId box) = Build();
        double energy = start.Y, restedAt = double.NaN;
        int most = 0, crowded = 0, afterRest = 0;
        for (int step = 0; step < 240; step++)
        {
            world.Step(1f / 60f);
            most = Math.Max(most, world.Events.Length);
            if (world.Events.Length >= 100)
            {
                crowded++;
            }

            BodyMotion m = world.GetMotion(body);
            double now = m.Center.Y + (double)m.Velocity.LengthSquared() / (2.0 * g);
            // Energy (centre height plus v^2 / 2g) never rises from step to step (the bounce floor adds 5e-8 m).
            Assert.That(now, Is.LessThanOrEqualTo(energy + 1e-6), $"energy at step {step}");
            energy = now;
            if (world.GetMode(body) == BodyMode.Rest)
            {
                if (double.IsNaN(restedAt))
                {
                    restedAt = world.Time;
                }
                else
                {
                    afterRest += world.Events.Length;
                }
            }
            else
            {
                restedAt = double.NaN;
            }
        }

        TestContext.Out.WriteLine($"at rest from {restedAt:F4} s, most events in a step {most}, {crowded} steps of 100 or more, centre {world.GetMotion(body).Center}");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "at rest in the crease (before: hopping between slope and face)");
        Assert.That(restedAt, Is.LessThan(0.8), "at rest for good within 0.8 s (it rests at 0.767 s)");
        Assert.That(afterRest, Is.Zero, "no events once at rest");
        // The rattle down into the crease before it settles (0.1 to 0.4 m/s along the slope, each pass off the face
        // keeping about 0.92 of its speed) fills one step's event budget (152 events here); the hop that followed it
        // filled every step's, for ever.
        Assert.That(crowded, Is.LessThanOrEqualTo(1), "steps of 100 events or more (before: the hop filled the budget every step, for ever)");
        Assert.That(world.SignedDistance(body, box, out _), Is.InRange(-1e-4f, 1e-4f), "touching the face");
    }

    // The world of seed 0000c3-Xy1vK by hand.
    private static (CartoonWorld World, BodyId Body, Vector3 Start, ColliderId Box) Build()
    {
        const float g = 9.81f, slope = 1.3333334f, gap = 0.015151516f;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -g, 0f), Deformation = DeformationMode.Planar });
        // The slope through the origin, 76.4 degrees from level, n = (-sin, cos) = (-0.972, 0.235), running down to the left
        // into the box's right face at x = -0.3.
        var n1 = new Vector3(-MathF.Sin(slope), MathF.Cos(slope), 0f);
        Assert.That(n1.X, Is.EqualTo(-0.9719f).Within(1e-4f), "the slope's normal");
        Assert.That(n1.Y, Is.EqualTo(0.2352f).Within(1e-4f), "the slope's normal");
        world.AddCollider(ColliderDef.HalfSpace(n1, Vector3.Zero));
        const float face = -0.3f;
        ColliderId box = world.AddCollider(ColliderDef.Box(new Vector3(face - 0.5f, 0f, 0f), new Vector3(0.5f, 2f, 1f)));
        // Set down still, turned 2.057e-23 rad (the seed's turn: a rounding of none, which the path depends on bit for bit),
        // its leftmost point (-0.1, -0.01) the gap from the face, x = -0.3 + 0.1 + 0.01515 = -0.18485, and its lowest point
        // along n1, (0.1, 0) (n1 . p = -0.0972), 0.1 mm above the slope: y = (1e-4 + 0.0972 + 0.9719 x) / 0.2352 = -0.3502.
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 2.057E-23f);
        float least = float.PositiveInfinity, left = float.PositiveInfinity;
        foreach (Vector3 v in Hexagon)
        {
            Vector3 p = Vector3.Transform(v, q);
            least = MathF.Min(least, Vector3.Dot(n1, p));
            left = MathF.Min(left, p.X);
        }

        var start = new Vector3(face - left + gap, 0f, 0f);
        start.Y = (1e-4f - least - n1.X * start.X) / n1.Y;
        Assert.That(start.X, Is.EqualTo(-0.18485f).Within(1e-5f), "set down beside the face");
        Assert.That(start.Y, Is.EqualTo(-0.3502f).Within(2e-4f), "set down on the slope");
        BodyId body = world.CreateBody(new BodyDef { Shape = ShapeDef.ConvexHull(Hexagon), Position = start, Orientation = q, Style = CartoonStyle.Rigid });

        return (world, body, start, box);
    }
}
