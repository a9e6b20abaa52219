namespace CartoonSim.Tests.Reliability;

/// <summary>Steps a world until a body raises an event of a kind.</summary>
internal static class FirstEvent
{
    /// <summary>Steps <paramref name="world"/> by <paramref name="dt"/> at most <paramref name="maxSteps"/> times and returns the time of <paramref name="body"/>'s first <paramref name="kind"/> event (NaN if none came).</summary>
    public static double StepUntil(CartoonWorld world, BodyId body, CartoonEventKind kind, float dt, int maxSteps)
    {
        for (int k = 0; k < maxSteps; k++)
        {
            world.Step(dt);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body && e.Kind == kind)
                {
                    return e.Time;
                }
            }
        }

        return double.NaN;
    }
}
