using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A search that runs out of iterations reports the last instant it proved clear (a stall). The body resumes from
/// there within the same step, one event of its budget; only a stall that proves no time clear ends its step.
/// </summary>
public class StallResumeTests
{
    // Soak world arWkcKx1rHx2, cut down to its lagging body (3D, 9.6 km out, a closed 6.5 m box of box walls with three
    // boxes inside, gravity (5.34, 0, 2.80), 1/144 s steps with one 8.6 s step): a never-rest cylinder (s_min 0.067)
    // thrown at 11 m/s ends up in a 3.75 s collision with the +x wall, the +z wall queued, turning its axis end over end
    // in that crease while 1.49 mm from the -y wall (just outside the 1 mm hand-off reach), its gap there steady to 1e-7 m.
    // The pending search toward that wall ran out of its 4096 iterations 0.46 s on, every time; each stall ended the
    // body's step, so it made 0.46 s of the 8.6 s step, and the same each step after: still 2 s behind after the run.
    [Test]
    public void BodyWhosePendingSearchStalls_KeepsUpWithWorldTime_WhenEachStallProvesTimeClear()
    {
        var offset = new Vector3(0f, 9645.682f, 899.16364f);
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(5.338895f, 0f, 2.7997162f) });
        const float wall = 3.306352f, thick = 0.055555556f, span = 3.3619075f;
        world.AddCollider(ColliderDef.Box(new Vector3(-wall, 0f, 0f) + offset, new Vector3(thick, span, span), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(wall, 0f, 0f) + offset, new Vector3(thick, span, span), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -wall, 0f) + offset, new Vector3(span, thick, span), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, wall, 0f) + offset, new Vector3(span, thick, span), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 0f, -wall) + offset, new Vector3(span, span, thick), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 0f, wall) + offset, new Vector3(span, span, thick), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0.46873552f, 0f, 0.024907602f) + offset, new Vector3(0.67432684f, 0.12363789f, 0.31313783f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -1.3198235E-32f, -0.68956286f) + offset, new Vector3(0.7662592f, 0.66641325f, 0.76056373f), new Quaternion(0.4447797f, 0.14809553f, 0.10043713f, 0.87758255f)));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -1.5661453f, 1.0074762f) + offset, new Vector3(0.19980833f, 0.71572834f, 0.72239923f), new Quaternion(-0.9699614f, 0.24259049f, -0f, 0.018020565f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.20967741f, 0.27272728f),
            Position = new Vector3(0f, -0.14549075f, -1.0740299f) + offset,
            Velocity = new Vector3(-8.608003f, -7.319942f, 1.1229368f),
            Style = new CartoonStyle(0f, 2.7126436f, 0.06666667f, 0f, 2.7222223f, 8.114E-26f).WithNeverRest(true).WithFriction(8.411E-07f),
        });

        for (int k = 0; k < 37; k++)
        {
            world.Step(0.0069444445f);
        }

        world.Step(8.607204f);
        int lagging = world.IsLagging(body) ? 1 : 0;
        for (int k = 0; k < 3; k++)
        {
            world.Step(0.0069444445f);
            lagging += world.IsLagging(body) ? 1 : 0;
        }

        // Before, it lagged after all four steps.
        Assert.That(lagging, Is.EqualTo(0), "steps from the long one on that ended with the body behind world time");
        Assert.That(world.BodyClock(body), Is.EqualTo(world.Time));
    }
}
