using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>eVq-CC0ziOw2</c>: a restitution-0 never-rest box thrown at 4.4 m/s meets a small box's corner
/// head on (its velocity at impact lies along the corner's normal to the float error of that normal, 4e-8 rad). What
/// the contact left along the surface was that round-off, 2e-7 m/s, and the bounce floor's 1 mm/s along the normal made
/// it a direction 2e-4 rad off the normal: at 30 Hz the collision turned (keeping its touching point on the corner as it
/// widened), at 144 Hz it was straight (widening about its axis), and the centres were 1.2 cm apart along the surface at
/// t = 1/3 s. A tangential speed under a millionth of the approach speed is now no motion along the surface.
/// </summary>
public class HeadOnRoundOffTests
{
    private static Vector3 CenterAt(int rate, float seconds)
    {
        // The soak world cut down to the failing body and the corner it meets (planar, 432 m out as in the soak).
        var offset = new Vector3(432.35648f, -15.360034f, 0f);
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(offset + new Vector3(1.3435392f, -0.5090109f, 0f), new Vector3(0.044242427f, 0.07987502f, 1f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.26666668f, 0.38181818f, 0.22774191f)),
            Position = offset,
            Velocity = new Vector3(4.4013f, 0f, 0f),
            Style = new CartoonStyle(0f, 1.1447369f, 0.33333334f, 0.023895979f, 8.2784815f, 0.58490896f).WithNeverRest(true),
        });

        int frames = (int)MathF.Round(seconds * rate);
        for (int f = 0; f < frames; f++)
        {
            world.Step(1f / rate);
        }

        return world.GetMotion(body).Center - offset;
    }

    [Test]
    public void HeadOnCornerHit_GivesTheSameSquash_AtEveryStepLength_WhenOnlyRoundOffLiesAlongTheSurface()
    {
        // It meets the corner at 0.2425 s (5.0 m/s, normal (-0.880, 0.476)) and squashes to s = 0.41 by 0.2548 s; at
        // 1/3 s it is stretching back, s = 0.54. The squash is along the normal at every step length: both runs pose the
        // same collision at the same instant, so the centres agree to float round-off of the 432 m coordinates
        // (3e-5 m). (Before: 1.2 cm apart, along the corner's surface.)
        Vector3 slow = CenterAt(30, 1f / 3f);
        Vector3 fast = CenterAt(144, 1f / 3f);
        Assert.That(Vector3.Distance(slow, fast), Is.LessThan(1e-4f), $"30 Hz {slow} vs 144 Hz {fast}");
    }
}
