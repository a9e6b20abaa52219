using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Tests.Snapshots;

/// <summary>
/// The fixed scene whose state hash after 1,000 steps is pinned (StateHashTests here, and tests/CartoonSim.HashPin on
/// net8.0 and net10.0): a room with a hull ramp and a turning kinematic box, and one body of every shape kind in every
/// style preset. Change the scene and the pinned value together.
/// </summary>
public static class PinnedScene
{
    /// <summary>The state hash of <see cref="Run"/> on .NET 10, x64 CoreCLR (see docs/snapshot-format.md for where it holds).</summary>
    public const ulong Hash = 0xE29F372AAC946C8AUL;

    /// <summary>
    /// The same on .NET 8: it differs from the first pose, because System.Numerics gives one body's initial orientation
    /// one ulp apart on the two runtimes (one quaternion component of body 29 at step 0), and the runs diverge from there.
    /// </summary>
    public const ulong HashNet8 = 0xC73653519ECFBFD5UL;

    /// <summary>The pinned value for the runtime this runs on.</summary>
    public static ulong HashForThisRuntime => System.Environment.Version.Major == 8 ? HashNet8 : Hash;

    public const int Steps = 1000;

    public static CartoonWorld Run(int workers = 1, int steps = Steps, Action<CartoonWorld>? setup = null)
    {
        var world = new CartoonWorld(new WorldDef { WorkerCount = workers });
        setup?.Invoke(world);
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-4f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(4f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -4f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, 4f)));
        world.AddCollider(ColliderDef.ConvexHull(
            [new(-1f, 0f, -1f), new(1f, 0f, -1f), new(-1f, 0f, 1f), new(1f, 0f, 1f), new(-1f, 0.8f, -1f), new(-1f, 0.8f, 1f)],
            new Vector3(2f, 0f, 0f), Quaternion.Identity));
        ColliderDef box = ColliderDef.Box(new Vector3(-2f, 0.3f, 0f), new Vector3(0.8f, 0.15f, 0.8f));
        box.IsKinematic = true;
        ColliderId turning = world.AddCollider(box);
        world.SetKinematicVelocity(turning, Vector3.Zero, new Vector3(0f, 0.7f, 0f));
        CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid];
        ShapeDef[] shapes =
        [
            ShapeDef.Sphere(0.2f),
            ShapeDef.Box(new Vector3(0.25f, 0.15f, 0.1f)),
            ShapeDef.Cylinder(0.15f, 0.25f),
            ShapeDef.Cylinder(0.15f, 0.2f, 6),
            ShapeDef.ConvexHull([new(-0.2f, -0.2f, -0.2f), new(0.25f, -0.2f, -0.2f), new(0f, 0.25f, -0.2f), new(0f, 0f, 0.3f), new(0.1f, 0.1f, 0.1f)]),
        ];
        int n = 0;
        for (int s = 0; s < shapes.Length; s++)
        {
            for (int t = 0; t < styles.Length; t++, n++)
            {
                float x = -3f + 0.2f * n;
                world.CreateBody(new BodyDef
                {
                    Shape = shapes[s],
                    Style = styles[t],
                    Position = new Vector3(x, 1f + 0.1f * (n % 7), 0.8f * ((n % 5) - 2)),
                    Velocity = new Vector3(1.5f - 0.1f * n, 0.5f * (n % 3), 0.7f - 0.05f * n),
                    Orientation = Quaternion.CreateFromYawPitchRoll(0.1f * n, 0.2f * n, 0f),
                });
            }
        }

        for (int k = 0; k < steps; k++)
        {
            world.Step(k % 10 == 9 ? 1f / 30f : 1f / 60f);
        }

        return world;
    }
}
