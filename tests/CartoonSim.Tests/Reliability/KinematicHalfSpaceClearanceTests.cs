using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A free body's clearance (what hands it to the free pass, which runs no time-of-impact search) used to skip every
/// kinematic half-space, counting on the steps it moves to check the bodies near it: a kinematic floor at rest was
/// seen by nothing, so balls dropped onto it flew through it (the deepest centre 1.7 m below the plane).
/// </summary>
public class KinematicHalfSpaceClearanceTests
{
    [Test]
    public void Balls_BounceOnAKinematicFloor_AtRest()
    {
        (CartoonWorld world, List<BodyId> balls) = BallsOver(kinematicFloor: true);
        float lowest = LowestCentre(world, balls, 600, null, default);
        // A 0.5 m ball squashes to s_min = 0.5 of Figure 1: its centre stays at least 0.25 m above the floor.
        Assert.That(lowest, Is.GreaterThan(0.25f - 1e-3f));
    }

    [Test]
    public void Balls_BounceOnAKinematicFloor_ThatRisesAndStops()
    {
        (CartoonWorld world, List<BodyId> balls) = BallsOver(kinematicFloor: true);
        ColliderId floor = default;
        foreach (ColliderId c in world.Colliders)
        {
            floor = c;
        }

        // Rises 0.5 m in its first second, then stands: the clearances drawn while it moved must see where it stopped.
        float lowest = LowestCentre(world, balls, 600, step => world.SetKinematicVelocity(floor, step < 60 ? new Vector3(0f, 0.5f, 0f) : Vector3.Zero, Vector3.Zero), floor);
        Assert.That(world.GetColliderPose(floor).Position.Y, Is.EqualTo(0.5f).Within(1e-4f));
        Assert.That(lowest, Is.GreaterThan(0.25f - 1e-3f));
    }

    [Test]
    public void Balls_BounceTheSame_OnAKinematicFloorAtRest_AsOnAStaticOne()
    {
        // At rest a kinematic floor is a floor: the same impacts to round-off (a static one takes no kinematic path).
        (CartoonWorld kinematic, List<BodyId> a) = BallsOver(kinematicFloor: true);
        (CartoonWorld fixedFloor, List<BodyId> b) = BallsOver(kinematicFloor: false);
        for (int step = 0; step < 300; step++)
        {
            kinematic.Step(1f / 60f);
            fixedFloor.Step(1f / 60f);
        }

        for (int k = 0; k < a.Count; k++)
        {
            Assert.That(Vector3.Distance(kinematic.GetMotion(a[k]).Center, fixedFloor.GetMotion(b[k]).Center), Is.LessThan(1e-3f), $"ball {k}");
        }
    }

    private static (CartoonWorld World, List<BodyId> Balls) BallsOver(bool kinematicFloor)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderDef floor = ColliderDef.Floor(0f);
        floor.IsKinematic = kinematicFloor;
        world.AddCollider(floor);
        var balls = new List<BodyId>();
        for (int i = 0; i < 20; i++)
        {
            balls.Add(world.CreateBody(new BodyDef
            {
                Shape = ShapeDef.Sphere(0.5f),
                Position = new Vector3(2f * i, 3f + 0.7f * i, 0f),
                Velocity = new Vector3(0f, -1f * i, 0f),
                Style = CartoonStyle.Figure1,
                Filter = new CollisionFilter(1u, uint.MaxValue, -1),
            }));
        }

        return (world, balls);
    }

    /// <summary>The lowest any ball's centre comes above the floor's plane (<paramref name="floor"/>'s height, or 0 without it) over the steps.</summary>
    private static float LowestCentre(CartoonWorld world, List<BodyId> balls, int steps, System.Action<int>? beforeStep, ColliderId floor)
    {
        float lowest = float.MaxValue;
        for (int step = 0; step < steps; step++)
        {
            beforeStep?.Invoke(step);
            world.Step(1f / 60f);
            float plane = floor.IsNull ? 0f : world.GetColliderPose(floor).Position.Y;
            foreach (BodyId b in balls)
            {
                lowest = System.MathF.Min(lowest, world.GetMotion(b).Center.Y - plane);
            }
        }

        return lowest;
    }
}
