using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Driven bodies: the game's own physics owns the motion and sets it every step (<see cref="Drive(BodyId, Vector3, Vector3)"/>);
/// CartoonSim computes the cartoon pose on top of it (stretch along velocity, alignment with the forward switch, the
/// collision phases at reported impacts, rest), keeping the drawn shape out of the contact planes. See docs/model.md,
/// "Driven bodies".
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Host speed (m/s) under which a supported driven body comes to rest.</summary>
    internal const float DrivenRestSpeed = 0.02f;

    /// <summary>Host speed (m/s) above which a resting driven body wakes (twice the rest speed and more: no flicker).</summary>
    internal const float DrivenWakeSpeed = 0.05f;

    /// <summary>Normal approach speed (m/s) under which a reported impact is only a touching contact (it squashes nothing).</summary>
    internal const float MinDrivenImpactSpeed = 0.05f;

    /// <summary>Time constant (s) with which the drawn centre's offset from the host's blends back to zero once nothing holds it.</summary>
    internal const float DrivenBlendTime = 0.05f;

    /// <summary>Gap (m) within which a host body touches a collider (the hosts' contact slop), plus the host's travel in the step.</summary>
    internal const float DrivenContactDistance = 0.01f;

    private DrivenState[] _driven = Array.Empty<DrivenState>();
    private int _colliderEpoch;
    private readonly HostReportQueue _reports = new();

    /// <summary>
    /// Creates a driven body from <paramref name="def"/>: the host engine gives its motion every step with
    /// <see cref="Drive(BodyId, Vector3, Vector3, Quaternion)"/>, and every pose query (<see cref="GetPose(BodyId)"/>,
    /// <see cref="GetPose(BodyId, double)"/>, events) gives the cartoon pose drawn on top of it.
    /// </summary>
    /// <exception cref="ArgumentException">A def value is invalid; nothing is created.</exception>
    public BodyId CreateDrivenBody(in DrivenBodyDef def)
    {
        ThrowIfStepping(nameof(CreateDrivenBody));
        NoteReachChange();
        if (def.ContactSource != ContactSource.Host && def.ContactSource != ContactSource.Colliders)
        {
            throw new ArgumentOutOfRangeException("def.ContactSource", def.ContactSource, "def.ContactSource must be Host or Colliders.");
        }

        BodyId id = CreateBody(new BodyDef
        {
            Shape = def.Shape,
            Position = def.Position,
            Velocity = def.Velocity,
            Orientation = def.Orientation,
            Style = def.Style,
            Filter = def.Filter,
            UserTag = def.UserTag,
        });
        int i = id.Index;
        if (_driven.Length < _bodySlots.Length)
        {
            GrowDriven(_bodySlots.Length);
        }

        _body[i].Flags = BodyFlags.Driven;
        _clearUntil[i] = double.NegativeInfinity;
        Quaternion host = Quaternion.Normalize(def.Orientation);
        Quaternion frame = OrientationOf(i);
        Quaternion shape = def.FollowOrientation ? Quaternion.Normalize(Quaternion.Conjugate(frame) * host) : Quaternion.Identity;
        _driven[i] = new DrivenState
        {
            Source = def.ContactSource,
            FollowOrientation = def.FollowOrientation,
            PlanesStep = -1,
        };
        // A new body is in steady flight: free, on its host, holding no plane.
        _drivenFlight[i] = (byte)(DrivenSlot | SteadyFlight | (def.FollowOrientation ? FollowsHost : 0));
        SetHostState(i, def.Position, def.Velocity, def.Orientation);
        SetShapeRotation(i, shape);
        _previousShapeQx[i] = shape.X;
        _previousShapeQy[i] = shape.Y;
        _previousShapeQz[i] = shape.Z;
        _previousShapeQw[i] = shape.W;
        return id;
    }

    /// <summary>True when <paramref name="body"/> is a driven body (created with <see cref="CreateDrivenBody"/>).</summary>
    /// <exception cref="ArgumentException">The handle is null, stale or of another world.</exception>
    public bool IsDriven(BodyId body) => IsDrivenIndex(Resolve(body, nameof(body)));

    /// <summary>
    /// Sets a driven body's motion from the host for the next step: its centre and velocity, as the host's physics has them
    /// after its own step. The orientation is kept as last given.
    /// </summary>
    /// <exception cref="ArgumentException">The handle is invalid or not a driven body, or a value is non-finite or out of range; the world is unchanged.</exception>
    public void Drive(BodyId body, Vector3 position, Vector3 velocity)
    {
        int i = ResolveDriven(body);
        CheckHostMotion(position, velocity);
        SetHostState(i, position, velocity);
    }

    /// <summary>
    /// Sets a driven body's motion from the host for the next step: centre, velocity and orientation (which turns the rest
    /// shape when the body follows the host's orientation, <see cref="DrivenBodyDef.FollowOrientation"/>).
    /// </summary>
    /// <exception cref="ArgumentException">The handle is invalid or not a driven body, or a value is non-finite, out of range or not a unit quaternion; the world is unchanged.</exception>
    public void Drive(BodyId body, Vector3 position, Vector3 velocity, Quaternion orientation)
    {
        int i = ResolveDriven(body);
        CheckHostMotion(position, velocity);
        float lengthSquared = orientation.LengthSquared();
        if (!(lengthSquared >= 0.998001f && lengthSquared <= 1.002001f))
        {
            Validate.UnitQuaternion(orientation, nameof(orientation)); // throws, naming the problem (NaN fails the test above)
        }

        if (_deformation == DeformationMode.Planar && FollowsHostOrientation(i) && Vector3.Transform(Vector3.UnitZ, orientation).Z < 0.999f)
        {
            throw new ArgumentOutOfRangeException(nameof(orientation), orientation, $"{nameof(orientation)} must be a rotation about Z for Planar deformation.");
        }

        // Stored as given: it is normalised where it is read (16 at a time in the driven pass), not here once per call.
        SetHostState(i, position, velocity, orientation);
    }

    /// <summary>
    /// Reports an impact the host found for a driven body: the contact point on the surface, the unit normal away from the
    /// surface and the body's velocity relative to the surface when it hit. The outgoing velocity is the one the next
    /// <see cref="Drive(BodyId, Vector3, Vector3)"/> gives. Safe from any thread at any time, including from the host's
    /// contact callback during its own step: the report is queued and applied when the next <see cref="Step(float)"/>
    /// starts, as an impact at that step's start. Of several impacts reported for one body in a step, the one with the
    /// fastest normal approach starts the collision; every reported plane keeps the drawn shape out for that step.
    /// </summary>
    /// <exception cref="ArgumentException">The handle is invalid, not a driven body, or a body whose contacts come from colliders; a value is non-finite or out of range, or the normal is not unit; nothing is queued.</exception>
    public void ReportImpact(BodyId body, Vector3 point, Vector3 normal, Vector3 velocityIn) =>
        QueueImpact(body, point, normal, velocityIn, new Vector3(float.NaN), false);

    /// <summary>
    /// As <see cref="ReportImpact(BodyId, Vector3, Vector3, Vector3)"/>, with the host's outgoing velocity relative to the
    /// surface known (a host that reports after its step).
    /// </summary>
    /// <exception cref="ArgumentException">The handle is invalid, not a driven body, or a body whose contacts come from colliders; a value is non-finite or out of range, or the normal is not unit; nothing is queued.</exception>
    public void ReportImpact(BodyId body, Vector3 point, Vector3 normal, Vector3 velocityIn, Vector3 velocityOut) =>
        QueueImpact(body, point, normal, velocityIn, velocityOut, true);

    /// <summary>
    /// Reports that a driven body touches a surface in the coming step (a resting or sliding contact the host keeps): the
    /// plane through <paramref name="point"/> with unit <paramref name="normal"/> away from the surface keeps the drawn shape
    /// out and supports rest, without a squash. Report it every step the contact lasts. Thread-safe, as
    /// <see cref="ReportImpact(BodyId, Vector3, Vector3, Vector3)"/>.
    /// </summary>
    /// <exception cref="ArgumentException">The handle is invalid, not a driven body, or a body whose contacts come from colliders; a value is non-finite or out of range, or the normal is not unit; nothing is queued.</exception>
    public void ReportContact(BodyId body, Vector3 point, Vector3 normal)
    {
        int i = ResolveReporting(body, nameof(body));
        ValidatePosition(point, nameof(point));
        Validate.UnitVector(normal, nameof(normal));
        _reports.Add(new HostReport { Body = Handle(i), Kind = HostReportKind.Contact, Point = point, Normal = Vector3.Normalize(normal) });
    }

    /// <summary>Reports queued for the next step (approximate while other threads report).</summary>
    internal int QueuedReportCount => _reports.Count;

    private void QueueImpact(BodyId body, Vector3 point, Vector3 normal, Vector3 velocityIn, Vector3 velocityOut, bool outGiven)
    {
        int i = ResolveReporting(body, nameof(body));
        ValidatePosition(point, nameof(point));
        Validate.UnitVector(normal, nameof(normal));
        ValidateVelocity(velocityIn, nameof(velocityIn));
        if (outGiven)
        {
            ValidateVelocity(velocityOut, nameof(velocityOut));
        }

        _reports.Add(new HostReport
        {
            Body = Handle(i),
            Kind = HostReportKind.Impact,
            Point = point,
            Normal = Vector3.Normalize(normal),
            VelocityIn = velocityIn,
            VelocityOut = velocityOut,
        });
    }

    /// <summary>The checks of Drive, written so that good values pass without a square root (every host calls Drive for every body every step).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void CheckHostMotion(Vector3 position, Vector3 velocity)
    {
        if (!(MathF.Abs(position.X) <= MaxCoordinate && MathF.Abs(position.Y) <= MaxCoordinate && MathF.Abs(position.Z) <= MaxCoordinate) ||
            !(velocity.LengthSquared() <= MaxSpeed * MaxSpeed) || (_deformation == DeformationMode.Planar && velocity.Z != 0f))
        {
            RejectHostMotion(position, velocity);
        }
    }

    /// <summary>Throws for the value of Drive that failed <see cref="CheckHostMotion"/>, naming the problem (NaN fails its tests).</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private void RejectHostMotion(Vector3 position, Vector3 velocity)
    {
        ValidatePosition(position, nameof(position));
        ValidateVelocity(velocity, nameof(velocity));
    }

    /// <summary>Stores the host's centre and velocity (the velocity it had at the last step stays the body's velocity state until the step).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void SetHostState(int i, Vector3 position, Vector3 velocity)
    {
        _hostX[i] = position.X;
        _hostY[i] = position.Y;
        _hostZ[i] = position.Z;
        _hostVx[i] = velocity.X;
        _hostVy[i] = velocity.Y;
        _hostVz[i] = velocity.Z;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void SetHostState(int i, Vector3 position, Vector3 velocity, Quaternion orientation)
    {
        SetHostState(i, position, velocity);
        _hostQx[i] = orientation.X;
        _hostQy[i] = orientation.Y;
        _hostQz[i] = orientation.Z;
        _hostQw[i] = orientation.W;
    }

    private bool IsDrivenIndex(int i) => (_body[i].Flags & BodyFlags.Driven) != 0;

    /// <summary>
    /// The index of live driven body <paramref name="body"/>, for Drive (which runs for every body every step): answered from
    /// the slot and the driven-slot bit without touching the body's cold state; a call during a step, or any handle that
    /// is not a live driven body of this world, goes through the full checks and their messages.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private int ResolveDriven(BodyId body)
    {
        int i = body.Index;
        if (!_stepping && body.World == _worldId && (uint)i < (uint)_drivenFlight.Length && (uint)i < (uint)_bodyHighWater &&
            (_drivenFlight[i] & DrivenSlot) != 0 && _bodySlots[i].Generation == body.Generation && _bodySlots[i].Alive)
        {
            return i;
        }

        ThrowIfStepping(nameof(Drive));
        NoteReachChange();
        return ResolveDriven(body, nameof(body));
    }

    [MethodImpl(MethodImplOptions.NoInlining)]
    private int ResolveDriven(BodyId body, string name)
    {
        int i = Resolve(body, name);
        if ((uint)i >= (uint)_drivenFlight.Length || (_drivenFlight[i] & DrivenSlot) == 0 || !IsDrivenIndex(i))
        {
            throw new ArgumentException($"{name} ({body}) is not a driven body; create it with CreateDrivenBody.", name);
        }

        return i;
    }

    private int ResolveReporting(BodyId body, string name)
    {
        int i = ResolveDriven(body, name);
        if (_driven[i].Source != ContactSource.Host)
        {
            throw new ArgumentException($"{name} ({body}) takes its impacts from the world's colliders (ContactSource.Colliders); host reports are for ContactSource.Host bodies.", name);
        }

        return i;
    }

    /// <summary>
    /// The slowest normal approach that counts as an impact on a surface of normal <paramref name="n"/> in a step of
    /// <paramref name="dt"/>: <see cref="MinDrivenImpactSpeed"/>, and never less than 1.5 times the speed gravity adds
    /// toward the surface in one step (a host that lets its resting body fall into the floor every step reports that much).
    /// </summary>
    private float MinImpactSpeed(Vector3 n, float dt) => MathF.Max(MinDrivenImpactSpeed, -1.5f * Vector3.Dot(_gravity, n) * dt);

    private void ThrowIfDriven(int i, string name, string operation)
    {
        if (IsDrivenIndex(i))
        {
            throw new ArgumentException($"{name} is a driven body: its motion comes from the host through Drive, not {operation}.", name);
        }
    }

    /// <summary>
    /// Applies the reports queued since the last step (on the stepping thread, before any body is stepped): each reported
    /// plane becomes active for this step, and each body's strongest impact waits for its step (an approach slower than
    /// <see cref="MinImpactSpeed"/> is a touching contact).
    /// </summary>
    private void ApplyHostReports(float dt)
    {
        if (_reports.Count == 0)
        {
            return;
        }

        Span<HostReport> reports = _reports.Drain();
        for (int k = 0; k < reports.Length; k++)
        {
            ref readonly HostReport r = ref reports[k];
            if (!IsValid(r.Body))
            {
                continue; // destroyed since it was reported
            }

            int i = r.Body.Index;
            ref DrivenState d = ref _driven[i];
            _drivenFlight[i] &= unchecked((byte)~SteadyFlight); // a plane, and maybe an impact, for this step
            if (d.PlanesStep != _stepCount)
            {
                d.Planes.Clear();
                d.PlanesStep = _stepCount;
            }

            Vector3 n = r.Normal;
            Double3 point = new(r.Point);
            if (_deformation == DeformationMode.Planar)
            {
                n = Vector3.Normalize(new Vector3(n.X, n.Y, 0f) + (n.X == 0f && n.Y == 0f ? Vector3.UnitY : Vector3.Zero));
                point = new Double3(point.X, point.Y, _cz[i]);
            }

            d.Planes.Add(new ContactPlane { Point = point, Normal = n });
            if (r.Kind == HostReportKind.Impact && r.ApproachSpeed >= MinImpactSpeed(n, dt) &&
                (!d.HasPendingImpact || r.ApproachSpeed > d.PendingImpact.ApproachSpeed))
            {
                d.PendingImpact = r;
                d.PendingImpact.Normal = n;
                d.PendingImpact.Point = point.ToVector3();
                d.HasPendingImpact = true;
            }
        }
    }
}
