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

    [TestCase(DeformationMode.Volume)]
    [TestCase(DeformationMode.Planar)]
    public void StraightLanes_GiveTheScalarPosesBits_ForEveryShape(DeformationMode deformation)
    {
        // Head-on bounces of spheres, boxes and analytic cylinders are posed eight at a time in vector lanes; prisms,
        // hulls and the tilted (turning) bodies are posed one by one. Both against the same pass posing every body one by
        // one, and against the per-body path.
        (CartoonWorld lanes, List<BodyId> a) = Drop(seed: 4, count: 400, deformation: deformation, allShapes: true);
        (CartoonWorld scalar, List<BodyId> b) = Drop(seed: 4, count: 400, deformation: deformation, allShapes: true);
        (CartoonWorld perBody, List<BodyId> c) = Drop(seed: 4, count: 400, deformation: deformation, allShapes: true);
        scalar.StraightLanes = false;
        perBody.CollisionPass = false;
        for (int step = 0; step < 360; step++)
        {
            FreePassTests.StepBoth(lanes, a, scalar, b, step, Dt);
            perBody.Step(Dt);
            Assert.That(perBody.ComputeStateHash(), Is.EqualTo(lanes.ComputeStateHash()), $"state hash after step {step}");
        }

        Assert.That(scalar.LanePoseCount, Is.Zero);
        Assert.That(lanes.LanePoseCount, Is.GreaterThan(400 * 100), "straight poses in vector lanes");
        Assert.That(lanes.QuietCollisionCount, Is.GreaterThan(lanes.LanePoseCount), "quiet collisions posed one by one (prisms, hulls, turns)");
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

    private static readonly Vector3[] Tetrahedron = [new(0.5f, 0f, 0f), new(-0.3f, 0.4f, 0f), new(-0.3f, -0.2f, 0.35f), new(-0.3f, -0.2f, -0.35f)];

    /// <summary>
    /// <paramref name="count"/> bodies (spheres, boxes and cylinders; with <paramref name="allShapes"/> also a smaller
    /// sphere, a six-sided prism and a tetrahedral hull) in <paramref name="deformation"/> dropped from rest, 1-5 m up, on a grid over a floor,
    /// restitution 1, rest speed 0 and a slow squash (k_sq 0.05) so each collision lasts about a second; some tilted, so
    /// their collisions turn (about z in a planar world). With <paramref name="farWall"/> a wall 1 km away as well.
    /// </summary>
    private static (CartoonWorld World, List<BodyId> Bodies) Drop(int seed, int count = 300, int workers = 1, bool farWall = false, DeformationMode deformation = DeformationMode.Volume, bool allShapes = false)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyCapacity = count, WorkerCount = workers, Deformation = deformation });
        world.AddCollider(ColliderDef.Floor());
        if (farWall)
        {
            world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1000f, 0f, 0f)));
        }

        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f).WithRates(CartoonStyle.Figure1.StretchRate, 0.05f);
        ShapeDef[] shapes = allShapes
            ? [ShapeDef.Sphere(0.5f), ShapeDef.Box(new Vector3(0.5f, 0.4f, 0.4f)), ShapeDef.Cylinder(0.4f, 0.5f), ShapeDef.Sphere(0.3f), ShapeDef.Cylinder(0.4f, 0.3f, sides: 6), ShapeDef.ConvexHull(Tetrahedron)]
            : [ShapeDef.Sphere(0.5f), ShapeDef.Box(new Vector3(0.5f, 0.4f, 0.4f)), ShapeDef.Cylinder(0.4f, 0.5f)];
        var random = new Random(seed);
        int side = (int)Math.Ceiling(Math.Sqrt(count));
        var bodies = new List<BodyId>();
        for (int i = 0; i < count; i++)
        {
            var position = new Vector3(1.5f * (i % side), 1f + 4f * random.NextSingle(), 1.5f * (i / side));
            // (A planar world's bodies turn about z only.)
            // Upright (the principal axis vertical: head-on bounces), turned about the vertical at random in space.
            Quaternion upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
            if (allShapes && deformation == DeformationMode.Volume)
            {
                upright = Quaternion.CreateFromAxisAngle(Vector3.UnitY, 2f * MathF.PI * random.NextSingle()) * upright;
            }

            Quaternion orientation = i % 4 != 0 ? upright
                : deformation == DeformationMode.Planar ? Quaternion.CreateFromAxisAngle(Vector3.UnitZ, (MathF.PI / 2f) + (0.5f * random.NextSingle()))
                : Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(random.NextSingle(), 0.2f, random.NextSingle())), 0.5f * random.NextSingle());
            bodies.Add(world.CreateBody(new BodyDef { Shape = shapes[i % shapes.Length], Position = position, Orientation = orientation, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        return (world, bodies);
    }
}
