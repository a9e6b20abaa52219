using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>75pc1U3E6pZ2</c>: a never-rest body (<see cref="CartoonStyle.NeverRest"/>) with restitution 0 squashing
/// on a box's corner, a contact steeper than 45 degrees under gravity. An edge or a corner has no plane to slide along,
/// so the contact skims off at the bounce floor; the collision's turn raised the centre, and the energy rule took that
/// bounce floor back. The rules that then settle the body or leave it at the bounce floor were skipped for a never-rest
/// style: it took off at zero normal speed, touched the corner again at the same instant and took off again, for ever
/// (it lagged world time). A never-rest body whose bounce the energy rule takes back follows the same rules as any
/// other: the bounce floor ends micro-bounces for every style. Left at the bounce floor, it then hopped in place, hop
/// after hop, lagging world time while it hopped: each hop's take-off lost the speed gravity gave it down the slope, the
/// energy rule taking it back for a rise the collision rebuilt at the bounce floor does not make (as soak world
/// <c>2zYXo2FAvAV1</c>, <see cref="CornerSkimTests"/>). It now keeps that speed and moves off the corner.
/// </summary>
public class NeverRestCornerTests
{
    [Test]
    public void NeverRestCylinderOnABoxCorner_LeavesAtTheBounceFloorAndMovesOff_WhenItsBounceIsTakenBack()
    {
        // The soak world cut down to its one failing body (planar, a closed 4 m box of box walls): a square-sided
        // cylinder 0.74 m across and 0.12 m thick, restitution 0, never rest, thrown left at 1.9 m/s onto the corner of a
        // thin box turned -118 degrees about z; 1/30 s steps.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(2.033207f, 0f, 0f), new Vector3(0.033207025f, 2.066414f, 1f)));
        ColliderId ground = world.AddCollider(ColliderDef.Box(new Vector3(0f, -2.033207f, 0f), new Vector3(2.066414f, 0.033207025f, 1f)));
        ColliderId corner = world.AddCollider(ColliderDef.Box(new Vector3(0.6f, 0.023529412f, 0f), new Vector3(0.045714285f, 0.3410131f, 1f), new Quaternion(0f, 0f, -0.8615896f, 0.5076055f)));
        var style = new CartoonStyle(1.395E-09f, 2.7747626f, 0.46153846f, 0.017857144f, 0.54500383f, 0f).WithFriction(0.8770077f).WithNeverRest(true);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.36794293f, 0.061816674f, 4),
            Position = new Vector3(1.2838368f, 0f, 0f),
            Velocity = new Vector3(-1.8929605f, 0.047923055f, 0f),
            Orientation = new Quaternion(0f, 0f, 0.085487045f, 0.99633926f),
            Style = style,
        });

        // It squashes on the corner (n = (0.80, 0.60), steeper than 45 degrees) from 0.149 s to 0.667 s, then leaves it
        // at the bounce floor; gravity brings it back 0.17 ms later with 1.3 mm/s more down the slope, kept at the next
        // take-off. After 8 hops (9 take-offs) it leaves at 1 cm/s, its axis turns onto that line at once (the turn at
        // a change of mode), held out of the corner's plane by the take-off lift across gravity: 0.30 m of overlap,
        // moved 0.30 / 0.80 = 0.37 m along (1 / n_x, 0), and it falls 1.9 m onto the floor and rests there at 1.32 s.
        // (Along the normal, the lift raised it 0.30 x 0.60 = 0.18 m, 1.8 J/kg it never paid for, and it fell onto the
        // box's other face and rested there at 0.95 s: docs/model.md, "Decision (take-off lift)".) First, it took off at zero normal speed at 0.667 s and touched again at
        // that instant for ever, its clock stuck there; then it left at the bounce floor along the normal alone, the speed
        // down the slope lost at every hop, and hopped in place: 3,385 take-offs, its clock 1.82 s after 2 s.
        int takeOffs = 0;
        float slowest = float.PositiveInfinity;
        bool lagged = false;
        float second = float.NaN;
        Vector3 normal = default;
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 30f);
            lagged |= world.IsLagging(body);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff && e.Collider == corner)
                {
                    takeOffs++;
                    slowest = MathF.Min(slowest, e.Speed);
                    if (takeOffs == 2)
                    {
                        second = e.Speed;
                        normal = e.Normal;
                    }
                }
            }
        }

        // The second take-off, worked by hand: the first leaves at v_f = 1 mm/s along n; gravity into the corner,
        // g_n = |g| n_y = 5.86 m/s^2, ends its lift at the apex v_f / g_n = 0.171 ms later (normal speed 0), by when the
        // speed down the slope is g_t v_f / g_n, g_t = |g| |n_x| = 7.87 m/s^2: 1.34 mm/s. The rebuilt collision neither
        // turns nor raises the body, so it leaves with that and v_f along n: sqrt(1.34^2 + 1^2) = 1.67 mm/s (before:
        // 1 mm/s, the speed down the slope lost).
        float gn = 9.81f * normal.Y, gt = 9.81f * MathF.Abs(normal.X), floor = 1e-3f;
        float expected = MathF.Sqrt(MathF.Pow(gt * floor / gn, 2f) + floor * floor);
        Assert.Multiple(() =>
        {
            Assert.That(second, Is.EqualTo(expected).Within(0.01).Percent, "the second take-off's speed");
            Assert.That(takeOffs, Is.InRange(1, 20), "take-offs from the corner");
            Assert.That(slowest, Is.GreaterThanOrEqualTo(0.999f * 1e-3f), "left the corner slower than the bounce floor (1 mm/s)");
            Assert.That(lagged, Is.False, "lagged behind world time after a step");
            Assert.That(world.BodyClock(body), Is.EqualTo(world.Time), "its clock");
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
            Assert.That(world.SupportOf(body), Is.EqualTo(ground));
        });
    }
}
