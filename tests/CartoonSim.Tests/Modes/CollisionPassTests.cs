using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.FreeFlight;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// A colliding body whose step holds none of its own events and that has no second surface to look for (its primary
/// collider is the only one in its reach) is stepped by the collision pass (the pose capture and the collision pose at the step's
/// end) instead of the per-body event loop. It must give the per-body path's bits through impacts, maximum squashes and
/// take-offs, on one worker and on two; in a world with other colliders, only for collisions proved to have none of
/// them in reach of their whole motion (the proof voided by any change of the world).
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
    public void CollisionPass_StepsCollisionsWithThePerBodyBits_WhenASecondColliderIsOutOfTheirReach()
    {
        // A far wall is a second surface every colliding body would look for in every step: proved out of the reach of
        // each collision's motion once per window of up to 16 steps, it leaves the collisions to the pass.
        (CartoonWorld pass, List<BodyId> a) = Drop(seed: 3, farWall: true);
        (CartoonWorld perBody, List<BodyId> b) = Drop(seed: 3, farWall: true);
        perBody.CollisionPass = false;
        for (int step = 0; step < 240; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        Assert.That(perBody.QuietCollisionCount, Is.Zero);
        Assert.That(pass.QuietCollisionCount, Is.GreaterThan(300 * 100), "bodies stepped by the collision pass");
        // A proof covers up to 16 steps (to the collision's end at most), not one.
        Assert.That(pass.ReachProofsMade, Is.LessThan(pass.QuietCollisionCount / 8));
    }

    [Test]
    public void CollisionPass_LeavesACollisionToThePerBodyPath_WhenAWallIsWithinItsSquash()
    {
        // A ball squashing on the floor 2 cm from a wall widens into it (a pending contact the per-body search queues):
        // the wall is within the reach of its collision, so no proof stands and the bits are the per-body path's.
        (CartoonWorld pass, List<BodyId> a) = Ball(wallGap: 0.02f);
        (CartoonWorld perBody, List<BodyId> b) = Ball(wallGap: 0.02f);
        perBody.CollisionPass = false;
        int queued = 0;
        for (int step = 0; step < 150; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
            queued += Count(pass, CartoonEventKind.ContactQueued);
        }

        Assert.That(queued, Is.EqualTo(1), "the wall queued once as the ball squashes into it");
        Assert.That(pass.QuietCollisionCount, Is.Zero);
    }

    [TestCase(false)]
    [TestCase(true)]
    public void ReachProof_IsVoided_WhenAColliderComesWithinAQuietCollisionsReach(bool kinematic)
    {
        // The ball squashes 2 m from the wall, in the pass, on a proof made at its first quiet step. Then a box is put
        // 1 cm beside it (added, or a far kinematic box moved there): the proof is void, the per-body search finds the
        // box as the ball widens, and both worlds queue it in the same step.
        (CartoonWorld pass, List<BodyId> a) = Ball(wallGap: 2f, kinematicBox: kinematic);
        (CartoonWorld perBody, List<BodyId> b) = Ball(wallGap: 2f, kinematicBox: kinematic);
        perBody.CollisionPass = false;
        int step = 0;
        while (pass.GetMode(a[0]) != BodyMode.Collision)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step++, Dt);
        }

        // Two quiet steps: the proof is made and used.
        FreePassTests.StepBoth(pass, a, perBody, b, step++, Dt);
        FreePassTests.StepBoth(pass, a, perBody, b, step++, Dt);
        Assert.That(pass.QuietCollisionCount, Is.EqualTo(2));
        Assert.That(pass.ReachProofsMade, Is.EqualTo(1));
        // Beside the ball (its centre at x = 0), its near face 1 cm past the widening ball's side now: touched within the
        // proof's window, which a stale proof would not have searched.
        float side = (float)-pass.CollisionExtentAlong(a[0], -Vector3.UnitX, pass.Time);
        Assert.That(side, Is.GreaterThan(0.4f).And.LessThan(0.5f), "the side of the ball, still narrowed by its stretch at impact");
        var near = new Vector3(side + 0.01f + 0.5f, 0.5f, 0f);
        foreach (CartoonWorld world in new[] { pass, perBody })
        {
            if (kinematic)
            {
                world.MoveKinematic(KinematicBox(world), near);
            }
            else
            {
                world.AddCollider(ColliderDef.Box(near, new Vector3(0.5f, 0.5f, 2f)));
            }
        }

        int queued = 0;
        for (int end = step + 90; step < end; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
            queued += Count(pass, CartoonEventKind.ContactQueued);
        }

        Assert.That(queued, Is.GreaterThan(0), "the box queued as the ball squashes into it (a stale proof would miss it)");
    }

    [Test]
    public void ReachProofs_LeaveEveryStepBitIdentical_OverRandomWorlds()
    {
        // Random worlds (walls, blocks, kinematic colliders, colliders and bodies added and moved between steps): the
        // collision pass on reach proofs against the per-body path for every collision of a world with a second collider.
        long quiet = 0;
        var gate = new object();
        PropertySeeds.Sample(WorldGen.World(), spec =>
        {
            var withProofs = new List<ulong>();
            var without = new List<ulong>();
            long count = 0, last = 0;
            WorldRun.Run(spec, afterStep: (w, step, bodies) =>
            {
                withProofs.Add(w.ComputeStateHash());
                count += w.ColliderCount > 1 ? w.QuietCollisionCount - last : 0;
                last = w.QuietCollisionCount;
            });
            WorldRun.Run(spec, afterStep: (w, step, bodies) => without.Add(w.ComputeStateHash()), setup: w => w.ReachProofs = false);
            for (int k = 0; k < Math.Min(withProofs.Count, without.Count); k++)
            {
                if (withProofs[k] != without[k])
                {
                    throw new InvalidOperationException($"state hash differs after step {k}\n{spec}");
                }
            }

            if (withProofs.Count != without.Count)
            {
                throw new InvalidOperationException($"{withProofs.Count} against {without.Count} steps\n{spec}");
            }

            lock (gate)
            {
                quiet += count;
            }
        }, 40, s => s.ToString());

        TestContext.Out.WriteLine($"the collision pass stepped {quiet} collisions in worlds of several colliders");
        Assert.That(quiet, Is.GreaterThan(0), "collisions stepped by the pass in worlds of several colliders");
    }

    private static int Count(CartoonWorld world, CartoonEventKind kind)
    {
        int n = 0;
        foreach (CartoonEvent e in world.Events)
        {
            n += e.Kind == kind ? 1 : 0;
        }

        return n;
    }

    private static ColliderId KinematicBox(CartoonWorld world)
    {
        foreach (ColliderId c in world.Colliders)
        {
            if (world.GetColliderUserTag(c) == 7)
            {
                return c;
            }
        }

        throw new InvalidOperationException("no kinematic box");
    }

    /// <summary>
    /// A 0.5 m ball dropped from rest 3 m above the floor at x = 0 (k_sq 0.05, restitution 1: a squash of about a second
    /// that widens it by some 10 cm), beside a wall at x = 0.5 + <paramref name="wallGap"/>; with
    /// <paramref name="kinematicBox"/> a kinematic box (user tag 7) 50 m away too, behind the wall.
    /// </summary>
    private static (CartoonWorld World, List<BodyId> Bodies) Ball(float wallGap, bool kinematicBox = false)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.5f + wallGap, 0f, 0f)));
        if (kinematicBox)
        {
            ColliderDef box = ColliderDef.Box(new Vector3(50f, 0.5f, 0f), new Vector3(0.5f, 0.5f, 2f));
            box.IsKinematic = true;
            box.UserTag = 7;
            world.AddCollider(box);
        }

        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f).WithRates(CartoonStyle.Figure1.StretchRate, 0.05f);
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0f, 3.5f, 0f), Style = style });
        return (world, [ball]);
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
