using System;

namespace CartoonSim.Tests.Reliability;

/// <summary>Steps a world and watches one body squeezed between two colliders: how long it collides, how much it queues, how deep it gets in each.</summary>
internal static class SqueezeWatch
{
    /// <summary>
    /// Steps <paramref name="world"/> <paramref name="steps"/> times by <paramref name="dt"/>: the steps
    /// <paramref name="body"/> ended in a collision, the most contacts it had queued, and its least signed distance to
    /// <paramref name="first"/> and to <paramref name="second"/> at the ends of the steps.
    /// </summary>
    public static (int Colliding, int Queued, float WorstFirst, float WorstSecond) Step(CartoonWorld world, BodyId body, ColliderId first, ColliderId second, float dt, int steps)
    {
        float worstFirst = float.PositiveInfinity, worstSecond = float.PositiveInfinity;
        int colliding = 0, queued = 0;
        for (int k = 0; k < steps; k++)
        {
            world.Step(dt);
            if (world.GetMode(body) == BodyMode.Collision)
            {
                colliding++;
            }

            queued = Math.Max(queued, world.GetPendingContactCount(body));
            worstFirst = MathF.Min(worstFirst, world.SignedDistance(body, first, out _));
            worstSecond = MathF.Min(worstSecond, world.SignedDistance(body, second, out _));
        }

        return (colliding, queued, worstFirst, worstSecond);
    }
}
