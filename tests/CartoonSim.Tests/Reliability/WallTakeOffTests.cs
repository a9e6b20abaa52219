using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 10: a ball thrown at a vertical wall under gravity leaves it at r times its normal speed, with its height kept
/// through the collision. The turn about the contact point used to carry a ball that climbs along the wall up by up to
/// its radius (0.49 m for a 0.5 m ball), with gravity off; the energy correction paid that climb out of the take-off
/// speed, and the ball left at the bounce floor's 1 mm/s, hugging the wall (in the 1,000-ball box, 2 balls at 3 s, 86
/// at 30 s).
/// </summary>
public class WallTakeOffTests
{
    private const float G = 9.81f;

    /// <summary>The normal speed of every throw (m/s): the ball comes in at (-1.6, vy, 0) against the wall x = -10.</summary>
    private const float NormalSpeed = 1.6f;

    private static double EnergyHeight(BodyMotion m) => m.Center.Y + m.Velocity.LengthSquared() / (2.0 * G);

    private sealed record Bounce(BodyMotion Before, BodyMotion After, List<Vector3> CentresInCollision);

    /// <summary>Steps a 0.5 m ball thrown from (-8, 20, 0) at 1/600 s until its first collision ends.</summary>
    private static Bounce Throw(ColliderDef surface, Vector3 position, Vector3 velocity, float restitution)
    {
        var world = new CartoonWorld(new WorldDef());
        world.AddCollider(surface);
        BodyId ball = world.CreateBody(new BodyDef { Position = position, Velocity = velocity, Style = CartoonStyle.Figure1.WithRestitution(restitution).WithRestSpeed(0f) });
        BodyMotion before = world.GetMotion(ball);
        var centres = new List<Vector3>();
        for (int k = 0; k < 6000; k++)
        {
            BodyMotion last = world.GetMotion(ball);
            BodyMode lastMode = world.GetMode(ball);
            world.Step(1f / 600f);
            BodyMode mode = world.GetMode(ball);
            if (mode == BodyMode.Collision)
            {
                if (lastMode == BodyMode.FreeSpace)
                {
                    before = last;
                }

                centres.Add(world.GetMotion(ball).Center);
            }
            else if (lastMode == BodyMode.Collision)
            {
                Assert.That(mode, Is.EqualTo(BodyMode.FreeSpace), "a wall never holds a body");
                return new Bounce(before, world.GetMotion(ball), centres);
            }
        }

        throw new AssertionException("the ball never took off");
    }

    private static Bounce WallThrow(float vy, float restitution) =>
        Throw(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-10f, 0f, 0f)), new Vector3(-8f, 20f, 0f), new Vector3(-NormalSpeed, vy, 0f), restitution);

    [TestCase(12f, 1f)]
    [TestCase(12f, 0.5f)]
    [TestCase(-3f, 1f)]
    [TestCase(-3f, 0.5f)]
    public void WallHit_LeavesAtRestitutionTimesItsNormalSpeed_WhetherTheBallClimbsOrFalls(float vy, float restitution)
    {
        // vy = 12: still climbing at the wall (about 2.8 m/s up at t = 0.94 s); vy = -3: falling. Before the fix the
        // climbing throw left at 0.001 m/s (its centre rose 0.49 m while it turned).
        Bounce b = WallThrow(vy, restitution);
        TestContext.Out.WriteLine($"in {b.Before.Velocity}, out {b.After.Velocity}");
        Assert.That(b.Before.Velocity.X, Is.EqualTo(-NormalSpeed).Within(1e-6f));
        // Free flight keeps the normal speed exactly; 1e-5 m/s is float rounding of the take-off velocity.
        Assert.That(b.After.Velocity.X, Is.EqualTo(restitution * NormalSpeed).Within(1e-5f));
    }

    [TestCase(12f, 1f)]
    [TestCase(12f, 0.5f)]
    [TestCase(-3f, 1f)]
    [TestCase(-3f, 0.5f)]
    public void WallHit_LosesExactlyTheNormalEnergyTheRestitutionTakes(float vy, float restitution)
    {
        // Height kept and the speed along the wall kept (gravity is off in the collision): the energy per unit mass, as a
        // height, drops by (1 - r^2) v_n^2 / 2g: 0 for r = 1, 0.75 * 2.56 / 19.62 = 0.09786 m for r = 0.5.
        Bounce b = WallThrow(vy, restitution);
        double before = EnergyHeight(b.Before), after = EnergyHeight(b.After);
        double expectedLoss = (1.0 - restitution * restitution) * NormalSpeed * NormalSpeed / (2.0 * G);
        TestContext.Out.WriteLine($"energy height before {before:F5} m, after {after:F5} m, loss {before - after:F5} m (expected {expectedLoss:F5})");
        // 1e-4 m: float rounding of the centre (near y = 20, ~2e-6 m) and of the take-off velocity.
        Assert.That(before - after, Is.EqualTo(expectedLoss).Within(1e-4));
        Assert.That(after, Is.LessThanOrEqualTo(before + 1e-4));
    }

    [TestCase(12f)]
    [TestCase(-3f)]
    public void WallHit_HoldsTheCentreAtItsImpactHeight_WhileTheBallTurns(float vy)
    {
        Bounce b = WallThrow(vy, 1f);
        Assert.That(b.CentresInCollision, Has.Count.GreaterThan(10));
        float y0 = b.CentresInCollision[0].Y;
        foreach (Vector3 c in b.CentresInCollision)
        {
            Assert.That(c.Y, Is.EqualTo(y0).Within(1e-5f));
        }
    }

    [Test]
    public void FloorHit_StillCarriesTheCentreAlongTheFloor_WhileTheBallTurns()
    {
        // The level rule is for walls and ceilings only: on a floor the turn about the contact point moves the centre
        // along it as the paper's (here some centimetres in +x; it was so before).
        Bounce b = Throw(ColliderDef.Floor(), new Vector3(0f, 2f, 0f), new Vector3(4f, -3f, 0f), 1f);
        float dx = b.CentresInCollision[^1].X - b.CentresInCollision[0].X;
        TestContext.Out.WriteLine($"centre moved {dx:F4} m along the floor in the collision");
        Assert.That(MathF.Abs(dx), Is.GreaterThan(0.01f));
    }
}
