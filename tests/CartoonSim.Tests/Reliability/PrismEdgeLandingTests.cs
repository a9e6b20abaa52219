using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>7J9v9IUaEY_2</c> (3D, 96 km out): a small triangular prism thrown along z falls with its axis
/// turned onto its velocity and lands on the edge of its lower cap, the edge lying along x and level to round-off. The
/// floor's support point picked one end of the edge or the other with the sign of the pose's 1e-7 noise (x = centre
/// +- 1.2 cm), which differed between 30 and 60 Hz, and the squash turned the prism about that end: after the take-off
/// the centres were 1.2 mm apart. A prism's edge seen head-on now touches at its middle.
/// </summary>
public class PrismEdgeLandingTests
{
    private static readonly Vector3 Offset = new(95588.016f, 0f, -13889.866f);

    private static Double3 CenterAt(int rate, float seconds)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Volume });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Offset + new Vector3(0f, -3.6f, 0f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.015873017f, 0.04761905f, 3),
            Position = Offset + new Vector3(-1.37858f, -2.1422412f, 0f),
            Velocity = new Vector3(0f, 0f, 1.2374306f),
            Style = new CartoonStyle(0.5f, 2f, 0.2f, 0.1f, 1f, 0.5f),
        });

        int frames = (int)System.MathF.Round(seconds * rate);
        for (int f = 0; f < frames; f++)
        {
            world.Step(1f / rate);
        }

        return world.ExactCenter(body);
    }

    [Test]
    public void PrismLandingOnItsCapEdge_LeavesTheFloorAtTheSameCentre_AtEveryStepLength_WhenFarFromTheOrigin()
    {
        // It lands at 0.533 s at 5.2 m/s and takes off at 0.597 s; at 2/3 s it is in free flight. Both runs play the same
        // collision about the edge's middle: the centres agree to the round-off of the 96 km coordinates (1e-5 m).
        // (Before: 1.2 mm apart along x, the turn made about opposite ends of the edge.)
        Double3 slow = CenterAt(30, 2f / 3f);
        Double3 fast = CenterAt(60, 2f / 3f);
        Assert.That((slow - fast).Length(), Is.LessThan(1e-4), $"30 Hz {slow} vs 60 Hz {fast}");
    }
}
