using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A cylinder hanging under a kinematic box that rises and turns (FastTurningCeilingTests, TurningLiftTests): the scene
/// and the run that finds its take-off.
/// </summary>
internal static class HangingCylinder
{
    /// <summary>Gravity's magnitude (m/s², along -y).</summary>
    public const float G = 9.81f;

    /// <summary>
    /// A planar world under gravity <see cref="G"/> with a kinematic box (half extents <paramref name="boxHalfWidth"/> x
    /// 0.1 x 1 m) at the origin rising at 1e-4 m/s and turning at <paramref name="turn"/> rad/s about z, and a cylinder
    /// (r 0.368, half length 0.378, style (0.5, 2, 0.5, 0.1, 1, 0.5): k_st 0.1, k_sq 1) created at rest across its centre,
    /// which its first step pushes out of the box's underside.
    /// </summary>
    public static CartoonWorld Under(float boxHalfWidth, float turn, out BodyId body)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        ColliderDef def = ColliderDef.Box(Vector3.Zero, new Vector3(boxHalfWidth, 0.1f, 1f), Quaternion.Identity);
        def.IsKinematic = true;
        ColliderId box = world.AddCollider(def);
        world.SetKinematicVelocity(box, new Vector3(0f, 1e-4f, 0f), new Vector3(0f, 0f, turn));
        body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.368f, 0.378f),
            Style = new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 1f, 0.5f),
        });
        return world;
    }

    /// <summary>
    /// What <see cref="Run"/> saw: the first take-off's time, point and speed (NaN when none came), every event counted,
    /// and the steps that ended with the body lagging.
    /// </summary>
    public readonly record struct Outcome(double TakeOffTime, Vector3 TakeOffPoint, float TakeOffSpeed, int Events, int LaggingSteps);

    /// <summary>Steps <paramref name="world"/> <paramref name="steps"/> times by <paramref name="dt"/>, watching <paramref name="body"/>.</summary>
    public static Outcome Run(CartoonWorld world, BodyId body, float dt, int steps)
    {
        double t0 = double.NaN;
        Vector3 at = new(float.NaN);
        float v0 = float.NaN;
        int events = 0, lagging = 0;
        for (int k = 0; k < steps; k++)
        {
            world.Step(dt);
            foreach (CartoonEvent e in world.Events)
            {
                events++;
                if (e.Kind == CartoonEventKind.TakeOff && double.IsNaN(t0))
                {
                    (t0, at, v0) = (e.Time, e.Point, e.Speed);
                }
            }

            lagging += world.IsLagging(body) ? 1 : 0;
        }

        return new Outcome(t0, at, v0, events, lagging);
    }
}
