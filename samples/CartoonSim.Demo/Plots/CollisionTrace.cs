using System;
using System.Collections.Generic;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Plots;

/// <summary>
/// The Figure 1 ball's stretch through its first collision, sampled on a real world, with the collision's phase times
/// from its events.
/// </summary>
/// <param name="Times">World times of the samples, s.</param>
/// <param name="Stretches">The stretch at each time.</param>
/// <param name="Impact">Time and stretch of the impact event.</param>
/// <param name="MaxSquash">Time and stretch of the maximum squash (t_mid after the impact).</param>
/// <param name="TakeOff">Time and stretch of the take-off.</param>
public sealed record CollisionTrace(double[] Times, double[] Stretches, (double Time, double Stretch) Impact, (double Time, double Stretch) MaxSquash, (double Time, double Stretch) TakeOff)
{
    /// <summary>The step length: short, so the curve has a sample every millisecond.</summary>
    public const float Step = 1f / 1000f;

    /// <summary>
    /// Steps the shipped Figure 1 scene (<see cref="SceneLibrary.Figure1"/>) by <see cref="Step"/> to 2 s, reading
    /// <see cref="CartoonWorld.GetPose(BodyId)"/> after each step (each is exact at the step's end) and the pose at
    /// the exact time of each event (<see cref="CartoonWorld.GetPose(BodyId, double)"/> after the event's step).
    /// </summary>
    public static CollisionTrace Figure1()
    {
        SceneInstance scene = SceneLibrary.Figure1().CreateWorld();
        CartoonWorld world = scene.World;
        BodyId ball = scene.Bodies[0];
        var times = new List<double>();
        var stretches = new List<double>();
        (double, double)? impact = null, squash = null, takeOff = null;
        while (world.Time < 2.0)
        {
            scene.Step(Step);
            times.Add(world.Time);
            stretches.Add(world.GetPose(ball).Stretch);
            foreach (CartoonEvent e in world.Events)
            {
                (double, double) at = (e.Time, world.GetPose(ball, e.Time).Stretch);
                switch (e.Kind)
                {
                    case CartoonEventKind.Impact: impact ??= at; break;
                    case CartoonEventKind.MaxSquash: squash ??= at; break;
                    case CartoonEventKind.TakeOff: takeOff ??= at; break;
                }
            }
        }

        if (impact is null || squash is null || takeOff is null)
        {
            throw new InvalidOperationException("the Figure 1 ball did not complete a collision in 2 s");
        }

        return new CollisionTrace(times.ToArray(), stretches.ToArray(), impact.Value, squash.Value, takeOff.Value);
    }
}
