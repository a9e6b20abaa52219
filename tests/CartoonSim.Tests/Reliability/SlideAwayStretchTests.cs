using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A frictionless body in a floor-wall corner, gravity pressing it into the wall and drawing it gently up the wall, away
/// from the floor: it slides from still up the wall, its axis on that line, and its stretch grows with its speed about
/// its centre, so at first its lower end reaches back toward the floor it touches faster than its centre leaves it. Met
/// as an impact, that touch was collided with at no speed, left at the 1 mm/s bounce floor, the wall met again at
/// 3.5 mm/s and the slide started from still once more (the bounce floor's speed dropped under the slide speed): six
/// events every 0.38 ms, and the body never got away (soak world cgvcUc-pcJ92, lagging for good after a 10 s step).
/// </summary>
public class SlideAwayStretchTests
{
    // The soak world's box walls at the origin: wall x = 0 (normal +x), floor y = 0 (normal +y), gravity
    // (-9.80665, 0.25619, 0): the wall is pressed by 9.80665, the floor pulled off by 0.25619. A frictionless triangular
    // prism (circumradius 0.046 m, half length 0.0417 m, restitution ~0, stretch rate 1, s_max 1.016), its axis along y
    // (turned -90 degrees about z), thrown down along the wall at 4 m/s from 0.5 m: it meets the wall, slides down it,
    // squashes on the floor (3.9 m/s), leaves it at the bounce floor, meets the wall at 3.5 mm/s and slides from still up
    // the wall at a = 0.25619 m/s^2. At t = 2 s it is still sliding, at v = a (2 - t0) from the slide's start t0, risen
    // v^2 / 2a from where it started, with a few events a step, and it keeps up with the world.
    [Test]
    public void Slide_LeavesTheFloorBehindIt_WhenItsStretchGrowsBackTowardIt()
    {
        const float radius = 0.04597701f, halfLength = 0.041666668f, a = 0.25619015f, wall = 0.028089888f, side = 5.4656973f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(-9.806655f, a, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(new Vector3(-wall, 0f, 0f), new Vector3(wall, side, 1f)));
        scene.Add(ColliderDef.Box(new Vector3(5.4095173f, -wall, 0f), new Vector3(side, wall, 1f)));
        var style = new CartoonStyle(7.748e-14f, 1.016129f, 0.0625f, 1f, 3.4583333f, 0.8904815f).WithFriction(0f);
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(radius, halfLength, 3),
            Position = new Vector3(radius + 1e-4f, 0.5f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -MathF.PI / 2f),
            Velocity = new Vector3(0f, -4f, 0f),
            Style = style,
        });

        int most = 0;
        double slideStart = double.NaN;
        float startY = float.NaN;
        double deepest = scene.StepAndWatch(body, 1f / 60f, 120, _ =>
        {
            most = Math.Max(most, scene.World.Events.Length);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.SlideStarted)
                {
                    slideStart = e.Time;
                    startY = e.Point.Y;
                }
            }
        });

        Assert.That(scene.World.IsLagging(body), Is.False, "keeps up with the world");
        Assert.That(most, Is.LessThanOrEqualTo(6), "a few events a step");
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Slide), "sliding up the wall");
        Assert.That(slideStart, Is.InRange(0.3, 0.5), "from the zero-speed contact after the floor");
        BodyMotion m = scene.World.GetMotion(body);
        float v = a * (float)(2.0 - slideStart);
        Assert.That(m.Velocity.X, Is.EqualTo(0f).Within(1e-6f), "along the wall");
        Assert.That(m.Velocity.Y, Is.EqualTo(v).Within(2e-5f), "v = a (t - t0)");
        Assert.That(m.Center.Y - startY, Is.EqualTo(v * v / (2f * a)).Within(2e-5f), "risen v^2 / 2a");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }
}
