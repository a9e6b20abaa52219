using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using Jitter2.Dynamics;
using Jitter2.LinearMath;
using JitterWorld = Jitter2.World;

namespace CartoonSim.Jitter2;

/// <summary>
/// Binds Jitter2 rigid bodies to driven cartoon bodies: Jitter2 keeps the physics, CartoonSim draws the cartoon pose on
/// top. A bound body's <see cref="RigidBody.BeginCollide"/> contacts become reported impacts (contact point on the other
/// body, normal away from it, velocity relative to it), each step's persistent arbiters become contact planes, and after
/// every Jitter2 step (<see cref="JitterWorld.PostStep"/>) each body's position, velocity and orientation drive its cartoon
/// body. Call <see cref="Step"/> (or step Jitter2, then the cartoon world, yourself) and draw
/// <see cref="CartoonWorld.GetPose(BodyId, double)"/>. Not thread-safe beyond what Jitter2's callbacks need: bind, unbind
/// and step from one thread.
/// </summary>
public sealed class JitterBinding : IDisposable
{
    private readonly Dictionary<RigidBody, Bound> _byBody = new();
    private readonly List<Bound> _bound = new();
    private bool _disposed;

    /// <summary>Binds bodies of <paramref name="jitter"/> to driven bodies of <paramref name="cartoon"/> (give both the same gravity).</summary>
    public JitterBinding(JitterWorld jitter, CartoonWorld cartoon)
    {
        Jitter = jitter ?? throw new ArgumentNullException(nameof(jitter));
        Cartoon = cartoon ?? throw new ArgumentNullException(nameof(cartoon));
        Jitter.PostStep += OnPostStep;
    }

    /// <summary>The Jitter2 world whose bodies drive.</summary>
    public JitterWorld Jitter { get; }

    /// <summary>The cartoon world the driven bodies live in.</summary>
    public CartoonWorld Cartoon { get; }

    /// <summary>Bound bodies.</summary>
    public int Count => _bound.Count;

    /// <summary>Report every arbiter a bound body keeps as a contact plane each step (default true): the drawn shape stays out of what it rests or slides on.</summary>
    public bool ReportContacts { get; set; } = true;

    /// <summary>
    /// Binds <paramref name="body"/> (one sphere, box or cylinder shape, see <see cref="JitterShapes.RestShapeOf"/>) to a new
    /// driven body with <paramref name="style"/> that follows the body's orientation.
    /// </summary>
    /// <exception cref="ArgumentException">The body is already bound, or its shape gives no rest shape.</exception>
    public BodyId Bind(RigidBody body, in CartoonStyle style)
    {
        ArgumentNullException.ThrowIfNull(body);
        var def = new DrivenBodyDef { Shape = JitterShapes.RestShapeOf(body, out Quaternion shapeToBody), Style = style };
        return Bind(body, def, shapeToBody);
    }

    /// <summary>
    /// Binds <paramref name="body"/> to a new driven body made from <paramref name="def"/> (its shape, style, filter, contact
    /// source, orientation following and tag; the position, velocity and orientation come from the body).
    /// <paramref name="shapeToBody"/> turns the rest shape into the body's frame.
    /// </summary>
    /// <exception cref="ArgumentException">The body is already bound, or a def value is invalid.</exception>
    public BodyId Bind(RigidBody body, in DrivenBodyDef def, Quaternion shapeToBody)
    {
        ArgumentNullException.ThrowIfNull(body);
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_byBody.ContainsKey(body))
        {
            throw new ArgumentException("body is already bound.", nameof(body));
        }

        Validate(shapeToBody);
        DrivenBodyDef made = def;
        made.Position = body.Position.ToNumerics();
        made.Velocity = body.Velocity.ToNumerics();
        made.Orientation = Quaternion.Normalize(body.Orientation.ToNumerics() * shapeToBody);
        BodyId id = Cartoon.CreateDrivenBody(made);
        var bound = new Bound(this, body, id, Quaternion.Normalize(shapeToBody), def.ContactSource == ContactSource.Host);
        _byBody.Add(body, bound);
        _bound.Add(bound);
        if (def.ContactSource == ContactSource.Host)
        {
            body.BeginCollide += bound.OnBeginCollide;
        }

        return id;
    }

    /// <summary>Unbinds <paramref name="body"/> and destroys its driven body; false when it was not bound.</summary>
    public bool Unbind(RigidBody body)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (!_byBody.Remove(body, out Bound? bound))
        {
            return false;
        }

        _bound.Remove(bound);
        body.BeginCollide -= bound.OnBeginCollide;
        if (Cartoon.IsValid(bound.Id))
        {
            Cartoon.DestroyBody(bound.Id);
        }

        return true;
    }

    /// <summary>The driven body bound to <paramref name="body"/>, if any.</summary>
    public bool TryGetBody(RigidBody body, out BodyId id)
    {
        ArgumentNullException.ThrowIfNull(body);
        bool found = _byBody.TryGetValue(body, out Bound? bound);
        id = found ? bound!.Id : default;
        return found;
    }

    /// <summary>
    /// Mirrors a static Jitter2 body of boxes as colliders of the cartoon world, so the stretched shapes are kept out of it
    /// from the first frame they reach it (before Jitter2 finds a contact for the rigid body).
    /// </summary>
    /// <exception cref="ArgumentException">The body is not static or not made of boxes.</exception>
    public ColliderId[] AddStaticColliders(RigidBody body)
    {
        ColliderDef[] defs = JitterShapes.CollidersOf(body);
        var ids = new ColliderId[defs.Length];
        for (int k = 0; k < defs.Length; k++)
        {
            ids[k] = Cartoon.AddCollider(defs[k]);
        }

        return ids;
    }

    /// <summary>Steps Jitter2 by <paramref name="dt"/> (which drives every bound body), then the cartoon world by the same.</summary>
    public void Step(float dt, bool multiThread = false)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        Jitter.Step(dt, multiThread);
        Cartoon.Step(dt);
    }

    /// <summary>Drives every bound body from its Jitter2 state now, and reports its arbiters (what each Jitter2 step's end does).</summary>
    public void Sync()
    {
        for (int k = 0; k < _bound.Count; k++)
        {
            Bound b = _bound[k];
            if (!Cartoon.IsValid(b.Id))
            {
                continue; // destroyed through the cartoon world: the binding just stops driving it
            }

            RigidBody body = b.Body;
            if (ReportContacts && b.ReportsContacts)
            {
                foreach (Arbiter arbiter in body.Contacts)
                {
                    if (TryContact(arbiter, body, out Vector3 point, out Vector3 normal, out _))
                    {
                        Cartoon.ReportContact(b.Id, point, normal);
                    }
                }
            }

            Quaternion orientation = body.Orientation.ToNumerics() * b.ShapeToBody;
            Cartoon.Drive(b.Id, body.Position.ToNumerics(), body.Velocity.ToNumerics(), Quaternion.Normalize(orientation));
        }
    }

    /// <summary>Stops listening to Jitter2 (the driven bodies stay in the cartoon world).</summary>
    public void Dispose()
    {
        if (_disposed)
        {
            return;
        }

        _disposed = true;
        Jitter.PostStep -= OnPostStep;
        foreach (Bound b in _bound)
        {
            b.Body.BeginCollide -= b.OnBeginCollide;
        }
    }

    private void OnPostStep(global::Jitter2.TimeStep step) => Sync();

    /// <summary>
    /// The contact plane an arbiter gives <paramref name="self"/>: the mean of its valid contact points on the other body,
    /// the normal away from the other body, and the other body's velocity there. False when no contact point is valid.
    /// </summary>
    internal static bool TryContact(Arbiter arbiter, RigidBody self, out Vector3 point, out Vector3 normal, out Vector3 surfaceVelocity)
    {
        ref ContactData data = ref arbiter.Handle.Data;
        bool selfFirst = arbiter.Body1 == self;
        RigidBody other = selfFirst ? arbiter.Body2 : arbiter.Body1;
        uint valid = data.UsageMask & ContactData.MaskContactAll;
        JVector sum = JVector.Zero;
        JVector n = JVector.Zero;
        int count = 0;
        for (int k = 0; k < 4; k++)
        {
            if ((valid & (1u << k)) == 0)
            {
                continue;
            }

            ref ContactData.Contact c = ref Contact(ref data, k);
            sum += other.Position + (selfFirst ? c.RelativePosition2 : c.RelativePosition1);
            if (count == 0)
            {
                n = c.Normal;
            }

            count++;
        }

        if (count == 0)
        {
            point = normal = surfaceVelocity = Vector3.Zero;
            return false;
        }

        point = sum.ToNumerics() / count;
        // A positive normal impulse pushes Body2 along the normal: away from Body1.
        normal = Vector3.Normalize(selfFirst ? -n.ToNumerics() : n.ToNumerics());
        surfaceVelocity = other.Velocity.ToNumerics() + Vector3.Cross(other.AngularVelocity.ToNumerics(), point - other.Position.ToNumerics());
        return float.IsFinite(point.X + point.Y + point.Z + normal.X + normal.Y + normal.Z);
    }

    private static ref ContactData.Contact Contact(ref ContactData data, int k)
    {
        switch (k)
        {
            case 0: return ref data.Contact0;
            case 1: return ref data.Contact1;
            case 2: return ref data.Contact2;
            default: return ref data.Contact3;
        }
    }

    private static void Validate(Quaternion q)
    {
        float length = q.Length();
        if (!(MathF.Abs(length - 1f) <= 1e-3f))
        {
            throw new ArgumentOutOfRangeException("shapeToBody", q, $"shapeToBody must be a unit quaternion (length 1 +/- 1e-3), got length {length}.");
        }
    }

    /// <summary>One bound body: its cartoon handle, the rest shape's turn into its frame, and its contact callback.</summary>
    private sealed class Bound
    {
        public Bound(JitterBinding owner, RigidBody body, BodyId id, Quaternion shapeToBody, bool reportsContacts)
        {
            Owner = owner;
            Body = body;
            Id = id;
            ShapeToBody = shapeToBody;
            ReportsContacts = reportsContacts;
        }

        public JitterBinding Owner { get; }

        public RigidBody Body { get; }

        public BodyId Id { get; }

        public Quaternion ShapeToBody { get; }

        /// <summary>True for a body whose impacts the host reports (a <see cref="ContactSource.Colliders"/> body takes no reports).</summary>
        public bool ReportsContacts { get; }

        /// <summary>A new contact pair: an impact at the mean contact point, with the velocity relative to the other body there.</summary>
        public void OnBeginCollide(Arbiter arbiter)
        {
            if (!Owner.Cartoon.IsValid(Id) || !TryContact(arbiter, Body, out Vector3 point, out Vector3 normal, out Vector3 surface))
            {
                return;
            }

            Vector3 relative = Body.Velocity.ToNumerics() - surface;
            if (Vector3.Dot(relative, normal) < 0f)
            {
                Owner.Cartoon.ReportImpact(Id, point, normal, relative);
            }
            else
            {
                Owner.Cartoon.ReportContact(Id, point, normal);
            }
        }
    }
}
