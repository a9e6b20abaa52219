using System;

namespace CartoonSim.Demo.Headless;

/// <summary>Which instants a strobe (time-lapse) picture samples, and how it lays the ghosts out.</summary>
public sealed record StrobeOptions
{
    /// <summary>Simulation frame rate (frames per second).</summary>
    public int Fps { get; init; } = 60;

    /// <summary>Sample every this many frames (0 = no periodic samples).</summary>
    public int EveryFrames { get; init; } = 8;

    /// <summary>While any body is in a collision, sample every this many frames instead (0 = as <see cref="EveryFrames"/>).</summary>
    public int CollisionEveryFrames { get; init; }

    /// <summary>Also sample at the exact time of every impact, maximum squash and take-off.</summary>
    public bool AtEvents { get; init; } = true;

    /// <summary>First sampled time (s).</summary>
    public double From { get; init; }

    /// <summary>Last simulated and sampled time (s).</summary>
    public double To { get; init; } = 3;

    /// <summary>
    /// Lay ghost <c>i</c> out <c>i * Spread</c> metres along +X (0 = where the body was). A vertical bounce needs it,
    /// or every ghost would land on the same spot.
    /// </summary>
    public float Spread { get; init; }

    /// <summary>
    /// When set, the window is re-centred on each scene's first impact: <see cref="From"/> = impact - Before and
    /// <see cref="To"/> = impact + After (found by a throw-away run), so different drops show the same moments.
    /// </summary>
    public (double Before, double After)? AroundFirstImpact { get; init; }

    /// <summary>Fade of the oldest ghost (1 = every ghost as strong as the last).</summary>
    public float OldestOpacity { get; init; } = 0.45f;

    /// <summary>Checks the values.</summary>
    public void Validate()
    {
        if (Fps < 1 || Fps > 10_000)
        {
            throw new ArgumentOutOfRangeException(nameof(Fps), Fps, "fps must be in [1, 10000]");
        }

        if (EveryFrames < 0 || CollisionEveryFrames < 0)
        {
            throw new ArgumentOutOfRangeException(nameof(EveryFrames), "frame intervals must be >= 0");
        }

        if (EveryFrames == 0 && !AtEvents)
        {
            throw new ArgumentException("a strobe needs periodic samples (--every K) or event samples (--events)");
        }

        if (!(From >= 0) || !(To > From) || To > 3600)
        {
            throw new ArgumentOutOfRangeException(nameof(To), "need 0 <= from < to <= 3600 s");
        }
    }
}
