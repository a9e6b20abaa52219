using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A rigid body whose collision turn the slot rule cuts whole plays a collision of no length: no squash, no turn. It
/// leaves with its axis where it met the surface, off its new velocity, and its free path turned the axis onto that
/// velocity at the first instant, unchecked, into the second surface of the slot. Such a take-off now turns the axis as
/// far as keeps the body clear, and holds it when cut (model.md, "the turn at a change of mode").
/// </summary>
public class NothingPlayedTakeOffTests
{
    // Soak world 5QLDu41qBUk1 (planar): a rigid cylinder (0.58 m across, 0.22 m along its near-vertical axis) between a
    // thin box's right side (normal (1, 0)) and a hull's underside above it (normal (-0.535, -0.845)), falling out of the
    // wedge at (0.0051, -0.0241) m/s: leaving the box at 5.1 mm/s and the hull at -0.535 x 0.0051 + 0.845 x 0.0241 =
    // 17.6 mm/s. Traced: from t = 1.73676 s it met the box and the hull alternately at that one instant (each collision
    // of no length, the velocity unchanged: both contacts leaving), 86 collisions a step until the budget ran out, every
    // step from step 53 to the end (258 events a step), lagging for ever.
    [Test]
    public void RigidCylinderInAWedge_FallsOutOfIt_WhenItsCollisionsPlayNothing()
    {
        int mostEvents = 0;
        bool lagsAtEnd = false;
        WorldGen.World().Sample(spec =>
        {
            WorldRun.Run(spec, 1, (w, step, bodies) =>
            {
                int count = 0;
                foreach (CartoonEvent e in w.Events)
                {
                    if (e.Body == bodies[0])
                    {
                        count++;
                    }
                }

                if (step > 52)
                {
                    mostEvents = System.Math.Max(mostEvents, count);
                }
                lagsAtEnd = w.IsValid(bodies[0]) && w.IsLagging(bodies[0]);
            });
            return true;
        }, seed: "5QLDu41qBUk1", iter: 1, threads: 1);

        Assert.Multiple(() =>
        {
            // Fallen out of the wedge in step 52 (24 collisions 0.2 to 0.3 ms apart there), it has a few events a step after;
            // the loop made 258 a step (86 collisions).
            Assert.That(mostEvents, Is.LessThan(10), "the cylinder's events in its busiest step after step 52");
            Assert.That(lagsAtEnd, Is.False, "the cylinder caught up with world time");
        });
    }
}
