using System;

namespace CartoonSim.Tests.Reliability;

/// <summary>Steps a world and counts one body's take-offs and events a step: how a pinch that hands a body between two surfaces shows.</summary>
internal static class TakeOffCount
{
    /// <summary>
    /// Steps <paramref name="world"/> <paramref name="steps"/> times by <paramref name="dt"/>: the time of
    /// <paramref name="body"/>'s last take-off (NaN if none), its take-offs, the most events it raised in one step and
    /// the steps it ended behind world time.
    /// </summary>
    public static (double LeftAt, int TakeOffs, int Most, int Lagged) Step(CartoonWorld world, BodyId body, float dt, int steps)
    {
        double leftAt = double.NaN;
        int most = 0, lagged = 0, takeOffs = 0;
        for (int k = 0; k < steps; k++)
        {
            world.Step(dt);
            int events = 0;
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body)
                {
                    events++;
                    if (e.Kind == CartoonEventKind.TakeOff)
                    {
                        leftAt = e.Time;
                        takeOffs++;
                    }
                }
            }

            most = Math.Max(most, events);
            lagged += world.IsLagging(body) ? 1 : 0;
        }

        return (leftAt, takeOffs, most, lagged);
    }
}
