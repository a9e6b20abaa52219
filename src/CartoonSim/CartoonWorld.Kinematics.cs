using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Kinematic colliders and surface frames. Over one step a kinematic collider moves with constant linear and angular
/// velocity (from its target, or its set velocity); anything that touches it (a collision, a pending contact, a resting
/// support, a take-off plane) lives in a <see cref="Surface"/> frame that follows that actual motion.
/// </summary>
public sealed partial class CartoonWorld
{
    private float _stepDt;
    private int _kinematicMoving;

    /// <summary>Checks every kinematic collider's motion for the coming step before anything changes (a rejected step leaves the world as it was).</summary>
    private void ValidateKinematicStep(float dt)
    {
        for (int k = 0; k < _kinematicCount; k++)
        {
            ref readonly ColliderState c = ref _colliders[_kinematic[k]];
            if (c.Drive != KinematicDrive.Target)
            {
                continue;
            }

            KinematicTargetVelocity(c, dt, out Vector3 v, out Vector3 w);
            if (!(v.Length() <= MaxSpeed) || !(w.Length() <= MaxAngularSpeed) || !float.IsFinite(v.X + v.Y + v.Z + w.X + w.Y + w.Z))
            {
                throw new ArgumentOutOfRangeException(nameof(dt), dt,
                    $"dt {dt} s is too short for kinematic collider {ColliderHandle(_kinematic[k])} to reach its target: it would move at {v.Length()} m/s " +
                    $"(limit {MaxSpeed}) and turn at {w.Length()} rad/s (limit {MaxAngularSpeed}); the world is unchanged.");
            }
        }
    }

    /// <summary>Gives each kinematic collider its velocities for this step and refits its proxy to cover its sweep.</summary>
    private void BeginKinematicStep(float dt)
    {
        _stepDt = dt;
        _kinematicMoving = 0;
        for (int k = 0; k < _kinematicCount; k++)
        {
            int i = _kinematic[k];
            ref ColliderState c = ref _colliders[i];
            c.PreviousLinearVelocity = c.LinearVelocity;
            switch (c.Drive)
            {
                case KinematicDrive.Target:
                    KinematicTargetVelocity(c, dt, out c.LinearVelocity, out c.AngularVelocity);
                    break;
                case KinematicDrive.Velocity:
                    c.LinearVelocity = c.DriveLinearVelocity;
                    c.AngularVelocity = c.DriveAngularVelocity;
                    break;
                default:
                    c.LinearVelocity = Vector3.Zero;
                    c.AngularVelocity = Vector3.Zero;
                    break;
            }

            c.PreviousPosition = c.Position;
            c.PreviousOrientation = c.Orientation;
            if (c.IsMoving)
            {
                _kinematicMoving++;
                UpdateColliderProxy(i);
            }
        }

        if (_kinematicMoving > 0)
        {
            // Moved, a collider may come within any collision's reach.
            NoteReachChange();
        }
    }

    /// <summary>Puts each kinematic collider where its motion over the step takes it (exactly on its target when it had one).</summary>
    private void EndKinematicStep()
    {
        for (int k = 0; k < _kinematicCount; k++)
        {
            ref ColliderState c = ref _colliders[_kinematic[k]];
            if (c.Drive == KinematicDrive.Target)
            {
                c.Position = c.TargetPosition;
                c.Orientation = c.TargetOrientation;
                c.Drive = KinematicDrive.None;
            }
            else if (c.IsMoving)
            {
                MovedPose(c.Position, c.Orientation, c.LinearVelocity, c.AngularVelocity, _stepDt, out c.Position, out c.Orientation);
            }
        }
    }

    private static void KinematicTargetVelocity(in ColliderState c, float dt, out Vector3 linear, out Vector3 angular)
    {
        linear = (c.TargetPosition - c.Position).ToVector3() * (1f / dt);
        Quaternion delta = Quaternion.Normalize(c.TargetOrientation * Quaternion.Conjugate(c.Orientation));
        if (delta.W < 0f)
        {
            delta = Quaternion.Negate(delta);
        }

        var axis = new Vector3(delta.X, delta.Y, delta.Z);
        float sinHalf = axis.Length();
        angular = sinHalf > 1e-9f ? axis * (2f * MathF.Atan2(sinHalf, delta.W) / (sinHalf * dt)) : Vector3.Zero;
    }

    /// <summary>A pose moved for <paramref name="u"/> seconds at constant linear and angular velocity.</summary>
    private static void MovedPose(Double3 position, Quaternion orientation, Vector3 linear, Vector3 angular, double u, out Double3 movedPosition, out Quaternion movedOrientation)
    {
        movedPosition = position + new Double3(linear.X * u, linear.Y * u, linear.Z * u);
        float rate = angular.Length();
        movedOrientation = rate > 0f ? Quaternion.Normalize(Quaternion.CreateFromAxisAngle(angular / rate, (float)(rate * u)) * orientation) : orientation;
    }

    /// <summary>Collider <paramref name="c"/>'s pose at world <paramref name="time"/> (inside the running step, or the last one between steps).</summary>
    private void ColliderPoseAt(int c, double time, out Double3 position, out Quaternion orientation)
    {
        ref readonly ColliderState k = ref _colliders[c];
        if (!k.IsMoving)
        {
            position = k.Position;
            orientation = k.Orientation;
            return;
        }

        double u;
        Double3 p0;
        Quaternion q0;
        if (_stepping)
        {
            u = time - _stepStart;
            p0 = k.Position;
            q0 = k.Orientation;
        }
        else
        {
            u = time - _previousTime;
            p0 = k.PreviousPosition;
            q0 = k.PreviousOrientation;
        }

        // A lagging body's time can precede the step: the collider is where it started the step.
        u = Math.Clamp(u, 0.0, _stepDt);
        MovedPose(p0, q0, k.LinearVelocity, k.AngularVelocity, u, out position, out orientation);
    }

    /// <summary>A surface attached to collider <paramref name="c"/> at its material point <paramref name="anchor"/> at world <paramref name="time"/>.</summary>
    private Surface ColliderSurface(int c, Double3 anchor, double time)
    {
        ColliderPoseAt(c, time, out Double3 position, out Quaternion orientation);
        return new Surface
        {
            Kind = SurfaceKind.Collider,
            Index = c,
            Generation = _colliderSlots[c].Generation,
            Anchor = anchor,
            ReferenceTime = time,
            ColliderPosition = position,
            ColliderOrientation = orientation,
            FrameRotation = Quaternion.Identity,
        };
    }

    /// <summary>Where surface <paramref name="s"/>'s anchor is at world <paramref name="time"/>, how it has turned, and how it moves.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private SurfaceFrame SurfaceFrameAt(in Surface s, double time) =>
        // A static collider's frame (the common case: every colliding or resting body on a wall or a floor asks each
        // step) is fixed at the anchor, as the general case below gives it, without the call.
        s.Kind == SurfaceKind.Collider && !_colliders[s.Index].IsKinematic ? SurfaceFrame.Fixed(s.Anchor) : MovingSurfaceFrameAt(s, time);

    /// <summary><see cref="SurfaceFrameAt"/> for any surface.</summary>
    private SurfaceFrame MovingSurfaceFrameAt(in Surface s, double time)
    {
        switch (s.Kind)
        {
            case SurfaceKind.Collider:
            {
                ref readonly ColliderState k = ref _colliders[s.Index];
                if (!k.IsKinematic || (!k.IsMoving && k.Position == s.ColliderPosition && k.Orientation == s.ColliderOrientation))
                {
                    return SurfaceFrame.Fixed(s.Anchor);
                }

                ColliderPoseAt(s.Index, time, out Double3 position, out Quaternion orientation);
                Quaternion turn = Quaternion.Normalize(orientation * Quaternion.Conjugate(s.ColliderOrientation));
                // Unrotated only where the turn has no axis part: a slow turn's W rounds to 1 in float for milliseconds
                // (about 1e-3 rad), and taken as none it froze the frame: a body sliding on a box turning at 0.119 rad/s
                // kept its place while the face rose into it, 0.117 mm deep (soak world 1zX1df846-q1).
                bool unrotated = turn.X == 0f && turn.Y == 0f && turn.Z == 0f;
                Vector3 arm = (s.Anchor - s.ColliderPosition).ToVector3();
                Vector3 armNow = unrotated ? arm : Vector3.Transform(arm, turn);
                return new SurfaceFrame
                {
                    Origin = position + armNow,
                    Rotation = unrotated ? Quaternion.Identity : turn,
                    Unrotated = unrotated,
                    Velocity = k.LinearVelocity,
                    AngularVelocity = k.AngularVelocity,
                    PivotOffset = -armNow,
                };
            }

            case SurfaceKind.Frame:
            {
                double u = time - s.ReferenceTime;
                bool unrotated = s.FrameRotation == Quaternion.Identity;
                Double3 origin = s.Anchor + new Double3(s.FrameVelocity.X * u, s.FrameVelocity.Y * u, s.FrameVelocity.Z * u);
                Vector3 velocity = s.FrameVelocity;
                if (s.FrameAcceleration != Vector3.Zero && u > 0.0)
                {
                    // Falling until its fall time, on at the velocity reached from there: u_f (u - u_f / 2) a.
                    double fall = Math.Min(u, s.FrameFallTime);
                    double drop = fall * (u - 0.5 * fall);
                    origin += new Double3(s.FrameAcceleration.X * drop, s.FrameAcceleration.Y * drop, s.FrameAcceleration.Z * drop);
                    velocity += s.FrameAcceleration * (float)fall;
                }

                return new SurfaceFrame
                {
                    Origin = origin,
                    Rotation = unrotated ? Quaternion.Identity : s.FrameRotation,
                    Unrotated = unrotated,
                    Velocity = velocity,
                };
            }

            case SurfaceKind.Body:
                return BodySupportFrameAt(s, time);

            default:
                return SurfaceFrame.Fixed(s.Anchor);
        }
    }

    /// <summary>An upper bound on the speed of any point of surface <paramref name="s"/> within <paramref name="reach"/> of its anchor.</summary>
    private float SurfaceSpeedBound(in Surface s, float reach)
    {
        switch (s.Kind)
        {
            case SurfaceKind.Collider:
            {
                ref readonly ColliderState k = ref _colliders[s.Index];
                if (!k.IsMoving)
                {
                    return 0f;
                }

                float arm = (float)(s.Anchor - s.ColliderPosition).Length() + reach;
                return k.LinearVelocity.Length() + k.AngularVelocity.Length() * arm;
            }

            case SurfaceKind.Frame:
                return s.FrameVelocity.Length() + s.FrameAcceleration.Length() * s.FrameFallTime;
            case SurfaceKind.Body:
                return BodySupportSpeedBound(s, reach);
            default:
                return 0f;
        }
    }

    private bool IsColliderSurface(in Surface s, int collider) => s.Kind == SurfaceKind.Collider && !s.IsBody && s.Index == collider;

    /// <summary>
    /// Turns a collider surface into the frame of a removed collider at <paramref name="time"/>: anchored where the
    /// collider's material point is then, turned as it is then, and moving on at that point's velocity without turning,
    /// so a contact it carries goes on without a jump in position or velocity (model.md, "Decision (removed collider)").
    /// </summary>
    private void Freeze(ref Surface s, double time)
    {
        SurfaceFrame f = SurfaceFrameAt(s, time);
        s = new Surface
        {
            Kind = SurfaceKind.Frame,
            Index = -1,
            Anchor = f.Origin,
            ReferenceTime = time,
            FrameVelocity = f.PointVelocity(Vector3.Zero),
            FrameRotation = f.Rotation,
            ColliderOrientation = Quaternion.Identity,
        };
    }

    /// <summary>
    /// True when <paramref name="s"/> is the frame of a removed collider (<see cref="Freeze"/>): a collision or a pending
    /// contact plays on against it until the collision ends, but nothing rests, slides or lands on it (a take-off lift off it
    /// runs, but its end begins no collision there).
    /// (Every other frame surface is a body's contact frame.)
    /// </summary>
    private static bool IsRemovedCollider(in Surface s) => s.Kind == SurfaceKind.Frame && !s.IsBody;

    /// <summary>True when the surface still exists (a collider surface whose collider was removed and its slot reused does not).</summary>
    private bool SurfaceAlive(in Surface s) => s.Kind switch
    {
        SurfaceKind.Collider => s.Index < _colliderHighWater && _colliderSlots[s.Index].Alive && _colliderSlots[s.Index].Generation == s.Generation,
        SurfaceKind.Body => BodySupportAlive(s),
        _ => true,
    };

    /// <summary>True when surface <paramref name="s"/> can move: a kinematic collider (even when still this step), or a moving frame.</summary>
    private bool SurfaceIsKinematic(in Surface s) => s.Kind switch
    {
        SurfaceKind.Collider => _colliders[s.Index].IsKinematic,
        SurfaceKind.Frame => s.FrameVelocity != Vector3.Zero || s.FrameAcceleration != Vector3.Zero,
        SurfaceKind.Body => true,
        _ => false,
    };

    /// <summary>True when surface <paramref name="s"/> moves during the current step (a kinematic collider in motion, or a moving frame).</summary>
    private bool SurfaceMoves(in Surface s) => s.Kind switch
    {
        SurfaceKind.Collider => _colliders[s.Index].IsMoving,
        SurfaceKind.Frame => s.FrameVelocity != Vector3.Zero || s.FrameAcceleration != Vector3.Zero,
        SurfaceKind.Body => true,
        _ => false,
    };
}
