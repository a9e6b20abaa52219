using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>The body-pair broadphase (a sweep along x) and a body whose state is not finite (a defect no public call can make).</summary>
[TestFixture]
public sealed class BodyPairSweepTests
{
    private const float Dt = 1f / 60f;

    private static CartoonWorld ZeroG() =>
        new(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = 64, EventCapacity = 1024, BodyContacts = true });

    private static BodyId Ball(CartoonWorld w, Vector3 p, Vector3 v) =>
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = p, Velocity = v, Style = CartoonStyle.Figure1.WithRestitution(1f), Density = 1f });

    [Test]
    public void PairSweep_FindsTheContactOfTwoBodies_WhenABodyBetweenThemInTheOrderHasNaNBounds()
    {
        var w = ZeroG();
        // The NaN body is made on purpose here: Debug builds' finite-state checks would fail the step on it before the
        // sweep's outcome could be seen.
        w.ChecksFiniteState = false;
        BodyId a = Ball(w, new Vector3(-3f, 0f, 0f), new Vector3(2f, 0f, 0f));
        // Created between them, so that the sweep's order (slot order, then insertion-sorted) holds it between them: a NaN
        // key compares false both ways and used to cut the scan there, so a and b were never paired and passed through.
        BodyId broken = Ball(w, new Vector3(0f, 20f, 0f), Vector3.Zero);
        BodyId b = Ball(w, new Vector3(3f, 0f, 0f), new Vector3(-2f, 0f, 0f));
        w.SetVelocityUnchecked(broken, new Vector3(float.NaN, 0f, 0f));
        var impacts = new List<CartoonEvent>();
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body != broken)
                {
                    impacts.Add(e);
                }
            }

            Assert.That(w.SignedDistance(a, b), Is.GreaterThan(-1e-4f), $"step {k}");
        }

        // As with no third body (BodyContactTests.HeadOn_SwapsVelocities_WhenMassesAreEqualAndRestitutionIsOne): each ball
        // flies stretched along x by s = 1.4 / 1.2, the surfaces meet once the 6 m between the centres has closed to s at
        // 4 m/s, and equal masses with r = 1 swap velocities.
        Assert.That(impacts, Has.Count.EqualTo(2));
        Assert.That(impacts[0].Body, Is.EqualTo(a));
        Assert.That(impacts[0].OtherBody, Is.EqualTo(b));
        Assert.That(impacts[0].Time, Is.EqualTo((6.0 - 1.4 / 1.2) / 4.0).Within(1e-5));
        Assert.That(w.GetMotion(a).Velocity.X, Is.EqualTo(-2f).Within(1e-5f));
        Assert.That(w.GetMotion(b).Velocity.X, Is.EqualTo(2f).Within(1e-5f));
        Assert.That(w.FirstNonFiniteBody(), Is.EqualTo(broken));
    }

    [Test]
    public void FirstNonFiniteBody_NamesTheBody_WhenItsVelocityIsNaN()
    {
        var w = ZeroG();
        Ball(w, new Vector3(-3f, 0f, 0f), new Vector3(2f, 0f, 0f));
        BodyId broken = Ball(w, new Vector3(0f, 20f, 0f), Vector3.Zero);
        Ball(w, new Vector3(3f, 0f, 0f), new Vector3(-2f, 0f, 0f));
        Assert.That(w.FirstNonFiniteBody().IsNull, Is.True);
        w.SetVelocityUnchecked(broken, new Vector3(0f, float.NaN, 0f));
        Assert.That(w.FirstNonFiniteBody(), Is.EqualTo(broken));
    }
}
