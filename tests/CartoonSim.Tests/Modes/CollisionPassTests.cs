using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.FreeFlight;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// A colliding body whose step holds none of its own events and that has no second surface to look for (its primary
/// collider is the only one) is stepped by the collision pass (the pose capture and the collision pose at the step's
/// end) instead of the per-body event loop. It must give the per-body path's bits through impacts, maximum squashes and
/// take-offs, on one worker and on two, and stay out of worlds with a second collider.
/// </summary>
public class CollisionPassTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void CollisionPass_GivesThePerBodyStepsBits_ThroughLongSquashesOnAFloor()
    {
        (CartoonWorld pass, List<BodyId> a) = Drop(seed: 1);
        (CartoonWorld perBody, List<BodyId> b) = Drop(seed: 1);
        perBody.CollisionPass = false;
        int ends = 0;
        for (int step = 0; step < 600; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
            foreach (CartoonEvent e in pass.Events)
            {
                ends += e.Kind == CartoonEventKind.TakeOff ? 1 : 0;
            }
        }

        Assert.That(perBody.QuietCollisionCount, Is.Zero);
        // 300 bodies, most of them squashing at any step after the first landing (k_sq 0.05: about a second a squash).
        Assert.That(pass.QuietCollisionCount, Is.GreaterThan(300 * 300), "bodies stepped by the collision pass");
        Assert.That(ends, Is.GreaterThan(200), "take-offs (the pass hands each collision back before its end)");
    }

    [Test]
    public void CollisionPass_GivesTheSameBits_OnOneAndTwoWorkers()
    {
        (CartoonWorld one, List<BodyId> a) = Drop(seed: 2, count: 1100);
        (CartoonWorld two, List<BodyId> b) = Drop(seed: 2, count: 1100, workers: 2);
        for (int step = 0; step < 300; step++)
        {
            FreePassTests.StepBoth(one, a, two, b, step, Dt);
        }

        Assert.That(two.LastLaneCount, Is.EqualTo(2));
        Assert.That(two.QuietCollisionCount, Is.GreaterThan(1100 * 100), "bodies stepped by the collision pass on two workers");
    }

    [Test]
    public void CollisionPass_StepsNoBody_WhenASecondColliderIsThere()
    {
        // A far wall is a second surface every colliding body must look for (its search is culled, but it is the
        // per-body path's): the pass is not taken, and the bits are the per-body path's.
        (CartoonWorld pass, List<BodyId> a) = Drop(seed: 3, farWall: true);
        (CartoonWorld perBody, List<BodyId> b) = Drop(seed: 3, farWall: true);
        perBody.CollisionPass = false;
        for (int step = 0; step < 240; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        Assert.That(pass.QuietCollisionCount, Is.Zero);
    }

    /// <summary>
    /// <paramref name="count"/> bodies (spheres, boxes and cylinders) dropped from rest, 1-5 m up, on a grid over a floor,
    /// restitution 1, rest speed 0 and a slow squash (k_sq 0.05) so each collision lasts about a second; some tilted, so
    /// their collisions turn. With <paramref name="farWall"/> a wall 1 km away as well.
    /// </summary>
    private static (CartoonWorld World, List<BodyId> Bodies) Drop(int seed, int count = 300, int workers = 1, bool farWall = false)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyCapacity = count, WorkerCount = workers });
        world.AddCollider(ColliderDef.Floor());
        if (farWall)
        {
            world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1000f, 0f, 0f)));
        }

        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f).WithRates(CartoonStyle.Figure1.StretchRate, 0.05f);
        ShapeDef[] shapes = [ShapeDef.Sphere(0.5f), ShapeDef.Box(new Vector3(0.5f, 0.4f, 0.4f)), ShapeDef.Cylinder(0.4f, 0.5f)];
        var random = new Random(seed);
        int side = (int)Math.Ceiling(Math.Sqrt(count));
        var bodies = new List<BodyId>();
        for (int i = 0; i < count; i++)
        {
            var position = new Vector3(1.5f * (i % side), 1f + 4f * random.NextSingle(), 1.5f * (i / side));
            Quaternion orientation = i % 4 == 0
                ? Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(random.NextSingle(), 0.2f, random.NextSingle())), 0.5f * random.NextSingle())
                : Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
            bodies.Add(world.CreateBody(new BodyDef { Shape = shapes[i % shapes.Length], Position = position, Orientation = orientation, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        return (world, bodies);
    }
}
