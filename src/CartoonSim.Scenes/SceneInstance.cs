using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;

namespace CartoonSim.Scenes;

/// <summary>
/// A world created from a <see cref="SceneDef"/>, with the handles of its bodies and colliders in scene order, and the
/// player of the scene's kinematic scripts. Velocity scripts are set once, when the world is created; path scripts
/// need <see cref="BeforeStep"/> before every step, so step with <see cref="Step"/> (or call <see cref="BeforeStep"/>
/// yourself, or <see cref="Attach"/> a <see cref="FixedStepper"/>).
/// </summary>
public sealed class SceneInstance
{
    private readonly ColliderId[] _colliders;
    private readonly int[] _paths;
    private readonly int[] _cursors;

    internal SceneInstance(SceneDef scene, CartoonWorld world, BodyId[] bodies, ColliderId[] colliders)
    {
        Scene = scene;
        World = world;
        Bodies = bodies;
        Colliders = colliders;
        _colliders = colliders;
        var paths = new List<int>();
        for (int i = 0; i < scene.Colliders.Count; i++)
        {
            if (scene.Colliders[i].Track is not null)
            {
                paths.Add(i);
            }
        }

        _paths = [.. paths];
        _cursors = new int[_paths.Length];
    }

    /// <summary>The scene the world was built from.</summary>
    public SceneDef Scene { get; }

    /// <summary>The new world, at time 0.</summary>
    public CartoonWorld World { get; }

    /// <summary>Body handles; <c>Bodies[i]</c> was created from <c>Scene.Bodies[i]</c>.</summary>
    public IReadOnlyList<BodyId> Bodies { get; }

    /// <summary>Collider handles; <c>Colliders[i]</c> was added from <c>Scene.Colliders[i]</c>.</summary>
    public IReadOnlyList<ColliderId> Colliders { get; }

    /// <summary>True when some collider follows waypoints, so every step must be preceded by <see cref="BeforeStep"/>.</summary>
    public bool HasPaths => _paths.Length > 0;

    /// <summary>
    /// Sets each waypoint-scripted collider's target to its scripted pose at the end of the coming step
    /// (<see cref="CartoonWorld.Time"/> + <paramref name="dt"/>). Colliders the game has removed are skipped. Allocates nothing.
    /// </summary>
    /// <param name="dt">The length of the coming step (s), in (0, <see cref="CartoonWorld.MaxStepSeconds"/>].</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="dt"/> is out of range; no target is set.</exception>
    public void BeforeStep(float dt)
    {
        if (!(dt > 0f) || !(dt <= CartoonWorld.MaxStepSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(dt), dt, $"dt must be in (0, {CartoonWorld.MaxStepSeconds}] seconds; got {dt}.");
        }

        double end = World.Time + dt;
        for (int k = 0; k < _paths.Length; k++)
        {
            int i = _paths[k];
            ColliderId id = _colliders[i];
            if (!World.IsValid(id))
            {
                continue;
            }

            SceneCollider collider = Scene.Colliders[i];
            collider.Track!.Sample(end, ref _cursors[k], out Vector3 position, out Quaternion orientation);
            if (collider.Kind == ColliderKind.HalfSpace)
            {
                World.MoveKinematic(id, position);
            }
            else
            {
                World.MoveKinematic(id, position, orientation);
            }
        }
    }

    /// <summary>Plays the scripts for one step and steps the world: <see cref="BeforeStep"/> then <see cref="CartoonWorld.Step(float)"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="dt"/> is out of range (see <see cref="CartoonWorld.Step(float)"/>).</exception>
    public void Step(float dt)
    {
        BeforeStep(dt);
        World.Step(dt);
    }

    /// <summary>Plays the scripts before every step <paramref name="stepper"/> takes (subscribes to <see cref="FixedStepper.BeforeStep"/>).</summary>
    /// <exception cref="ArgumentException"><paramref name="stepper"/> steps another world.</exception>
    public void Attach(FixedStepper stepper)
    {
        ArgumentNullException.ThrowIfNull(stepper);
        if (!ReferenceEquals(stepper.World, World))
        {
            throw new ArgumentException("stepper must step this scene's world.", nameof(stepper));
        }

        float dt = stepper.StepSeconds;
        stepper.BeforeStep += _ => BeforeStep(dt);
    }
}
