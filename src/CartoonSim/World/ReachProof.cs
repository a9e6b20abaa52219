namespace CartoonSim.World;

/// <summary>
/// A colliding body's cached proof that no collider but its primary one is within reach of the rest of its collision
/// (CartoonWorld.AloneInReach): not state, never in the snapshot; it only says what the per-body search would find.
/// </summary>
internal struct ReachProof
{
    /// <summary>The world's reach epoch the proof was made in (0: none); any later change of the world voids it.</summary>
    public int Epoch;

    /// <summary>The impact time of the collision it was made for.</summary>
    public double Impact;

    /// <summary>The world time it holds to (a step ending later asks again); for a failed proof, when to try again.</summary>
    public double Until;

    /// <summary>Whether it proved the primary collider alone in reach (false: the per-body path searches).</summary>
    public bool Alone;
}
