using System.Numerics;

namespace CartoonSim.Collision;

/// <summary>
/// The straight segment from <see cref="A"/> to <see cref="B"/> as a convex set: the path a push moves a body's centre
/// along, tested against a collider to tell a push out of it from one through it.
/// </summary>
internal readonly struct Segment : IConvex
{
    /// <summary>Where the segment starts (world).</summary>
    public readonly Vector3 A;

    /// <summary>Where the segment ends (world).</summary>
    public readonly Vector3 B;

    /// <summary>The segment from <paramref name="a"/> to <paramref name="b"/>.</summary>
    public Segment(Vector3 a, Vector3 b)
    {
        A = a;
        B = b;
    }

    /// <inheritdoc />
    public Vector3 Support(Vector3 dWorld) => Vector3.Dot(dWorld, B) > Vector3.Dot(dWorld, A) ? B : A;

    /// <inheritdoc />
    public Vector3 Center => 0.5f * (A + B);
}
