using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>ae7TCAkCAPL1</c>, cut down to the failing body: planar, 54.4 km out, a restitution-0 cylinder
/// stretched along its flight at 12.39 m/s meets a diamond hull's tip with its leading cap, 0.35 mm inside the cap's rim.
/// GJK's normal there (refined a centimetre apart) was 2e-6 rad (30 Hz) or 4e-6 rad (144 Hz) off the cap's normal, a
/// speed along the surface of 2.6e-5 or 4.6e-5 m/s, above the head-on round-off cut of a millionth of the approach speed;
/// the bounce floor's 1 mm/s made it a direction, and the collision turned the axis 0.026 or 0.046 rad about the tip:
/// 2.2 mm apart at t = 1/6 s. A collider's vertex on a face of the body now takes the face's own normal.
/// </summary>
public class BodyFaceNormalTests
{
    private static readonly Vector3 Offset = new(54403.16f, 0f, 0f);

    private static readonly Vector3[] Diamond =
    [
        new(0.31232876f, 0f, 0f), new(-0.31232876f, 0f, 0f), new(0f, 0.6198735f, 0f), new(0f, -0.6198735f, 0f),
        new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.15616438f, 0.30993676f, 0.5f),
    ];

    private sealed record Run(Double3 Center, double ImpactTime, Vector3 ImpactNormal, int Impacts);

    private static Run Fly(int rate, double seconds)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // The diamond turned 171 degrees about z: its tip at (-0.4435, 0.0486) from the body's start, toward the body.
        world.AddCollider(ColliderDef.ConvexHull(Diamond, Offset + new Vector3(-0.75201595f, 0f, 0f), new Quaternion(0f, 0f, -0.9969518f, 0.078019954f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.0952381f, 0.17970236f),
            Position = Offset,
            Velocity = new Vector3(-12.3907995f, 0f, 0f),
            Style = new CartoonStyle(0f, 2.0512822f, 0.20452689f, 0.31984806f, 5.756757f, 1.8404896f),
        });

        double impactTime = double.NaN;
        Vector3 impactNormal = default;
        int impacts = 0;
        int frames = (int)Math.Round(seconds * rate);
        for (int f = 0; f < frames; f++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impacts++;
                    impactTime = e.Time;
                    impactNormal = e.Normal;
                }
            }
        }

        return new Run(world.ExactCenter(body), impactTime, impactNormal, impacts);
    }

    [TestCase(30)]
    [TestCase(144)]
    public void VertexOnCap_TakesTheCapsNormal_WhenFarFromTheOrigin(int rate)
    {
        // One impact, on the tip at t = 0.009236 s. In free flight the axis follows the velocity, (-12.3908, -9.81 t)
        // at impact, so the cap the tip meets faces along -v: the normal is v reversed, unit, to float round-off (1.4e-9
        // at 30 Hz, 4.7e-10 at 144 Hz). (Before: GJK's normal, 2.1e-6 off at 30 Hz, 3.7e-6 at 144 Hz.)
        Run run = Fly(rate, 1.0 / 6.0);
        Assert.That(run.Impacts, Is.EqualTo(1));
        Assert.That(run.ImpactTime, Is.EqualTo(0.009236).Within(1e-6));
        var v = new Vector3(-12.3907995f, (float)(-9.81 * run.ImpactTime), 0f);
        Vector3 expected = -Vector3.Normalize(v);
        Assert.That(Vector3.Distance(run.ImpactNormal, expected), Is.LessThan(1e-7f), $"normal {run.ImpactNormal} vs {expected}");
    }

    [Test]
    public void HeadOnCapHit_GivesTheSameCollision_AtEveryStepLength_WhenAVertexMeetsTheBodysFace()
    {
        // The collision (0.276 s, taking off at the bounce floor along the normal) is straight at both step lengths, the
        // same closed-form pose from the same impact: at 1/6 s the centres agree to 2e-11 m. (Before: it turned 0.026 rad
        // at 30 Hz and 0.046 rad at 144 Hz about the tip, 2.2 mm apart, 1.9 mm along x and 1.0 mm along y.)
        Run slow = Fly(30, 1.0 / 6.0);
        Run fast = Fly(144, 1.0 / 6.0);
        double apart = (slow.Center - fast.Center).Length();
        Assert.That(apart, Is.LessThan(1e-6), $"30 Hz {slow.Center} vs 144 Hz {fast.Center}");
    }
}
