using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim;

/// <summary>
/// Feeds one driven body from a host engine that lists its body's contacts every tick (Godot's
/// <c>PhysicsDirectBodyState3D</c>, or any engine without begin-contact events): a contact with an object the body did not
/// touch at the last tick is an impact, at the velocity the host body had at the last tick relative to the other object;
/// every contact keeps the drawn shape out for the coming step; then <see cref="Drive"/> gives the host's motion. Call
/// <see cref="Touch"/> for each contact and then <see cref="Drive"/>, once per tick, before the world steps.
/// Allocates nothing once its sets have grown to the most objects touched at once.
/// </summary>
public sealed class HostContacts
{
    private HashSet<ulong> _touching = new(), _touchingNow = new();
    private Vector3 _velocityBefore;

    /// <summary>Feeds driven body <paramref name="body"/> of <paramref name="world"/> (made with <see cref="ContactSource.Host"/>: <see cref="Touch"/> reports to it).</summary>
    /// <exception cref="ArgumentException"><paramref name="body"/> is not a live driven body of <paramref name="world"/>.</exception>
    public HostContacts(CartoonWorld world, BodyId body)
    {
        ArgumentNullException.ThrowIfNull(world);
        if (!world.IsValid(body) || !world.IsDriven(body))
        {
            throw new ArgumentException($"{nameof(body)} ({body}) is not a live driven body of this world; create it with CreateDrivenBody.", nameof(body));
        }

        World = world;
        Body = body;
        _velocityBefore = world.GetMotion(body).Velocity;
    }

    /// <summary>The world the body lives in.</summary>
    public CartoonWorld World { get; }

    /// <summary>The driven body.</summary>
    public BodyId Body { get; }

    /// <summary>How many objects the body touched at the last <see cref="Drive"/>.</summary>
    public int TouchingCount => _touching.Count;

    /// <summary>
    /// One contact of the host body this tick: the other object's id (any id the engine keeps stable while they touch),
    /// the contact point, the unit normal away from the other object and the other object's velocity at the point. A
    /// new contact is reported as an impact (<see cref="CartoonWorld.ReportImpact(BodyId, Vector3, Vector3, Vector3)"/>),
    /// every contact as a plane (<see cref="CartoonWorld.ReportContact"/>).
    /// </summary>
    /// <exception cref="ArgumentException">A value is non-finite or out of range, or the normal is not unit; nothing is reported.</exception>
    public void Touch(ulong other, Vector3 point, Vector3 normal, Vector3 otherVelocity)
    {
        if (!_touching.Contains(other))
        {
            World.ReportImpact(Body, point, normal, _velocityBefore - otherVelocity);
        }

        World.ReportContact(Body, point, normal);
        _touchingNow.Add(other);
    }

    /// <summary>
    /// Ends the tick: the objects touched since the last call become the ones touched, and the host's motion drives the
    /// body (<see cref="CartoonWorld.Drive(BodyId, Vector3, Vector3, Quaternion)"/>; its velocity is the one the next
    /// new contact came in with).
    /// </summary>
    /// <exception cref="ArgumentException">As <see cref="CartoonWorld.Drive(BodyId, Vector3, Vector3, Quaternion)"/>; the contacts of the tick stay pending.</exception>
    public void Drive(Vector3 position, Vector3 velocity, Quaternion orientation)
    {
        World.Drive(Body, position, velocity, orientation);
        (_touching, _touchingNow) = (_touchingNow, _touching);
        _touchingNow.Clear();
        _velocityBefore = velocity;
    }
}
