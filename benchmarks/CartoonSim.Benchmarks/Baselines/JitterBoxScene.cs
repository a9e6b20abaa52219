using CartoonSim.Scenes;
using System;
using CartoonSim.Benchmarks.Scenes;
using JitterWorld = Jitter2.World;
using Jitter2.Collision;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;
using Jitter2.LinearMath;

namespace CartoonSim.Benchmarks.Baselines;

/// <summary>
/// The <see cref="BenchScenes.BallInBox"/> scene rebuilt in Jitter2: the same spheres (radius, start positions,
/// velocities), the box walls as thin static boxes whose inner faces lie on the same planes, restitution 1, no
/// friction, no damping, no sleeping, and every body-body pair filtered out in the broad phase.
/// </summary>
public static class JitterBoxScene
{
    /// <summary>Wall thickness (m); the inner face sits on the CartoonSim wall plane.</summary>
    public const float WallThickness = 0.5f;

    public static JitterWorld Create(SceneDef scene)
    {
        ArgumentNullException.ThrowIfNull(scene);
        var world = new JitterWorld
        {
            Gravity = ToJitter(scene.Gravity),
            AllowDeactivation = false,
            BroadPhaseFilter = new NoBodyBodyFilter(),
        };

        float outer = BenchScenes.BoxHalfSize + WallThickness;
        float center = BenchScenes.BoxHalfSize + (0.5f * WallThickness);
        for (int axis = 0; axis < 3; axis++)
        {
            for (int side = -1; side <= 1; side += 2)
            {
                var size = new JVector(2f * outer, 2f * outer, 2f * outer);
                var position = JVector.Zero;
                if (axis == 0)
                {
                    size.X = WallThickness;
                    position.X = side * center;
                }
                else if (axis == 1)
                {
                    size.Y = WallThickness;
                    position.Y = side * center;
                }
                else
                {
                    size.Z = WallThickness;
                    position.Z = side * center;
                }

                RigidBody wall = world.CreateRigidBody();
                wall.AddShape(new BoxShape(size));
                wall.Position = position;
                wall.MotionType = MotionType.Static;
                wall.Restitution = 1f;
                wall.Friction = 0f;
            }
        }

        for (int i = 0; i < scene.Bodies.Count; i++)
        {
            SceneBody def = scene.Bodies[i];
            RigidBody body = world.CreateRigidBody();
            body.AddShape(new SphereShape(def.Shape.Radius));
            body.Position = ToJitter(def.Position);
            body.Velocity = ToJitter(def.Velocity);
            body.Restitution = def.Style.Restitution;
            body.Friction = 0f;
            body.Damping = (0f, 0f);
        }

        return world;
    }

    private static JVector ToJitter(System.Numerics.Vector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Rejects every pair of two dynamic bodies: spheres only ever collide with the walls.</summary>
    private sealed class NoBodyBodyFilter : IBroadPhaseFilter
    {
        public bool Filter(IDynamicTreeProxy proxyA, IDynamicTreeProxy proxyB)
        {
            if (proxyA is RigidBodyShape a && proxyB is RigidBodyShape b)
            {
                return a.RigidBody.MotionType != MotionType.Dynamic || b.RigidBody.MotionType != MotionType.Dynamic;
            }

            return true;
        }
    }
}
