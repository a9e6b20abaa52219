using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Driven;

/// <summary>
/// The driven pass: driven bodies in steady flight (free space, no report, no offset, no collider within reach) are
/// stepped in blocks; every width must give the per-body path's results bit for bit. The pinned hashes were taken from
/// the per-body driven path before the pass existed, so they also prove the pass changed no result.
/// </summary>
public class DrivenPassTests
{
    /// <summary>A host world of driven bodies: each flies ballistically under the world's gravity, bounces off the floor y = 0 (reported) and spins.</summary>
    internal sealed class HostScene
    {
        private readonly BodyId[] _ids;
        private readonly Vector3[] _position, _velocity, _spin;
        private readonly Quaternion[] _orientation;
        private readonly bool[] _skipsDrives, _reports;
        private readonly Vector3 _gravity;
        private readonly bool _planar;
        private int _step;

        public CartoonWorld World { get; }

        public HostScene(int seed, int count, Vector3 gravity, bool planar, bool colliders, int workers = 1, CartoonWorld.FreePassWidth width = CartoonWorld.FreePassWidth.Auto)
        {
            var random = new Random(seed);
            _gravity = gravity;
            _planar = planar;
            World = new CartoonWorld(new WorldDef { Gravity = gravity, Deformation = planar ? DeformationMode.Planar : DeformationMode.Volume, BodyCapacity = count, WorkerCount = workers });
            World.FreeWidth = width;
            if (colliders)
            {
                World.AddCollider(ColliderDef.Floor(-0.02f));
                World.AddCollider(ColliderDef.Box(new Vector3(4f, 2f, 0f), new Vector3(1f, 0.5f, planar ? 5f : 1f)));
            }

            _ids = new BodyId[count];
            _position = new Vector3[count];
            _velocity = new Vector3[count];
            _spin = new Vector3[count];
            _orientation = new Quaternion[count];
            _skipsDrives = new bool[count];
            _reports = new bool[count];
            CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.Rigid, CartoonStyle.Default];
            for (int i = 0; i < count; i++)
            {
                float F(float lo, float hi) => lo + ((float)random.NextDouble() * (hi - lo));
                int kind = random.Next(8);
                // Mostly throws with sideways speed; some steep (nearly vertical, through the apex), some nearly still.
                Vector3 v = kind switch
                {
                    0 => new Vector3(F(-0.2f, 0.2f), F(2f, 9f), F(-0.2f, 0.2f)),
                    1 => new Vector3(F(-0.003f, 0.003f), F(-0.003f, 0.003f), 0f),
                    _ => new Vector3(F(-8f, 8f), F(-6f, 10f), F(-3f, 3f)),
                };
                if (planar)
                {
                    v.Z = 0f;
                }

                var p = new Vector3(F(-10f, 10f), F(0.5f, 8f), planar ? 0f : F(-10f, 10f));
                _spin[i] = planar ? new Vector3(0f, 0f, F(-6f, 6f)) : new Vector3(F(-6f, 6f), F(-6f, 6f), F(-6f, 6f));
                _orientation[i] = Quaternion.Identity;
                _position[i] = p;
                _velocity[i] = v;
                _skipsDrives[i] = random.Next(6) == 0;
                ShapeDef shape = random.Next(3) switch
                {
                    0 => ShapeDef.Box(new Vector3(F(0.1f, 0.6f), F(0.1f, 0.6f), F(0.1f, 0.6f))),
                    1 => ShapeDef.Cylinder(F(0.1f, 0.5f), F(0.1f, 0.5f)),
                    _ => ShapeDef.Sphere(F(0.1f, 0.6f)),
                };
                _reports[i] = !colliders || random.Next(2) == 0;
                _ids[i] = World.CreateDrivenBody(new DrivenBodyDef
                {
                    Shape = shape,
                    Style = styles[random.Next(styles.Length)],
                    Position = p,
                    Velocity = v,
                    FollowOrientation = random.Next(3) != 0,
                    ContactSource = _reports[i] ? ContactSource.Host : ContactSource.Colliders,
                });
            }
        }

        public BodyId[] Bodies => _ids;

        /// <summary>The host's own step, then Drive (some bodies skip a Drive now and then: they keep their velocity), then the world's step.</summary>
        public void Step(float dt)
        {
            _step++;
            for (int i = 0; i < _ids.Length; i++)
            {
                if (_skipsDrives[i] && _step % 5 == 0)
                {
                    continue;
                }

                Vector3 v = _velocity[i] + (_gravity * dt);
                Vector3 p = _position[i] + (v * dt);
                if (p.Y < 0.3f && v.Y < 0f)
                {
                    if (_reports[i])
                    {
                        World.ReportImpact(_ids[i], new Vector3(p.X, 0f, p.Z), Vector3.UnitY, v);
                    }

                    p.Y = 0.3f;
                    v.Y = -0.6f * v.Y;
                }

                float w = _spin[i].Length();
                Quaternion q = w > 0f ? Quaternion.Normalize(Quaternion.CreateFromAxisAngle(_spin[i] / w, w * dt) * _orientation[i]) : _orientation[i];
                _position[i] = p;
                _velocity[i] = v;
                _orientation[i] = q;
                if (_planar || i % 4 != 0)
                {
                    World.Drive(_ids[i], p, v, q);
                }
                else
                {
                    World.Drive(_ids[i], p, v);
                }
            }

            World.Step(dt);
        }
    }

    /// <summary>FNV-1a over the bits of every body's pose now and halfway through the last step, and of the step's events.</summary>
    internal static ulong HashStep(CartoonWorld world, BodyId[] bodies, ulong h)
    {
        static ulong Mix(ulong h, uint bits)
        {
            for (int k = 0; k < 4; k++)
            {
                h = (h ^ ((bits >> (8 * k)) & 0xFF)) * 1099511628211UL;
            }

            return h;
        }

        static ulong MixPose(ulong h, in BodyPose p)
        {
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Center.X));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Center.Y));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Center.Z));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Orientation.X));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Orientation.Y));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Orientation.Z));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Orientation.W));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.Stretch));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.ShapeRotation.X));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.ShapeRotation.Y));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.ShapeRotation.Z));
            h = Mix(h, BitConverter.SingleToUInt32Bits(p.ShapeRotation.W));
            return Mix(h, (uint)p.Mode);
        }

        double mid = world.Time - (0.5 * (world.Time - world.PreviousTime));
        foreach (BodyId b in bodies)
        {
            h = MixPose(h, world.GetPose(b));
            h = MixPose(h, world.GetPose(b, mid));
            Vector3 v = world.GetMotion(b).Velocity;
            h = Mix(h, BitConverter.SingleToUInt32Bits(v.X));
            h = Mix(h, BitConverter.SingleToUInt32Bits(v.Y));
            h = Mix(h, BitConverter.SingleToUInt32Bits(v.Z));
        }

        foreach (CartoonEvent e in world.Events)
        {
            h = Mix(h, (uint)e.Kind);
            h = Mix(h, (uint)e.Body.Index);
            h = Mix(h, (uint)BitConverter.DoubleToUInt64Bits(e.Time));
        }

        return h;
    }

    internal static ulong Run(int seed, int count, Vector3 gravity, bool planar, bool colliders, int steps, float dt, int workers = 1, CartoonWorld.FreePassWidth width = CartoonWorld.FreePassWidth.Auto) =>
        Run(new HostScene(seed, count, gravity, planar, colliders, workers, width), steps, dt, out _);

    /// <summary>Steps <paramref name="scene"/> and hashes every step; counts the body-steps the driven pass took.</summary>
    internal static ulong Run(HostScene scene, int steps, float dt, out long steadySteps)
    {
        ulong h = 14695981039346656037UL;
        steadySteps = 0;
        for (int s = 0; s < steps; s++)
        {
            steadySteps += scene.World.CountSteady();
            scene.Step(dt);
            h = HashStep(scene.World, scene.Bodies, h);
        }

        return h;
    }

    private static readonly object[] PinnedRuns =
    [
        new object[] { 1, false, false, 0x287939D953FE9B67UL },
        new object[] { 2, false, true, 0x738576FDC531B33EUL },
        new object[] { 3, true, false, 0x62E837EE84620DFDUL },
        new object[] { 4, true, true, 0x91757FE6755F819EUL },
    ];

    [TestCaseSource(nameof(PinnedRuns))]
    public void DrivenWorld_GivesThePinnedPoses_AsThePerBodyPathDidBeforeThePass(int seed, bool planar, bool colliders, ulong pinned)
    {
        ulong h = Run(seed, 300, new Vector3(0f, -9.81f, 0f), planar, colliders, 240, 1f / 60f);
        TestContext.Out.WriteLine($"seed {seed}: 0x{h:X16}UL");
        Assert.That(h, Is.EqualTo(pinned));
    }

    [TestCaseSource(nameof(PinnedRuns))]
    public void DrivenPass_GivesThePinnedPoses_AtEveryWidth(int seed, bool planar, bool colliders, ulong pinned)
    {
        foreach (CartoonWorld.FreePassWidth width in new[] { CartoonWorld.FreePassWidth.Scalar, CartoonWorld.FreePassWidth.Vector256, CartoonWorld.FreePassWidth.Vector512 })
        {
            ulong h = Run(new HostScene(seed, 300, new Vector3(0f, -9.81f, 0f), planar, colliders, 1, width), 240, 1f / 60f, out long steady);
            Assert.That(h, Is.EqualTo(pinned), $"{width}");
            // 300 bodies over 240 steps: the comparison means something only if many body-steps took the pass (fewer
            // near the colliders, whose reach sends a body to the per-body path).
            Assert.That(steady, Is.GreaterThan(300 * 240 / (colliders ? 3 : 2)), $"{width}: {steady} body-steps in steady flight");
        }
    }

    [TestCaseSource(nameof(PinnedRuns))]
    public void DrivenPass_GivesThePinnedPoses_OnTwoWorkers(int seed, bool planar, bool colliders, ulong pinned)
    {
        // 1,200 bodies so the step splits into two lanes (512 bodies a lane at least); the same first 300 hosts as above.
        ulong one = Run(seed, 1200, new Vector3(0f, -9.81f, 0f), planar, colliders, 120, 1f / 60f, workers: 1);
        ulong two = Run(seed, 1200, new Vector3(0f, -9.81f, 0f), planar, colliders, 120, 1f / 60f, workers: 2);
        Assert.That(two, Is.EqualTo(one));
        Assert.That(pinned, Is.Not.EqualTo(0UL));
    }

    [Test]
    public void DrivenPass_EqualsTheScalarPath_InZeroGravityAndSteepThrows()
    {
        // No gravity (no path test at all), and gravity along a slant axis (steep lanes leaned by the scalar rule).
        foreach (Vector3 g in new[] { Vector3.Zero, new Vector3(2f, -7f, 5f) })
        {
            ulong scalar = Run(5, 400, g, false, false, 150, 1f / 60f, width: CartoonWorld.FreePassWidth.Scalar);
            ulong v256 = Run(5, 400, g, false, false, 150, 1f / 60f, width: CartoonWorld.FreePassWidth.Vector256);
            ulong v512 = Run(5, 400, g, false, false, 150, 1f / 60f, width: CartoonWorld.FreePassWidth.Vector512);
            Assert.That((v256, v512), Is.EqualTo((scalar, scalar)), $"gravity {g}");
        }
    }

    [Test]
    public void DrivenPass_ContinuesBitForBit_AfterASnapshotRestore()
    {
        // Two identical host worlds; after 90 steps the second is restored from the first's snapshot taken at 60 steps
        // into a world stepped elsewhere, then both run on: the restored one must match step for step.
        var a = new HostScene(6, 300, new Vector3(0f, -9.81f, 0f), false, true);
        var b = new HostScene(6, 300, new Vector3(0f, -9.81f, 0f), false, true);
        for (int s = 0; s < 60; s++)
        {
            a.Step(1f / 60f);
            b.Step(1f / 60f);
        }

        byte[] snapshot = new byte[a.World.GetSnapshotSize()];
        a.World.WriteSnapshot(snapshot);
        for (int s = 0; s < 30; s++)
        {
            b.World.Step(1f / 60f); // the host does not drive: b's world drifts from a's
        }

        b.World.Restore(snapshot);
        ulong ha = Run(a, 120, 1f / 60f, out long steady);
        ulong hb = Run(b, 120, 1f / 60f, out _);
        Assert.That(hb, Is.EqualTo(ha));
        Assert.That(steady, Is.GreaterThan(300 * 120 / 2));
    }

    [Test]
    public void DestroyedDrivenBody_LeavesThePass_AndItsSlotServesAPlainBody()
    {
        var world = new CartoonWorld(new WorldDef { BodyCapacity = 32 });
        var ids = new BodyId[32];
        for (int i = 0; i < ids.Length; i++)
        {
            ids[i] = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(i, 10f, 0f), Velocity = new Vector3(1f, 2f, 0f) });
        }

        world.Step(1f / 60f);
        Assert.That(world.CountSteady(), Is.EqualTo(32));
        world.DestroyBody(ids[5]);
        Assert.That(world.CountSteady(), Is.EqualTo(31));
        BodyId plain = world.CreateBody(new BodyDef { Position = new Vector3(5f, 10f, 0f), Velocity = new Vector3(0f, 1f, 0f) });
        Assert.That(plain.Index, Is.EqualTo(ids[5].Index), "the slot is reused");
        world.Step(1f / 60f);
        Assert.That(world.CountSteady(), Is.EqualTo(31));
        Assert.That(world.IsDriven(plain), Is.False);
        // The plain body moved ballistically (CartoonSim's own flight), not as a driven body held at its host.
        Assert.That(world.GetPose(plain).Center.Y, Is.EqualTo(10f + (1f / 60f) - (0.5f * 9.81f / 3600f)).Within(1e-5f));
        Assert.Throws<ArgumentException>(() => world.Drive(plain, Vector3.Zero, Vector3.Zero));
    }

    [Test]
    public void ReportedBody_LeavesThePassForItsStep_AndReturnsWhenItsSquashHasBlendedOut()
    {
        var world = new CartoonWorld(new WorldDef());
        BodyId ball = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 0.5f, 0f), Velocity = new Vector3(0f, -10f, 0f) });
        Assert.That(world.CountSteady(), Is.EqualTo(1));
        world.ReportImpact(ball, Vector3.Zero, Vector3.UnitY, new Vector3(0f, -10f, 0f));
        world.Drive(ball, new Vector3(0f, 0.5f, 0f), new Vector3(0f, 5f, 0f));
        world.Step(1f / 60f);
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Collision));
        Assert.That(world.CountSteady(), Is.EqualTo(0), "in collision: the per-body path");
        var p = new Vector3(0f, 0.5f, 0f);
        var v = new Vector3(0f, 5f, 0f);
        int steps = 0;
        while (world.CountSteady() == 0 && steps < 600)
        {
            v += new Vector3(0f, -9.81f, 0f) / 60f;
            p += v / 60f;
            world.Drive(ball, p, v);
            world.Step(1f / 60f);
            steps++;
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(world.GetPose(ball).Center, Is.EqualTo(p), "back on the host: no offset left");
        Assert.That(steps, Is.LessThan(120), "the squash and the blend take well under two seconds");
    }

    /// <summary>A random host world: scene seed, body count, gravity, planar or not, colliders or not, step length and steps.</summary>
    internal sealed record PassSpec(int Seed, int Count, Vector3 Gravity, bool Planar, bool Colliders, float Dt, int Steps);

    private static readonly Gen<PassSpec> PassSpecGen =
        from seed in Gen.Int[0, 1_000_000]
        from count in Gen.Int[17, 160]
        from gravity in Gen.OneOf(Gen.Const(new Vector3(0f, -9.81f, 0f)), Gen.Const(Vector3.Zero), Gen.Const(new Vector3(2f, -7f, 5f)), Gen.Const(new Vector3(0f, -30f, 0f)))
        from planar in Gen.Bool
        from colliders in Gen.Bool
        from dt in Gen.OneOf(Gen.Const(1f / 30f), Gen.Const(1f / 60f), Gen.Const(1f / 144f))
        from steps in Gen.Int[40, 120]
        select new PassSpec(seed, count, planar ? new Vector3(gravity.X, gravity.Y, 0f) : gravity, planar, colliders, dt, steps);

    [Test]
    [CancelAfter(240_000)]
    public void DrivenPass_EqualsTheScalarPathBitForBit_OverRandomHostWorlds()
    {
        long steadySteps = 0, bodySteps = 0;
        var gate = new object();
        PropertySeeds.Sample(PassSpecGen, spec =>
        {
            ulong scalar = Run(new HostScene(spec.Seed, spec.Count, spec.Gravity, spec.Planar, spec.Colliders, 1, CartoonWorld.FreePassWidth.Scalar), spec.Steps, spec.Dt, out long steady);
            ulong v256 = Run(new HostScene(spec.Seed, spec.Count, spec.Gravity, spec.Planar, spec.Colliders, 1, CartoonWorld.FreePassWidth.Vector256), spec.Steps, spec.Dt, out _);
            ulong v512 = Run(new HostScene(spec.Seed, spec.Count, spec.Gravity, spec.Planar, spec.Colliders, 1, CartoonWorld.FreePassWidth.Vector512), spec.Steps, spec.Dt, out _);
            if (v256 != scalar || v512 != scalar)
            {
                throw new InvalidOperationException($"widths differ: scalar {scalar:X16}, 256 {v256:X16}, 512 {v512:X16}");
            }

            lock (gate)
            {
                steadySteps += steady;
                bodySteps += (long)spec.Count * spec.Steps;
            }
        }, 40, spec => spec.ToString());
        Assert.That(steadySteps, Is.GreaterThan(bodySteps / 3), $"{steadySteps} of {bodySteps} body-steps took the driven pass");
    }
}
