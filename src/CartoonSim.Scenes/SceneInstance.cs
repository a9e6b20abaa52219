using System.Collections.Generic;

namespace CartoonSim.Scenes;

/// <summary>A world created from a <see cref="SceneDef"/>, with the handles of its bodies and colliders in scene order.</summary>
public sealed class SceneInstance
{
    internal SceneInstance(SceneDef scene, CartoonWorld world, BodyId[] bodies, ColliderId[] colliders)
    {
        Scene = scene;
        World = world;
        Bodies = bodies;
        Colliders = colliders;
    }

    /// <summary>The scene the world was built from.</summary>
    public SceneDef Scene { get; }

    /// <summary>The new world, at time 0.</summary>
    public CartoonWorld World { get; }

    /// <summary>Body handles; <c>Bodies[i]</c> was created from <c>Scene.Bodies[i]</c>.</summary>
    public IReadOnlyList<BodyId> Bodies { get; }

    /// <summary>Collider handles; <c>Colliders[i]</c> was added from <c>Scene.Colliders[i]</c>.</summary>
    public IReadOnlyList<ColliderId> Colliders { get; }
}
