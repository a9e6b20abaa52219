using CartoonSim.Scenes;
using System;
using System.Numerics;
using JitterWorld = Jitter2.World;
using Jitter2.Collision;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;
using Jitter2.LinearMath;

namespace CartoonSim.Benchmarks.Baselines;

/// <summary>
/// A box scene (<see cref="Scenes.BenchScenes.BallInBox"/>, <see cref="Scenes.BenchScenes.BodyBodyBox"/>) rebuilt in
/// Jitter2: the same spheres (radius, start positions, velocities), each half-space wall of the scene as a thin static
/// box whose inner face lies on the wall's plane, restitution from the body style (1 on the walls), no friction, no
/// damping, no sleeping, default solver iterations and one substep.
/// </summary>
public static class JitterBoxScene
{
    /// <summary>Wall thickness (m); the inner face sits on the CartoonSim wall plane.</summary>
    public const float WallThickness = 0.5f;

    /// <summary>
    /// Builds the Jitter2 world for <paramref name="scene"/>. With <paramref name="bodyBodyContacts"/> false every pair
    /// of two dynamic bodies is rejected inside Jitter2's dynamic tree (<see cref="DynamicTree.Filter"/>, the earliest
    /// filter: such pairs never enter the potential-pair set), so the spheres only ever collide with the walls, like
    /// CartoonSim's bodies; with it true the spheres collide with each other as usual.
    /// </summary>
    /// <exception cref="ArgumentException">A collider of the scene is not an axis-aligned half-space.</exception>
    public static JitterWorld Create(SceneDef scene, bool bodyBodyContacts = false)
    {
        ArgumentNullException.ThrowIfNull(scene);
        var world = new JitterWorld
        {
            Gravity = ToJitter(scene.Gravity),
            AllowDeactivation = false,
        };
        if (!bodyBodyContacts)
        {
            // Set before any proxy is added, so the potential-pair set never holds a sphere-sphere pair.
            world.DynamicTree.Filter = WallContactsOnly;
        }

        float extent = Scenes.BenchScenes.BoxHalfSizeOf(scene) + WallThickness;
        for (int c = 0; c < scene.Colliders.Count; c++)
        {
            SceneCollider collider = scene.Colliders[c];
            if (collider.Kind != CartoonSim.Colliders.ColliderKind.HalfSpace)
            {
                throw new ArgumentException($"colliders[{c}] is a {collider.Kind}; only axis-aligned half-spaces are rebuilt.", nameof(scene));
            }

            Vector3 normal = Vector3.Normalize(collider.Normal);
            int axis = MathF.Abs(normal.X) > 0.999f ? 0 : MathF.Abs(normal.Y) > 0.999f ? 1 : MathF.Abs(normal.Z) > 0.999f ? 2 : -1;
            if (axis < 0)
            {
                throw new ArgumentException($"colliders[{c}] has normal {collider.Normal}; only axis-aligned half-spaces are rebuilt.", nameof(scene));
            }

            // The solid lies against the normal: the box sits behind the plane, its inner face on it.
            Vector3 center = collider.Position - (0.5f * WallThickness * normal);
            var size = new JVector(2f * extent, 2f * extent, 2f * extent);
            var position = new JVector(0f, 0f, 0f);
            switch (axis)
            {
                case 0: size.X = WallThickness; position.X = center.X; break;
                case 1: size.Y = WallThickness; position.Y = center.Y; break;
                default: size.Z = WallThickness; position.Z = center.Z; break;
            }

            RigidBody wall = world.CreateRigidBody();
            wall.AddShape(new BoxShape(size));
            wall.Position = position;
            wall.MotionType = MotionType.Static;
            wall.Restitution = 1f;
            wall.Friction = 0f;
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

    /// <summary>
    /// The dynamic-tree filter of the wall-only scene: Jitter2's default rule (no pair of two shapes of one body)
    /// plus no pair of two dynamic bodies. False rejects the pair.
    /// </summary>
    public static bool WallContactsOnly(IDynamicTreeProxy proxyA, IDynamicTreeProxy proxyB)
    {
        if (proxyA is RigidBodyShape a && proxyB is RigidBodyShape b)
        {
            return a.RigidBody != b.RigidBody &&
                   (a.RigidBody.MotionType != MotionType.Dynamic || b.RigidBody.MotionType != MotionType.Dynamic);
        }

        return true;
    }

    private static JVector ToJitter(Vector3 v) => new(v.X, v.Y, v.Z);
}
