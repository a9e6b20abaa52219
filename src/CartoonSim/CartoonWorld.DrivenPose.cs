using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The drawn pose of a driven body: the collision pose pinned to the contact point while the squash runs (the paper's
/// rotation about the contact point, stick, touch), blended back onto the host's centre while the stretch runs; the push
/// that keeps the drawn shape out of the active planes; and the pose at any time of the last step for rendering.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The linear part of a driven body's drawn pose: the rest shape turned by <paramref name="shapeRotation"/> inside the
    /// deformation frame <paramref name="frame"/>, scaled by S(<paramref name="stretch"/>) along that frame's axes.
    /// </summary>
    private Affine DrivenMap(Quaternion frame, float stretch, Quaternion shapeRotation)
    {
        Affine deform = Affine.FromRotationScale(frame, Stretch.Scale(stretch, _deformation), Vector3.Zero);
        if (shapeRotation.IsIdentity)
        {
            return deform;
        }

        Affine turn = Affine.FromRotationScale(shapeRotation, Vector3.One, Vector3.Zero);
        return new Affine
        {
            X = deform.TransformDirection(turn.X),
            Y = deform.TransformDirection(turn.Y),
            Z = deform.TransformDirection(turn.Z),
        };
    }

    /// <summary>
    /// Driven body <paramref name="i"/>'s collision pose at <paramref name="time"/>, with the host at <paramref name="host"/>
    /// moving at <paramref name="hostVelocity"/>: the stretch of the paper's two phases, whose outgoing half aims at the
    /// stretch of the host's current speed; the axis turned from the travel direction onto the normal line during the squash
    /// and from there onto the host's current direction during the stretch; the centre held by the contact point (rotation
    /// about it, stick, deepest point on the plane; along the surface it goes with the host) during the squash, and eased onto
    /// the host's centre during the stretch.
    /// </summary>
    private void DrivenCollisionPose(int i, double time, Double3 host, Vector3 hostVelocity, Quaternion hostOrientation, out Double3 center, out Quaternion q, out float s, out Quaternion shapeRotation)
    {
        ref DrivenState d = ref _driven[i];
        ref readonly DrivenCollision c = ref d.Collision;
        ref readonly CollisionInterpolation k = ref c.Interpolation;
        float tau = Math.Clamp((float)(time - c.StartTime), 0f, c.Duration);
        float speed = hostVelocity.Length();
        float stretchOut = k.ToRest ? 1f : Stretch.FreeSpace(speed, _body[i].Style);
        if (tau <= k.TimeMid)
        {
            s = k.StretchAt(tau);
        }
        else if (k.OmegaOut > 0f && tau < k.TimeOut)
        {
            s = stretchOut - (stretchOut - k.StretchMid) * PhaseSine.Cos(k.OmegaOut * (tau - k.TimeMid));
        }
        else
        {
            s = stretchOut;
        }

        float squashTurn = c.TurnMid > 0f ? MathF.Min(tau / c.TurnMid, 1f) : 1f;
        float stretchTurn = c.Duration > c.TurnMid ? Math.Clamp((tau - c.TurnMid) / (c.Duration - c.TurnMid), 0f, 1f) : 1f;
        Quaternion turn = Quaternion.Identity;
        if (c.SquashTurnAngle != 0f)
        {
            turn = Quaternion.CreateFromAxisAngle(c.SquashTurnAxis, c.SquashTurnAngle * squashTurn);
        }

        if (stretchTurn > 0f)
        {
            // The stretch turn ends on the host's current line of travel, so free flight takes over without a turn.
            Vector3 target = !k.ToRest && speed >= MinBounceSpeed ? -hostVelocity / speed : c.AxisOut;
            Turn(c.AxisMid, target, c.Plane.Normal, out Vector3 axis, out float angle);
            if (angle != 0f)
            {
                turn = Quaternion.CreateFromAxisAngle(axis, angle * stretchTurn) * turn;
            }
        }

        bool turned = !turn.IsIdentity;
        q = turned ? Quaternion.Normalize(turn * c.OrientationIn) : c.OrientationIn;
        shapeRotation = d.FollowOrientation ? Quaternion.Normalize(Quaternion.Conjugate(q) * hostOrientation) : Quaternion.Identity;
        Affine map = DrivenMap(q, s, shapeRotation);
        Vector3 n = c.Plane.Normal;
        Vector3 arm = (c.CenterIn - c.Plane.Point).ToVector3();
        Vector3 offset = turned ? Vector3.Transform(arm, turn) : arm;
        if (turned)
        {
            // Stick: the material point that touched keeps its place along the surface.
            Vector3 material = Vector3.Transform(c.LocalContact * Stretch.Scale(s, _deformation), q);
            Vector3 slide = -(offset + material);
            offset += slide - Vector3.Dot(slide, n) * n;
        }

        // Touch: the deepest point on the plane (closing smoothly from the gap the drawn shape had at impact).
        float closeTime = k.TimeMid > 0f ? k.TimeMid : c.TurnMid;
        float gap = c.GapIn > 0f ? c.GapIn * (1f - SmoothStep(closeTime > 0f ? tau / closeTime : 1f)) : 0f;
        float height = Vector3.Dot(offset + ShapeSupport.SupportWorld(_shape[i], map, -n), n);
        offset += (gap - height) * n;
        if (_deformation == DeformationMode.Planar)
        {
            offset.Z = arm.Z;
        }

        // Along the surface the drawn body goes with the host (it owns the motion): only the normal direction is held.
        Vector3 along = (host - c.CenterIn).ToVector3();
        along -= Vector3.Dot(along, n) * n;
        if (_deformation == DeformationMode.Planar)
        {
            along.Z = 0f;
        }

        Double3 pinned = c.Plane.Point + offset + along;
        float back = c.Duration > c.TurnMid ? SmoothStep((tau - c.TurnMid) / (c.Duration - c.TurnMid)) : (tau >= c.Duration ? 1f : 0f);
        center = back > 0f ? pinned + (host - pinned) * back : pinned;
    }

    /// <summary>3x² - 2x³ on [0, 1] (clamped): starts and ends with zero slope.</summary>
    private static float SmoothStep(float x)
    {
        x = Math.Clamp(x, 0f, 1f);
        return x * x * (3f - 2f * x);
    }

    /// <summary>
    /// Pushes the drawn shape (centre <paramref name="center"/>, frame, stretch, shape rotation) along each active plane's
    /// normal until it no longer lies below it: twice over, so a corner of two planes settles.
    /// </summary>
    private void PushOutOfPlanes(int i, ref DrivenState d, ref Double3 center, Quaternion q, float s, Quaternion shapeRotation, bool includeCollision)
    {
        int count = d.Planes.Count;
        if (count == 0 && !includeCollision)
        {
            return;
        }

        Affine map = DrivenMap(q, s, shapeRotation);
        int passes = count + (includeCollision ? 1 : 0) > 1 ? 2 : 1;
        for (int pass = 0; pass < passes; pass++)
        {
            for (int k = 0; k < count; k++)
            {
                ContactPlane p = d.Planes[k];
                PushOut(i, map, ref center, p.Point, p.Normal);
            }

            if (includeCollision)
            {
                PushOut(i, map, ref center, d.Collision.Plane.Point, d.Collision.Plane.Normal);
            }
        }
    }

    private void PushOut(int i, in Affine map, ref Double3 center, Double3 point, Vector3 n)
    {
        Vector3 deepest = ShapeSupport.SupportWorld(_shape[i], map, -n);
        double height = Double3.Dot(center - point, n) + Vector3.Dot(deepest, n);
        if (height < 0.0)
        {
            center = center - n * (float)height;
        }
    }

    /// <summary>
    /// Driven body <paramref name="i"/>'s pose at <paramref name="time"/> inside the last step: the pose at the step's start
    /// blended to the pose at its end (centre linearly, frame and shape rotation by slerp, stretch linearly), then pushed out
    /// of the planes active in the step (a turning box's corner would otherwise dip between two poses that clear them).
    /// </summary>
    private BodyPose DrivenPoseAt(int i, double time)
    {
        ref DrivenState d = ref _driven[i];
        double span = _time - _previousTime;
        if (time >= _time || !(span > 0.0))
        {
            return new BodyPose(CenterOf(i).ToVector3(), OrientationOf(i), _stretch[i], _body[i].Mode, _deformation, ShapeRotationAt(i));
        }

        float alpha = (float)Math.Clamp((time - _previousTime) / span, 0.0, 1.0);
        ref readonly PoseSample p = ref _previous[i];
        Double3 c = p.Center + (CenterOf(i) - p.Center) * alpha;
        Quaternion q = Quaternion.Slerp(p.Orientation, OrientationOf(i), alpha);
        float s = p.Stretch + (_stretch[i] - p.Stretch) * alpha;
        Quaternion shape = Quaternion.Slerp(PreviousShapeRotationAt(i), ShapeRotationAt(i), alpha);
        bool colliding = _body[i].Mode == BodyMode.Collision;
        if (d.Planes.Count > 0 || colliding)
        {
            PushOutOfPlanes(i, ref d, ref c, q, s, shape, includeCollision: colliding);
        }

        return new BodyPose(c.ToVector3(), q, s, alpha < 1f ? p.Mode : _body[i].Mode, _deformation, shape);
    }

    /// <summary>Driven body <paramref name="i"/>'s pose now.</summary>
    private BodyPose DrivenPose(int i) =>
        new(CenterOf(i).ToVector3(), OrientationOf(i), _stretch[i], _body[i].Mode, _deformation, ShapeRotationAt(i));
}
