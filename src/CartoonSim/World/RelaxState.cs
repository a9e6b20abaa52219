namespace CartoonSim.World;

/// <summary>
/// A squash (or a slide) cut short (a pair contact frees a body from its collision): the free body leaves with the
/// squash's shape, its axis held where the squash had it, and its stretch relaxes from the squash's to the free-space
/// stretch of its speed over a bounded time (docs/model.md, "Decision (freed squash)"); if it slides on at once, to the
/// slide's stretch, its axis still held. Once the relax has run its course the pose is the ordinary held-axis free (or
/// slide) pose, so ending it changes nothing.
/// </summary>
internal struct RelaxState
{
    public bool Active;

    /// <summary>World time the relax starts (the squash was cut short there).</summary>
    public double Start;

    /// <summary>How long the relax takes (s, positive).</summary>
    public float Duration;

    /// <summary>The stretch the squash had when it was cut short.</summary>
    public float From;

    /// <summary>World time the relax ends.</summary>
    public readonly double End => Start + Duration;

    /// <summary>The stretch at world time <paramref name="time"/> for the free-space stretch <paramref name="free"/> there.</summary>
    public readonly float StretchAt(double time, float free) => Blend(From, free, Weight(time - Start, Duration));

    /// <summary>
    /// How far (0 to 1) the relax has gone <paramref name="elapsed"/> seconds after its start: smoothstep
    /// <c>3u² - 2u³</c> of <c>u = elapsed / duration</c> (clamped), so the shape leaves the squash and meets the free
    /// stretch without a kink; it rises monotonically, at most 1.5 / duration per second.
    /// </summary>
    public static float Weight(double elapsed, float duration)
    {
        float u = (float)(elapsed / duration);
        if (!(u > 0f))
        {
            return 0f;
        }

        if (!(u < 1f))
        {
            return 1f;
        }

        return u * u * (3f - 2f * u);
    }

    /// <summary>The stretch part <paramref name="weight"/> of the way from the squash's <paramref name="from"/> to the free stretch <paramref name="free"/>.</summary>
    public static float Blend(float from, float free, float weight) => weight >= 1f ? free : from + weight * (free - from);
}
