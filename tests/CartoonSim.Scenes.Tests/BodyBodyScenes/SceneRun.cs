using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Scenes.Tests.BodyBodyScenes;

/// <summary>
/// One run of a scene at 60 Hz that records what the body-body scene tests check: the deepest overlap of any two
/// bodies after every step, every body's pose after every step, and the events.
/// </summary>
internal sealed class SceneRun
{
    public const float Dt = 1f / 60f;

    private SceneRun(SceneInstance instance) => Instance = instance;

    public SceneInstance Instance { get; }

    /// <summary>Poses after each step: Poses[step][body], step 0 being the initial state.</summary>
    public List<BodyPose[]> Poses { get; } = new();

    /// <summary>Every event of the run, in step order.</summary>
    public List<CartoonEvent> Events { get; } = new();

    /// <summary>Deepest overlap (m) of any two bodies over the run, where and between which bodies.</summary>
    public (double Depth, double Time, int A, int B) DeepestOverlap { get; private set; } = (double.NegativeInfinity, 0, -1, -1);

    public static SceneRun Of(SceneDef scene, double seconds)
    {
        var run = new SceneRun(scene.CreateWorld());
        CartoonWorld world = run.Instance.World;
        IReadOnlyList<BodyId> bodies = run.Instance.Bodies;
        var shapes = new ShapeDef[bodies.Count];
        var reach = new float[bodies.Count];
        for (int i = 0; i < shapes.Length; i++)
        {
            shapes[i] = world.GetShape(bodies[i]);
            reach[i] = BoundingRadius(shapes[i]);
        }

        run.Record(shapes, reach);
        int steps = (int)Math.Round(seconds / Dt);
        for (int s = 0; s < steps; s++)
        {
            run.Instance.Step(Dt);
            run.Events.AddRange(world.Events.ToArray());
            run.Record(shapes, reach);
        }

        return run;
    }

    /// <summary>Largest distance of the rest shape from its centre.</summary>
    public static float BoundingRadius(ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => shape.Radius,
        ShapeKind.Box => shape.HalfExtents.Length(),
        ShapeKind.Cylinder => MathF.Sqrt((shape.Radius * shape.Radius) + (shape.HalfLength * shape.HalfLength)),
        _ => throw new ArgumentException($"no bound for {shape.Kind}", nameof(shape)),
    };

    private void Record(ShapeDef[] shapes, float[] reach)
    {
        CartoonWorld world = Instance.World;
        IReadOnlyList<BodyId> bodies = Instance.Bodies;
        var poses = new BodyPose[bodies.Count];
        var grow = new float[bodies.Count];
        for (int i = 0; i < poses.Length; i++)
        {
            poses[i] = world.GetPose(bodies[i]);
            Vector3 scale = poses[i].Scale;
            grow[i] = reach[i] * MathF.Max(scale.X, MathF.Max(scale.Y, scale.Z));
        }

        for (int i = 0; i < poses.Length; i++)
        {
            for (int j = i + 1; j < poses.Length; j++)
            {
                float near = grow[i] + grow[j];
                if (Vector3.DistanceSquared(poses[i].Center, poses[j].Center) >= near * near)
                {
                    continue; // bounding spheres apart
                }

                double depth = OverlapDepth.Of(poses[i], shapes[i], poses[j], shapes[j]);
                if (depth > DeepestOverlap.Depth)
                {
                    DeepestOverlap = (depth, world.Time, i, j);
                }
            }
        }

        Poses.Add(poses);
    }
}
