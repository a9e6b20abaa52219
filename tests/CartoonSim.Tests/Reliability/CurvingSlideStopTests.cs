using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide whose path curves (gravity across its motion) refreshes friction's direction on the global 1/60 s grid, so a
/// segment ran to the next grid time even where friction had taken the body's speed along it before then: friction
/// then pushed the body back, and a slide that reached the grid moving faster than the slide speed each time never
/// stopped. On a level support, round-off in the normal made a straight slide "curve" so: a box picked up by a moving
/// platform went on sliding between 5.7 cm/s behind it and 2.4 cm/s ahead of it for ever (random stack
/// <c>0000c3-Xy17y</c> of <c>StackProperties</c>). A curving segment now also ends where its speed along its start
/// direction runs out (docs/model.md, "Decision (a curving slide's stop)").
/// </summary>
public class CurvingSlideStopTests
{
    [TestCase(0.30f)]
    [TestCase(0.23f)]
    public void CurvingSlide_ComesToRest_WhenFrictionTakesItsSpeedBetweenGridTimes(float speed)
    {
        // A box grazes a floor tilted 2e-4 rad about x (gravity across its motion along x: 1.96 mm/s² along z, far
        // inside friction's hold) and slides at once at `speed` with friction 0.5: it must stop after
        // v / (mu g cos) = speed / 4.905 s, having slid v² / (2 mu g cos) = speed² / 9.81 m along x (the 1.96 mm/s²
        // across adds at most 0.5 · 1.96e-3 · 0.0612² = 3.7e-6 m), and then rest for good.
        const float Tilt = 2e-4f;
        var world = new CartoonWorld(new WorldDef());
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, MathF.Cos(Tilt), MathF.Sin(Tilt)), Vector3.Zero));
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.2f)),
            Position = new Vector3(0f, 0.2f + 1e-4f, 0f),
            Velocity = new Vector3(speed, -0.005f, 0f),
            Style = CartoonStyle.Figure1,
        });

        double slideStart = double.NaN, restTime = double.NaN;
        Vector3 startCenter = default, restCenter = default;
        int slides = 0;
        for (int k = 0; k < 120; k++)
        {
            Vector3 before = world.GetPose(box).Center;
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.SlideStarted)
                {
                    slides++;
                    slideStart = e.Time;
                    startCenter = world.GetPose(box, e.Time).Center;
                }
                else if (e.Kind == CartoonEventKind.CameToRest)
                {
                    restTime = e.Time;
                    restCenter = world.GetPose(box).Center;
                }
            }

            if (!double.IsNaN(restTime) && k > 60)
            {
                Assert.That(world.GetMode(box), Is.EqualTo(BodyMode.Rest), $"step {k}");
                Assert.That(world.GetPose(box).Center, Is.EqualTo(before), $"moved in step {k}");
            }
        }

        float decel = 0.5f * 9.81f * MathF.Cos(Tilt);
        Assert.That(slides, Is.EqualTo(1), "slides started");
        Assert.That(world.GetMode(box), Is.EqualTo(BodyMode.Rest), "mode after 2 s");
        Assert.That(restTime - slideStart, Is.EqualTo(speed / decel).Within(1e-5), "the slide's duration (s)");
        Assert.That(restCenter.X - startCenter.X, Is.EqualTo(speed * speed / (2f * decel)).Within(1e-5f), "the slide's length along x (m)");
        Assert.That(MathF.Abs(restCenter.Z - startCenter.Z), Is.LessThan(1e-5f), "its drift across (m)");
    }
}
