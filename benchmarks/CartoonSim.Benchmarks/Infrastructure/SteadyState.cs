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

    /// <summary>Impact events of the last step between two bodies (each body's impact counts).</summary>
    public static int BodyBodyImpacts(CartoonWorld world)
    {
        int impacts = 0;
        foreach (ref readonly CartoonEvent e in world.Events)
        {
            impacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
        }

        return impacts;
    }

    /// <summary>Simulated time (s) every box benchmark pre-rolls both engines to before timing starts.</summary>
    public const double PreRollSeconds = 3.0;

    /// <summary>Number of <see cref="BenchSizes.Dt"/> steps that make <see cref="PreRollSeconds"/>.</summary>
    public static int PreRollSteps => (int)Math.Round(PreRollSeconds / BenchSizes.Dt);

    /// <summary>Steps <paramref name="world"/> <see cref="PreRollSteps"/> times.</summary>
    public static void PreRoll(CartoonWorld world)
    {
        for (int k = 0; k < PreRollSteps; k++)
        {
            world.Step(BenchSizes.Dt);
        }
    }

    /// <summary>Steps <paramref name="world"/> <see cref="PreRollSteps"/> times (single-threaded, as timed).</summary>
    public static void PreRoll(Jitter2.World world)
    {
        for (int k = 0; k < PreRollSteps; k++)
        {
            world.Step(BenchSizes.Dt, multiThread: false);
        }
    }

    /// <summary>
    /// The mode mix (a count for every <see cref="BodyMode"/> value, so modes added to the core show up), bodies with
    /// pending contacts, bodies whose centre is outside the box, and the mean speed.
    /// </summary>
    public static string Describe(CartoonWorld world, float boxHalfSize)
    {
        BodyMode[] modes = Enum.GetValues<BodyMode>();
        Span<int> counts = stackalloc int[256];
        counts.Clear();
        int outside = 0, pending = 0;
        double speed = 0;
        foreach (BodyId body in world.Bodies)
        {
            counts[(byte)world.GetMode(body)]++;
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

        var mix = new System.Text.StringBuilder();
        foreach (BodyMode mode in modes)
        {
            mix.Append(CultureInfo.InvariantCulture, $"{mode} {counts[(byte)mode]} ");
        }

        int n = Math.Max(1, world.BodyCount);
        return string.Create(CultureInfo.InvariantCulture, $"t={world.Time:0.00}s bodies {world.BodyCount}: {mix}pending {pending} outside {outside} mean speed {speed / n:0.00} m/s");
    }

    /// <summary>
    /// Jitter2's mix over dynamic bodies: with at least one valid contact point (an arbiter in
    /// <see cref="Jitter2.Dynamics.RigidBody.Contacts"/> whose <c>ContactData.UsageMask</c> has a bit of
    /// <c>MaskContactAll</c> set; speculative points included), with an arbiter but no valid point (arbiters outlive
    /// their contact by a while), with no arbiter; sleeping bodies (<see cref="Jitter2.Dynamics.RigidBody.IsActive"/>
    /// false), bodies whose centre is outside the box, the mean speed, and the dynamic tree's potential-pair count.
    /// </summary>
    public static string Describe(Jitter2.World world, float boxHalfSize)
    {
        int dynamic = 0, touching = 0, arbiterOnly = 0, sleeping = 0, outside = 0;
        double speed = 0;
        foreach (Jitter2.Dynamics.RigidBody body in world.RigidBodies)
        {
            if (body.MotionType != Jitter2.Dynamics.MotionType.Dynamic)
            {
                continue;
            }

            dynamic++;
            if (body.Contacts.Count > 0)
            {
                bool point = false;
                foreach (Jitter2.Dynamics.Arbiter arbiter in body.Contacts)
                {
                    point |= (arbiter.Handle.Data.UsageMask & Jitter2.Dynamics.ContactData.MaskContactAll) != 0;
                }

                if (point)
                {
                    touching++;
                }
                else
                {
                    arbiterOnly++;
                }
            }

            if (!body.IsActive)
            {
                sleeping++;
            }

            speed += body.Velocity.Length();
            var p = body.Position;
            if (Outside(new Vector3(p.X, p.Y, p.Z), boxHalfSize))
            {
                outside++;
            }
        }

        return string.Create(CultureInfo.InvariantCulture, $"bodies {dynamic}: in contact {touching} arbiter without contact point {arbiterOnly} no arbiter {dynamic - touching - arbiterOnly} sleeping {sleeping} outside {outside} mean speed {speed / Math.Max(1, dynamic):0.00} m/s, potential pairs {world.DynamicTree.HashSetInfo.Count}");
    }

    private static bool Outside(Vector3 p, float half) => MathF.Abs(p.X) > half || MathF.Abs(p.Y) > half || MathF.Abs(p.Z) > half;
}
