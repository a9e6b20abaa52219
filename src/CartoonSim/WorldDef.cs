using System.Numerics;

namespace CartoonSim;

/// <summary>Everything needed to create a <see cref="CartoonWorld"/>. <c>new WorldDef()</c> gives earth gravity along -Y in 3D.</summary>
public struct WorldDef
{
    /// <summary>Creates a def with sensible defaults.</summary>
    public WorldDef()
    {
    }

    /// <summary>Gravity (m/s^2), shared by every body (paper §3: global).</summary>
    public Vector3 Gravity { get; set; } = new(0f, -9.81f, 0f);

    /// <summary>Volume-preserving 3D deformation, or area-preserving deformation for 2D games in the XY plane.</summary>
    public DeformationMode Deformation { get; set; } = DeformationMode.Volume;

    /// <summary>Body slots reserved up front; the world grows past it (allocating) only when more bodies are created.</summary>
    public int BodyCapacity { get; set; } = 64;

    /// <summary>Collider slots reserved up front.</summary>
    public int ColliderCapacity { get; set; } = 64;

    /// <summary>Events reserved per step up front; the buffer grows only when a step produces more.</summary>
    public int EventCapacity { get; set; } = 256;

    /// <summary>
    /// Threads a step may use, in [1, 64] (default 1). Bodies that cannot meet this step are split into contiguous
    /// ranges stepped on the thread pool, with results identical to one thread; worlds under 1,024 bodies always use one.
    /// An <see cref="IImpactResponse"/> must then be safe to call from several threads at once.
    /// </summary>
    public int WorkerCount { get; set; } = 1;

    /// <summary>Largest number of collision events one body may start in one step (guards degenerate resting contact).</summary>
    public int MaxEventsPerBodyPerStep { get; set; } = 64;

    /// <summary>
    /// When true, cartoon bodies also collide with each other (default false: bodies meet only colliders). Preview:
    /// pairs, sparse crowds and small stacks on a floor work; dense crowds and pours still overlap (docs/model.md, "Body–body contact").
    /// </summary>
    public bool BodyContacts { get; set; }
}
