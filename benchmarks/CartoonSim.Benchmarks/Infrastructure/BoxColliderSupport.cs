using System;
using System.Numerics;
using CartoonSim.Colliders;

namespace CartoonSim.Benchmarks.Infrastructure;

/// <summary>
/// Whether this build of CartoonSim can step a world holding box colliders. Until the GJK narrow phase lands, a
/// world with a box collider throws <see cref="NotSupportedException"/> from Step; the breakout benchmarks are then skipped.
/// </summary>
public static class BoxColliderSupport
{
    public const string SkipMessage =
        "Breakout benchmarks skipped: box colliders need the GJK narrow phase (CartoonWorld.Step threw NotSupportedException).";

    private static readonly Lazy<bool> Probe = new(Run);

    public static bool IsSupported => Probe.Value;

    private static bool Run()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.5f)));
        world.CreateBody(new BodyDef { Position = new Vector3(0f, 2f, 0f), Velocity = new Vector3(0f, -1f, 0f) });
        try
        {
            world.Step(BenchSizes.Dt);
            return true;
        }
        catch (NotSupportedException)
        {
            return false;
        }
    }
}
