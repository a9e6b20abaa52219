using System.Numerics;

namespace CartoonSim;

/// <summary>
/// One thing that happened during <see cref="CartoonWorld.Step(float)"/>. Events are delivered through
/// <see cref="CartoonWorld.Events"/>, a transient span valid only until the next step.
/// </summary>
public readonly struct CartoonEvent
{
    internal CartoonEvent(CartoonEventKind kind, BodyId body, ColliderId collider, double time, Vector3 point, Vector3 normal, float speed)
    {
        Kind = kind;
        Body = body;
        Collider = collider;
        Time = time;
        Point = point;
        Normal = normal;
        Speed = speed;
    }

    internal CartoonEvent(CartoonEventKind kind, BodyId body, ColliderId collider, double time, Vector3 point, Vector3 normal, float speed, BodyId otherBody)
        : this(kind, body, collider, time, point, normal, speed)
    {
        OtherBody = otherBody;
    }

    /// <summary>What happened.</summary>
    public CartoonEventKind Kind { get; }

    /// <summary>The body it happened to.</summary>
    public BodyId Body { get; }

    /// <summary>The collider involved (null handle for take-off from a removed collider, or wake by the game).</summary>
    public ColliderId Collider { get; }

    /// <summary>World time of the event (s), inside the step that produced it.</summary>
    public double Time { get; }

    /// <summary>Contact point (m), for impacts and queued contacts; the centre otherwise.</summary>
    public Vector3 Point { get; }

    /// <summary>Contact normal pointing away from the collider (zero where not applicable).</summary>
    public Vector3 Normal { get; }

    /// <summary>Impact: normal approach speed (m/s; between two bodies, their closing speed); take-off: outgoing speed; otherwise the body's speed.</summary>
    public float Speed { get; }

    /// <summary>The other cartoon body of a body–body contact (impact, pending contact, maximum squash, take-off), or the null handle.</summary>
    public BodyId OtherBody { get; }
}
