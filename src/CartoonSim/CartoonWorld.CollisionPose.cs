using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The collision-mode pose (paper §3.4): rotate the impact pose about the contact point, deform about the centre, keep
/// the touching material point on the contact point (stick), push along the normal until the body just touches the
/// contact plane, all in the frame of the surface touched; then push tangentially out of any pending surface (§3.6).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Sets colliding body <paramref name="i"/>'s pose to its collision pose at world time <paramref name="time"/>.</summary>
    private void EvaluateCollision(int i, double time)
    {
        CollisionPose(i, time, out TrajectoryPose pose, out Quaternion q, out float s);
        SetCenter(i, pose.Center);
        SetOrientation(i, q);
        _stretch[i] = s;
    }

    /// <summary>The collision-mode pose of body <paramref name="i"/> at <paramref name="time"/>, pending surfaces pushed out.</summary>
    private void CollisionPose(int i, double time, out TrajectoryPose pose, out Quaternion q, out float s)
    {
        ref readonly CollisionState c = ref _collision[i];
        float tau = Math.Clamp((float)(time - c.StartTime), 0f, c.Duration);
        ref readonly CollisionInterpolation interp = ref c.Interpolation;
        s = interp.StretchAt(tau);
        float squashTurn = c.TurnMid > 0f ? MathF.Min(tau / c.TurnMid, 1f) : 1f;
        float stretchTurn = c.Duration > c.TurnMid ? Math.Clamp((tau - c.TurnMid) / (c.Duration - c.TurnMid), 0f, 1f) : 1f;
        Quaternion turn = Quaternion.Identity;
        if (c.SquashTurnAngle != 0f)
        {
            turn = Quaternion.CreateFromAxisAngle(c.SquashTurnAxis, c.SquashTurnAngle * squashTurn);
        }

        if (c.StretchTurnAngle != 0f && stretchTurn > 0f)
        {
            turn = Quaternion.CreateFromAxisAngle(c.StretchTurnAxis, c.StretchTurnAngle * stretchTurn) * turn;
        }

        // Everything relative to the contact point, in the surface's frame as it was at impact.
        Quaternion local = c.Straight ? c.OrientationAtImpact : Quaternion.Normalize(turn * c.OrientationAtImpact);
        Vector3 center = c.Straight ? c.CenterOffset : Vector3.Transform(c.CenterOffset, turn);
        var affine = Affine.FromRotationScale(local, Stretch.Scale(s, _deformation), center);
        Vector3 n = c.Normal;
        if (!c.Straight)
        {
            // Stick: the touching material point keeps its place along the surface (no sliding). A straight bounce
            // needs none, and skipping it keeps float noise from walking the body along the surface.
            Vector3 slide = -affine.Transform(c.LocalContact);
            center += slide - Vector3.Dot(slide, n) * n;
            affine.T = center;
        }

        // Push along n until the deepest point lies on the contact plane (through the origin here): touching, not penetrating.
        Vector3 deepest = ShapeSupport.SupportWorld(_shape[i], affine, -n);
        center -= Vector3.Dot(deepest, n) * n;
        if (_deformation == DeformationMode.Planar)
        {
            center.Z = c.CenterOffset.Z;
        }

        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        q = frame.Unrotated ? local : Quaternion.Normalize(frame.Rotation * local);
        pose.Center = frame.Origin + frame.Rotate(center);
        pose.Local = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), Vector3.Zero);
        if (_pending[i].Count > 0)
        {
            ResolvePendingContacts(i, time, frame.Rotate(n), ref pose);
        }
    }

    /// <summary>Pushes the body out of each pending surface it penetrates, tangentially to the primary surface (normal <paramref name="primary"/>).</summary>
    private void ResolvePendingContacts(int i, double time, Vector3 primary, ref TrajectoryPose pose)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        for (int k = 0; k < pending.Count; k++)
        {
            PendingContact p = pending[k];
            SurfaceFrame f = SurfaceFrameAt(p.Surface, time);
            Vector3 n2 = f.Rotate(p.Normal);
            Vector3 deepest = ShapeSupport.SupportWorld(_shape[i], pose.Local, -n2);
            float penetration = -((float)Double3.Dot(pose.Center - f.Origin, n2) + Vector3.Dot(deepest, n2));
            if (penetration <= 0f)
            {
                continue;
            }

            Vector3 tangent = n2 - Vector3.Dot(n2, primary) * primary;
            float length = tangent.Length();
            // Nearly parallel planes are treated as parallel: a tangential push of penetration / length would be huge
            // (and faster than the collision's point-speed bound allows for).
            if (length < 0.1f)
            {
                // The pending surface is parallel to the primary one: only the normal push can separate them. Facing
                // planes squeeze the body: a static surface is never given up for a moving one, so the push into a static
                // primary is left undone (a kinematic collider closing on it penetrates the body instead), while a body
                // carried by a kinematic primary into a wall is held by the wall.
                if (Vector3.Dot(n2, primary) < 0f && !SurfaceIsKinematic(_collision[i].Surface))
                {
                    continue;
                }

                pose.Center = pose.Center + penetration * n2;
                continue;
            }

            // Moving along the tangent by x closes the gap by x (tangent . n2) = x * length (at most 10 x).
            pose.Center = pose.Center + tangent * (penetration / (length * length));
            if (_deformation == DeformationMode.Planar)
            {
                pose.Center = new Double3(pose.Center.X, pose.Center.Y, _cz[i]);
            }
        }
    }

    /// <summary>A colliding body's pose over local time, as the collision mode sets it: what other colliders see while it squashes.</summary>
    private struct CollisionTrajectory : IBodyTrajectory
    {
        public CartoonWorld World;
        public int Body;

        /// <summary>World time at local time 0.</summary>
        public double Start;

        /// <summary>The collision's local time at local time 0 (s since impact).</summary>
        public float Age;

        public CollisionInterpolation Interpolation;
        public float TurnMid;
        public float Duration;
        public float SquashAngle;
        public float StretchAngle;

        /// <summary>Distance of the centre from the pivot at impact, and the bounding radius (m).</summary>
        public float Arm;
        public float Radius;
        public float MaxScale;
        public DeformationMode Deformation;
        public int Pending;

        /// <summary>Upper bound on the speed of the surface's points the body can touch (m/s).</summary>
        public float SurfaceSpeed;

        public float ReachRadius;

        public readonly float Reach => ReachRadius;

        public readonly double JumpTime => double.PositiveInfinity;

        public readonly void PoseAt(double tau, out TrajectoryPose pose) => World.CollisionPose(Body, Start + tau, out pose, out _, out _);

        public readonly Vector3 CenterVelocity(double tau)
        {
            const double H = 1e-4;
            PoseAt(tau, out TrajectoryPose a);
            PoseAt(tau + H, out TrajectoryPose b);
            return ((b.Center - a.Center) * (1.0 / H)).ToVector3();
        }

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => MaxDisplacement(t0, t1);

        /// <summary>
        /// A bound from how far the collision's parameters actually move over the interval (not their fastest rates):
        /// the turn is linear in time and the stretch monotone within each half, so both changes are exact. A point
        /// x = c + R S u moves by the turn times its distance from the pivot plus the shape's own turn, and by the change of
        /// its largest scale; the stick and push corrections add at most twice that, each pending push at most ten times.
        /// </summary>
        public readonly float MaxDisplacement(double t0, double t1)
        {
            float a = Math.Clamp(Age + (float)t0, 0f, Duration);
            float b = Math.Clamp(Age + (float)t1, 0f, Duration);
            float turn = SquashAngle * MathF.Abs(Fraction(b, 0f, TurnMid) - Fraction(a, 0f, TurnMid)) +
                         StretchAngle * MathF.Abs(Fraction(b, TurnMid, Duration) - Fraction(a, TurnMid, Duration));
            float mid = Interpolation.TimeMid;
            float change = ScaleChange(a, MathF.Min(b, MathF.Max(a, mid))) + ScaleChange(MathF.Max(a, MathF.Min(b, mid)), b);
            float shape = turn * Radius * MaxScale + Radius * change;
            float bound = turn * Arm + 3f * shape;
            return bound * (1f + 10f * Pending) * 1.001f + SurfaceSpeed * (float)(t1 - t0) * 1.0001f + 1e-7f;
        }

        // As the pose has it: a turn with no time to run is applied whole from the start.
        private static float Fraction(float t, float from, float to) => to > from ? Math.Clamp((t - from) / (to - from), 0f, 1f) : 1f;

        /// <summary>The largest change of any axis' scale between local times a and b of one monotone half.</summary>
        private readonly float ScaleChange(float a, float b)
        {
            if (!(b > a))
            {
                return 0f;
            }

            float sa = Interpolation.StretchAt(a);
            float sb = Interpolation.StretchAt(b);
            float lateral = MathF.Abs(Stretch.MaxLateral(sa, Deformation) - Stretch.MaxLateral(sb, Deformation));
            return MathF.Max(MathF.Abs(sa - sb), lateral);
        }
    }

    /// <summary>Body <paramref name="i"/>'s collision trajectory from world time <paramref name="start"/>.</summary>
    private CollisionTrajectory MakeCollisionTrajectory(int i, double start)
    {
        ref readonly CollisionState c = ref _collision[i];
        ref readonly CollisionInterpolation k = ref c.Interpolation;
        float radius = _body[i].BoundingRadius;
        float low = MathF.Max(MathF.Min(k.StretchMid, MathF.Min(k.StretchIn, k.StretchOut)), CartoonStyle.MinSquashLimit);
        float maxScale = MathF.Max(MathF.Max(k.StretchIn, k.StretchOut), Stretch.MaxLateral(low, _deformation));
        float reach = radius * _body[i].MaxScale(_deformation);
        return new CollisionTrajectory
        {
            World = this,
            Body = i,
            Start = start,
            Age = (float)(start - c.StartTime),
            Interpolation = k,
            TurnMid = c.TurnMid,
            Duration = c.Duration,
            SquashAngle = MathF.Abs(c.SquashTurnAngle),
            StretchAngle = MathF.Abs(c.StretchTurnAngle),
            Arm = c.CenterOffset.Length(),
            Radius = radius,
            MaxScale = maxScale,
            Deformation = _deformation,
            Pending = _pending[i].Count,
            SurfaceSpeed = SurfaceSpeedBound(c.Surface, c.CenterOffset.Length() + reach),
            ReachRadius = reach,
        };
    }

    /// <summary>World position of the body's material point that touched at the start of its running collision (tests).</summary>
    internal Vector3 ContactMaterialPoint(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        return (CenterOf(i) + LocalPoseOf(i).Transform(_collision[i].LocalContact)).ToVector3();
    }
}
