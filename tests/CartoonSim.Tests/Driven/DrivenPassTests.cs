using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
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

        public HostScene(int seed, int count, Vector3 gravity, bool planar, bool colliders, int workers = 1)
        {
            var random = new Random(seed);
            _gravity = gravity;
            _planar = planar;
            World = new CartoonWorld(new WorldDef { Gravity = gravity, Deformation = planar ? DeformationMode.Planar : DeformationMode.Volume, BodyCapacity = count, WorkerCount = workers });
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

    internal static ulong Run(int seed, int count, Vector3 gravity, bool planar, bool colliders, int steps, float dt, int workers = 1)
    {
        var scene = new HostScene(seed, count, gravity, planar, colliders, workers);
        ulong h = 14695981039346656037UL;
        for (int s = 0; s < steps; s++)
        {
            scene.Step(dt);
            h = HashStep(scene.World, scene.Bodies, h);
        }

        return h;
    }

    private static readonly object[] PinnedRuns =
    [
        new object[] { 1, false, false, 0x614F0EDA253AF677UL },
        new object[] { 2, false, true, 0xC6E5C844C72FCEB2UL },
        new object[] { 3, true, false, 0xB961138FDD45FD0AUL },
        new object[] { 4, true, true, 0x872E48B710AE705EUL },
    ];

    [TestCaseSource(nameof(PinnedRuns))]
    public void DrivenWorld_GivesThePinnedPoses_AsThePerBodyPathDidBeforeThePass(int seed, bool planar, bool colliders, ulong pinned)
    {
        ulong h = Run(seed, 300, new Vector3(0f, -9.81f, 0f), planar, colliders, 240, 1f / 60f);
        TestContext.Out.WriteLine($"seed {seed}: 0x{h:X16}UL");
        Assert.That(h, Is.EqualTo(pinned));
    }
}
