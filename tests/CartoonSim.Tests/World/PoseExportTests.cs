using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

/// <summary>
/// Bulk pose export: every entry equals the per-body call for the same body (bit for bit for poses, == per element
/// for matrices), in the order of <see cref="CartoonWorld.Bodies"/>, over a world with every mode, destroyed slots and
/// both deformation modes.
/// </summary>
public class PoseExportTests
{
    /// <summary>
    /// Bodies in a closed box with a few tilted blocks (they fly, collide, rest and slide), or with no collider at all
    /// (every body free and clear after the first step, so whole blocks take the 16-wide path); every seventh of the
    /// first 200 bodies is destroyed, so slots have holes and the blocks around them take the per-body path.
    /// </summary>
    private static CartoonWorld Scene(DeformationMode deformation, bool box, int count = 700)
    {
        bool planar = deformation == DeformationMode.Planar;
        var world = new CartoonWorld(new WorldDef { Deformation = deformation, BodyCapacity = 16 });
        const float half = 12f;
        if (box)
        {
            AddBox(world, planar, half);
        }

        var random = new Random(3);
        ShapeDef[] shapes = [ShapeDef.Sphere(0.3f), ShapeDef.Box(new Vector3(0.3f, 0.2f, 0.25f)), ShapeDef.Cylinder(0.2f, 0.3f)];
        CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Soft, CartoonStyle.Stiff.WithRestSpeed(1f)];
        var created = new List<BodyId>();
        for (int i = 0; i < count; i++)
        {
            float z = planar ? 0f : random.NextSingle() * 20f - 10f;
            float vz = planar ? 0f : random.NextSingle() * 8f - 4f;
            created.Add(world.CreateBody(new BodyDef
            {
                Shape = shapes[i % shapes.Length],
                Position = new Vector3(random.NextSingle() * 20f - 10f, random.NextSingle() * 20f - 10f, z),
                Velocity = new Vector3(random.NextSingle() * 8f - 4f, random.NextSingle() * 8f - 4f, vz),
                Style = styles[i % styles.Length],
            }));
        }

        for (int i = 0; i < Math.Min(200, created.Count); i += 7)
        {
            world.DestroyBody(created[i]);
        }

        return world;
    }

    private static void AddBox(CartoonWorld world, bool planar, float half)
    {
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -half, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, half, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-half, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(half, 0f, 0f)));
        if (!planar)
        {
            world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -half)));
            world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, half)));
        }

        for (int k = 0; k < 4; k++)
        {
            world.AddCollider(ColliderDef.Box(new Vector3(-6f + 4f * k, -8f, 0f), new Vector3(1.5f, 0.3f, 1.5f), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.2f * k)));
        }
    }

    private static List<BodyId> BodiesOf(CartoonWorld world)
    {
        var list = new List<BodyId>();
        foreach (BodyId body in world.Bodies)
        {
            list.Add(body);
        }

        return list;
    }

    private static void AssertSame(BodyPose expected, BodyPose actual, string where)
    {
        Assert.That(
            (Bits(actual.Center.X), Bits(actual.Center.Y), Bits(actual.Center.Z), Bits(actual.Orientation.X), Bits(actual.Orientation.Y), Bits(actual.Orientation.Z), Bits(actual.Orientation.W), Bits(actual.Stretch), actual.Mode, actual.Deformation),
            Is.EqualTo((Bits(expected.Center.X), Bits(expected.Center.Y), Bits(expected.Center.Z), Bits(expected.Orientation.X), Bits(expected.Orientation.Y), Bits(expected.Orientation.Z), Bits(expected.Orientation.W), Bits(expected.Stretch), expected.Mode, expected.Deformation)),
            where);
        Assert.That(
            (Bits(actual.ShapeRotation.X), Bits(actual.ShapeRotation.Y), Bits(actual.ShapeRotation.Z), Bits(actual.ShapeRotation.W)),
            Is.EqualTo((Bits(expected.ShapeRotation.X), Bits(expected.ShapeRotation.Y), Bits(expected.ShapeRotation.Z), Bits(expected.ShapeRotation.W))),
            where + " (shape rotation)");
    }

    private static int Bits(float value) => BitConverter.SingleToInt32Bits(value);

    private static void AssertSame(Matrix4x4 expected, Matrix4x4 actual, string where)
    {
        for (int r = 0; r < 4; r++)
        {
            for (int c = 0; c < 4; c++)
            {
                if (!(actual[r, c] == expected[r, c]))
                {
                    Assert.Fail($"{where}: M{r + 1}{c + 1} = {actual[r, c]:R}, expected {expected[r, c]:R}");
                }
            }
        }
    }

    [TestCase(DeformationMode.Volume, true)]
    [TestCase(DeformationMode.Planar, true)]
    [TestCase(DeformationMode.Volume, false)]
    [TestCase(DeformationMode.Planar, false)]
    public void CopyPosesAndMatrices_EqualThePerBodyPoses_InBodyOrder(DeformationMode deformation, bool box)
    {
        CartoonWorld world = Scene(deformation, box);
        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        var handles = new BodyId[world.BodyCount];
        var modes = new HashSet<BodyMode>();
        for (int step = 0; step < 240; step++)
        {
            world.Step(1f / 60f);
            if (step % 20 != 19)
            {
                continue;
            }

            List<BodyId> bodies = BodiesOf(world);
            Assert.That(world.CopyBodies(handles), Is.EqualTo(bodies.Count));
            Assert.That(handles, Is.EqualTo(bodies));
            Assert.That(world.CopyPoses(poses), Is.EqualTo(bodies.Count));
            Assert.That(world.CopyModelMatrices(matrices), Is.EqualTo(bodies.Count));
            for (int k = 0; k < bodies.Count; k++)
            {
                BodyPose pose = world.GetPose(bodies[k]);
                modes.Add(pose.Mode);
                AssertSame(pose, poses[k], $"pose {k} ({bodies[k]}, {pose.Mode}) after step {step}");
                AssertSame(pose.Matrix, matrices[k], $"matrix {k} ({bodies[k]}, {pose.Mode}) after step {step}");
            }
        }

        if (box)
        {
            Assert.That(modes, Is.SupersetOf(new[] { BodyMode.FreeSpace, BodyMode.Collision, BodyMode.Rest }), "the scene exercises the per-body path");
        }
        else
        {
            // Every body is clear (no collider), so every whole block without a hole takes the vector path.
            Assert.That(world.CountClear(world.Time), Is.EqualTo(world.BodyCount), "every body is a plain free one");
        }
    }

    [TestCase(DeformationMode.Volume, true)]
    [TestCase(DeformationMode.Planar, true)]
    [TestCase(DeformationMode.Volume, false)]
    public void CopyPosesAndMatricesAtATime_EqualThePerBodyPosesAtThatTime(DeformationMode deformation, bool box)
    {
        CartoonWorld world = Scene(deformation, box);
        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        for (int step = 0; step < 180; step++)
        {
            world.Step(1f / 60f);
            if (step % 30 != 29)
            {
                continue;
            }

            List<BodyId> bodies = BodiesOf(world);
            foreach (double time in new[] { world.PreviousTime, world.TimeAt(0.3f), world.TimeAt(0.75f), world.Time })
            {
                Assert.That(world.CopyPoses(poses, time), Is.EqualTo(bodies.Count));
                Assert.That(world.CopyModelMatrices(matrices, time), Is.EqualTo(bodies.Count));
                for (int k = 0; k < bodies.Count; k++)
                {
                    BodyPose pose = world.GetPose(bodies[k], time);
                    AssertSame(pose, poses[k], $"pose {k} at {time} after step {step}");
                    AssertSame(pose.Matrix, matrices[k], $"matrix {k} at {time} after step {step}");
                }
            }
        }
    }

    [Test]
    public void CopiesAtATime_EqualThePerBodyPoses_ThroughApexesAndRebasedSegments()
    {
        // Free bodies only (the vector path), many passing their apex or re-basing within a step (the lanes it hands
        // back to the per-body evaluation), compared at every step.
        var spec = new FreeFlight.FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 1200, 21, false, 1f / 60f, 90, 0.02, 0f);
        (CartoonWorld world, List<BodyId> bodies) = spec.Build();
        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        int apexes = 0, rebased = 0;
        for (int step = 0; step < spec.Steps; step++)
        {
            world.Step(spec.Dt);
            double time = world.TimeAt(0.5f);
            world.CopyPoses(poses, time);
            world.CopyModelMatrices(matrices, time);
            for (int k = 0; k < bodies.Count; k++)
            {
                BodyPose pose = world.GetPose(bodies[k], time);
                AssertSame(pose, poses[k], $"pose {k} at {time} after step {step}");
                AssertSame(pose.Matrix, matrices[k], $"matrix {k} at {time} after step {step}");
                // Through the apex between time and now: the velocity along gravity changes sign.
                Vector3 now = world.GetMotion(bodies[k]).Velocity, then = now - world.Gravity * (float)(world.Time - time);
                apexes += Vector3.Dot(then, world.Gravity) < 0f && Vector3.Dot(now, world.Gravity) > 0f ? 1 : 0;
                rebased += world.SegmentStart(bodies[k]) > time ? 1 : 0;
            }
        }

        Assert.That(rebased, Is.GreaterThan(1000), "segments re-based inside the step (blended from the captured pose)");
        Assert.That(apexes, Is.GreaterThan(100), "paths back through their apex");
    }

    [Test]
    public void CopiesAtATime_EqualThePerBodyPoses_ThroughSteepApexes()
    {
        // Steep throws only (vertical, at the steep speed's edge, up to twice it): the vector path must hand back every
        // lane the steep-path rule leans, and only give the plain alignment where the rule does too.
        var spec = new FreeFlight.FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 800, 22, false, 1f / 60f, 90, 0.02, 0f, FreeFlight.FlightKind.Steep);
        (CartoonWorld world, List<BodyId> bodies) = spec.Build();
        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        int leaning = 0;
        for (int step = 0; step < spec.Steps; step++)
        {
            world.Step(spec.Dt);
            foreach (double time in new[] { world.TimeAt(0.25f), world.TimeAt(0.5f) })
            {
                world.CopyPoses(poses, time);
                world.CopyModelMatrices(matrices, time);
                for (int k = 0; k < bodies.Count; k++)
                {
                    BodyPose pose = world.GetPose(bodies[k], time);
                    AssertSame(pose, poses[k], $"pose {k} at {time} after step {step}");
                    AssertSame(pose.Matrix, matrices[k], $"matrix {k} at {time} after step {step}");
                    leaning += FreeFlight.FreeWorldGen.Leans(world, bodies[k]) ? 1 : 0;
                }
            }
        }

        Assert.That(leaning, Is.GreaterThan(1000), "body-steps whose axis leans off the velocity (the steep rule at work)");
    }

    [TestCase(true)]
    [TestCase(false)]
    public void Copies_EqualThePerBodyPoses_WithDrivenBodies(bool vector)
    {
        // Free bodies in whole blocks (the vector path) with driven ones between them, half keeping the host's
        // rotation (a shape rotation that is not the identity, so their matrices take it first).
        var world = new CartoonWorld(new WorldDef { BodyCapacity = 16 });
        var random = new Random(5);
        var driven = new List<(BodyId Body, Vector3 Velocity, Quaternion Spin)>();
        for (int i = 0; i < 160; i++)
        {
            var position = new Vector3(random.NextSingle() * 40f - 20f, random.NextSingle() * 40f, random.NextSingle() * 40f - 20f);
            var velocity = new Vector3(random.NextSingle() * 8f - 4f, random.NextSingle() * 8f, random.NextSingle() * 8f - 4f);
            if (vector ? i % 40 == 17 : i % 3 == 1)
            {
                Quaternion tilt = Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(1f, 2f, 3f)), 0.1f * i);
                BodyId body = world.CreateDrivenBody(new DrivenBodyDef { Position = position, Velocity = velocity, Orientation = tilt, FollowOrientation = driven.Count % 2 == 0 });
                driven.Add((body, velocity, tilt));
            }
            else
            {
                world.CreateBody(new BodyDef { Position = position, Velocity = velocity });
            }
        }

        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        int turned = 0;
        for (int step = 0; step < 30; step++)
        {
            float t = (step + 1) / 60f;
            foreach ((BodyId body, Vector3 velocity, Quaternion tilt) in driven)
            {
                Vector3 now = velocity + world.Gravity * t;
                Quaternion spin = Quaternion.Normalize(Quaternion.CreateFromAxisAngle(Vector3.UnitY, 2f * t) * tilt);
                BodyPose was = world.GetPose(body);
                world.Drive(body, was.Center + now / 60f, now, spin);
            }

            world.Step(1f / 60f);
            List<BodyId> bodies = BodiesOf(world);
            foreach (double? time in new double?[] { null, world.TimeAt(0.5f) })
            {
                Assert.That(time is null ? world.CopyPoses(poses) : world.CopyPoses(poses, time.Value), Is.EqualTo(bodies.Count));
                Assert.That(time is null ? world.CopyModelMatrices(matrices) : world.CopyModelMatrices(matrices, time.Value), Is.EqualTo(bodies.Count));
                for (int k = 0; k < bodies.Count; k++)
                {
                    BodyPose pose = time is null ? world.GetPose(bodies[k]) : world.GetPose(bodies[k], time.Value);
                    AssertSame(pose, poses[k], $"pose {k} at {time} after step {step}");
                    AssertSame(pose.Matrix, matrices[k], $"matrix {k} at {time} after step {step}");
                    turned += pose.ShapeRotation.IsIdentity ? 0 : 1;
                }
            }
        }

        Assert.That(turned, Is.GreaterThan(30), "driven bodies with a shape rotation");
        if (vector)
        {
            Assert.That(world.CountClear(world.Time), Is.GreaterThan(world.BodyCount / 2), "most bodies are plain free ones (whole blocks on the vector path)");
        }
    }

    [Test]
    public void VectorCopies_FindTheLayoutTheyWrite_InBodyPoseAndPoseSample()
    {
        // A field added to BodyPose or PoseSample turns the 16-wide copies off (they fall back to per body, correct but
        // slow): the layouts they write must be the ones the records have.
        Assert.That(CartoonWorld.VectorLayoutsHold, Is.True);
    }

    [Test]
    public void CopyPoses_LeavesEntriesPastBodyCountAlone_WhenTheSpanIsLonger()
    {
        CartoonWorld world = Scene(DeformationMode.Volume, box: true, count: 40);
        world.Step(1f / 60f);
        var sentinel = Matrix4x4.CreateScale(7f);
        var matrices = new Matrix4x4[world.BodyCount + 3];
        Array.Fill(matrices, sentinel);
        Assert.That(world.CopyModelMatrices(matrices), Is.EqualTo(world.BodyCount));
        Assert.That(matrices[world.BodyCount..], Is.All.EqualTo(sentinel));
        Assert.That(matrices[world.BodyCount - 1], Is.Not.EqualTo(sentinel));
    }

    [Test]
    public void Copies_Throw_WhenTheSpanIsShorterThanBodyCount()
    {
        CartoonWorld world = Scene(DeformationMode.Volume, box: true, count: 40);
        int n = world.BodyCount;
        Assert.That(() => world.CopyPoses(new BodyPose[n - 1]), Throws.ArgumentException.With.Property("ParamName").EqualTo("destination").And.Message.Contains($"BodyCount = {n}"));
        Assert.That(() => world.CopyPoses(new BodyPose[n - 1], world.Time), Throws.ArgumentException.With.Property("ParamName").EqualTo("destination"));
        Assert.That(() => world.CopyModelMatrices(new Matrix4x4[n - 1]), Throws.ArgumentException.With.Property("ParamName").EqualTo("destination"));
        Assert.That(() => world.CopyModelMatrices(new Matrix4x4[n - 1], world.Time), Throws.ArgumentException.With.Property("ParamName").EqualTo("destination"));
        Assert.That(() => world.CopyBodies(new BodyId[n - 1]), Throws.ArgumentException.With.Property("ParamName").EqualTo("destination"));
    }

    [Test]
    public void CopiesAtATime_Throw_WhenTheTimeIsOutsideTheLastStep()
    {
        CartoonWorld world = Scene(DeformationMode.Volume, box: true, count: 40);
        world.Step(1f / 60f);
        world.Step(1f / 60f);
        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        foreach (double time in new[] { world.PreviousTime - 1e-3, world.Time + 1e-3, double.NaN })
        {
            Assert.That(() => world.CopyPoses(poses, time), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("time"));
            Assert.That(() => world.CopyModelMatrices(matrices, time), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("time"));
        }
    }

    [Test]
    public void Copies_AllocateNothing()
    {
        CartoonWorld world = Scene(DeformationMode.Volume, box: true);
        var poses = new BodyPose[world.BodyCount];
        var matrices = new Matrix4x4[world.BodyCount];
        var handles = new BodyId[world.BodyCount];
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 60f);
            Copy();
        }

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 60f);
            Copy();
        }

        Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.EqualTo(0));

        void Copy()
        {
            world.CopyBodies(handles);
            world.CopyPoses(poses);
            world.CopyPoses(poses, world.TimeAt(0.5f));
            world.CopyModelMatrices(matrices);
            world.CopyModelMatrices(matrices, world.TimeAt(0.5f));
        }
    }
}
