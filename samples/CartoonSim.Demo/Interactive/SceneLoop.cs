using System;
using System.Collections.Generic;

namespace CartoonSim.Demo.Interactive;

/// <summary>
/// When a looping scene (the paper's figures) starts over: once every body of every world has been at rest
/// (<see cref="BodyMode.Rest"/>) for <see cref="HoldSeconds"/>, or once the scene has run <see cref="MaxSeconds"/>
/// whatever its bodies do (a style edited to bounce for ever still loops).
/// </summary>
public sealed class SceneLoop
{
    private double _restedFor;

    /// <summary>Creates the rule.</summary>
    /// <param name="holdSeconds">How long the settled scene stays on screen before it restarts (s, &gt;= 0).</param>
    /// <param name="maxSeconds">Longest run of the scene (s, &gt; 0).</param>
    public SceneLoop(double holdSeconds = 1.5, double maxSeconds = 30)
    {
        if (!(holdSeconds >= 0) || !double.IsFinite(holdSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(holdSeconds), holdSeconds, "holdSeconds must be finite and >= 0");
        }

        if (!(maxSeconds > 0) || !double.IsFinite(maxSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(maxSeconds), maxSeconds, "maxSeconds must be finite and > 0");
        }

        HoldSeconds = holdSeconds;
        MaxSeconds = maxSeconds;
    }

    /// <summary>Seconds a settled scene stays on screen before it restarts.</summary>
    public double HoldSeconds { get; }

    /// <summary>Longest run of the scene (s).</summary>
    public double MaxSeconds { get; }

    /// <summary>How long every body has been at rest (s), as of the last <see cref="Observe"/>.</summary>
    public double RestedFor => _restedFor;

    /// <summary>Starts counting afresh (the scene was reloaded).</summary>
    public void Reset() => _restedFor = 0;

    /// <summary>Looks at the worlds after a step of <paramref name="dt"/> seconds; true when the scene should restart.</summary>
    public bool Observe(IReadOnlyList<CartoonWorld> worlds, double dt)
    {
        ArgumentNullException.ThrowIfNull(worlds);
        bool allResting = true;
        double time = 0;
        foreach (CartoonWorld world in worlds)
        {
            time = Math.Max(time, world.Time);
            foreach (BodyId body in world.Bodies)
            {
                allResting &= world.GetMode(body) == BodyMode.Rest;
            }
        }

        _restedFor = allResting ? _restedFor + dt : 0;
        return (allResting && _restedFor >= HoldSeconds) || time >= MaxSeconds;
    }
}
