using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collision ending in a slide while the body lies inside a queued collider facing its surface (squeezed in a slot
/// narrower than the body) hands the body to that collider at once; it never slides inside it. Fixed defect
/// (docs/reliability.md: soak world 2js8R1wtTWD2).
/// </summary>
public class SqueezedSlideStartTests
{
    private static Vector3[] Diamond(float halfWidth, float halfHeight) => new Vector3[]
    {
        new(halfWidth, 0f, 0f), new(-halfWidth, 0f, 0f), new(0f, halfHeight, 0f), new(0f, -halfHeight, 0f),
        new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.5f * halfWidth, 0.5f * halfHeight, 0.5f),
    };

    /// <summary>
    /// Planar, g = 9.81: diamond hull L (half-widths 0.27548397 x 0.16300154) at (0, 0.019238945), its right tip at
    /// x = 0.27548, and diamond hull R (0.24824342 x 0.38617808) at (0.88423306, 1.384e-6), its left tip at x = 0.63599:
    /// tips 0.3596 m apart along the line between them (normal (0.99933, 0.03667)). A cylinder (r 0.18886 m, half
    /// length 0.34179 m, s_min 1, rest speed 0), created at the origin inside L moving at (0.126, -0.057) m/s, is pushed
    /// out of L into the neck, stretched 1.0505 there: it just fits (0.3777 / 1.0505 = 0.3596 m). Un-stretching in its
    /// collision on R's tip (L queued) it widens to 0.3777 m, 1.815 cm into L; the take-off hands it to L (R queued),
    /// whose collision, ending at its maximum squash at t = 0.04459 s, slid it on L's tip 1.814 cm inside R for 16 us of
    /// every 0.35 ms (112 slides in 0.1 s, seen at step ends 1.8142 cm deep). R now takes over at once: no slide starts.
    /// </summary>
    [Test]
    public void SqueezedCollision_HandsTheBodyToTheFacingCollider_WhenItWouldSlideInsideIt()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId right = scene.Add(ColliderDef.ConvexHull(Diamond(0.24824342f, 0.38617808f), new Vector3(0.88423306f, 1.3840959e-06f, 0f), Quaternion.Identity));
        ColliderId left = scene.Add(ColliderDef.ConvexHull(Diamond(0.27548397f, 0.16300154f), new Vector3(0f, 0.019238945f, 0f), Quaternion.Identity));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.18886206f, 0.34178677f),
            Position = Vector3.Zero,
            Velocity = new Vector3(0.1260469f, -0.057294045f, 0f),
            Style = new CartoonStyle(0.39680755f, 2.419355f, 1f, 0.26666668f, 7.174859f, 0f),
        });

        int slides = 0;
        int handedToRight = 0;
        bool lastMaxSquashOnLeft = false;
        for (int k = 0; k < 3; k++)
        {
            scene.World.Step(1f / 30f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body != body)
                {
                    continue;
                }

                slides += e.Kind == CartoonEventKind.SlideStarted ? 1 : 0;
                handedToRight += e.Kind == CartoonEventKind.Impact && e.Collider == right && lastMaxSquashOnLeft ? 1 : 0;
                if (e.Kind is CartoonEventKind.MaxSquash or CartoonEventKind.Impact)
                {
                    lastMaxSquashOnLeft = e.Kind == CartoonEventKind.MaxSquash && e.Collider == left;
                }
            }

            Assert.That(scene.World.GetMode(body), Is.Not.EqualTo(BodyMode.Slide), $"step {k}");
        }

        Assert.That(slides, Is.Zero);
        Assert.That(handedToRight, Is.GreaterThan(0), "the collision on L's tip hands the body to R");
    }
}
