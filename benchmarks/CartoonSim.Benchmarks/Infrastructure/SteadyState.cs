using System;
using System.Globalization;
using System.Numerics;

namespace CartoonSim.Benchmarks.Infrastructure;

/// <summary>Checks that a benchmark's workload did not drift: mode shares, speeds and escapees, printed into the BDN log.</summary>
public static class SteadyState
{
    /// <summary>Steps until at least <paramref name="share"/> of the bodies are in a collision; returns the steps taken.</summary>
    public static int StepUntilColliding(CartoonWorld world, double share, int maxSteps)
    {
        for (int step = 1; step <= maxSteps; step++)
        {
            world.Step(BenchSizes.Dt);
            if (CollisionShare(world) >= share)
            {
                return step;
            }
        }

        return maxSteps;
    }

    public static double CollisionShare(CartoonWorld world)
    {
        int colliding = 0;
        foreach (BodyId body in world.Bodies)
        {
            if (world.GetMode(body) == BodyMode.Collision)
            {
                colliding++;
            }
        }

        return world.BodyCount == 0 ? 0 : (double)colliding / world.BodyCount;
    }

    public static string Describe(CartoonWorld world, float boxHalfSize)
    {
        int free = 0, colliding = 0, resting = 0, outside = 0, pending = 0;
        double speed = 0;
        foreach (BodyId body in world.Bodies)
        {
            switch (world.GetMode(body))
            {
                case BodyMode.FreeSpace: free++; break;
                case BodyMode.Collision: colliding++; break;
                default: resting++; break;
            }

            if (world.GetPendingContactCount(body) > 0)
            {
                pending++;
            }

            BodyMotion motion = world.GetMotion(body);
            speed += motion.Velocity.Length();
            if (Outside(motion.Center, boxHalfSize))
            {
                outside++;
            }
        }

        int n = Math.Max(1, world.BodyCount);
        return string.Create(CultureInfo.InvariantCulture, $"t={world.Time:0.0}s free {free} collision {colliding} rest {resting} pending {pending} outside {outside} mean speed {speed / n:0.00} m/s");
    }

    public static string Describe(Jitter2.World world, float boxHalfSize)
    {
        int dynamic = 0, outside = 0;
        double speed = 0;
        foreach (Jitter2.Dynamics.RigidBody body in world.RigidBodies)
        {
            if (body.MotionType != Jitter2.Dynamics.MotionType.Dynamic)
            {
                continue;
            }

            dynamic++;
            speed += body.Velocity.Length();
            var p = body.Position;
            if (Outside(new Vector3(p.X, p.Y, p.Z), boxHalfSize))
            {
                outside++;
            }
        }

        return string.Create(CultureInfo.InvariantCulture, $"bodies {dynamic} outside {outside} mean speed {speed / Math.Max(1, dynamic):0.00} m/s");
    }

    private static bool Outside(Vector3 p, float half) => MathF.Abs(p.X) > half || MathF.Abs(p.Y) > half || MathF.Abs(p.Z) > half;
}
