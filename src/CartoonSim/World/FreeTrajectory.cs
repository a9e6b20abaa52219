using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;

namespace CartoonSim.World;

/// <summary>
/// A body's free-space pose as a function of local time from a start state: ballistic centre, stretch from speed,
/// principal axis turned onto the velocity by minimal rotation from the start orientation (with the forward-sign
/// flip). Used by time of impact, so it is exactly what <c>AdvanceFree</c> would produce at the same time.
/// </summary>
internal struct FreeTrajectory : IBodyTrajectory
{
    public Vector3 Center;
    public Vector3 Velocity;
    public Vector3 Gravity;
    public Quaternion Orientation;
    public float ForwardSign;
    public float MaxStretch;
    public float StretchRate;
    public float BoundingRadius;
    public DeformationMode Deformation;

    public readonly Vector3 VelocityAt(float t) => Velocity + Gravity * t;

    public readonly void PoseAt(float t, out Affine pose)
    {
        Vector3 v = Velocity + Gravity * t;
        Vector3 c = Ballistic.Position(Center, Velocity, Gravity, t);
        float s = Stretch.FreeSpace(v.Length(), MaxStretch, StretchRate);
        Quaternion q = Orientation;
        float sign = ForwardSign;
        Alignment.Align(ref q, ref sign, v);
        pose = Affine.FromRotationScale(q, Stretch.Scale(s, Deformation), c);
    }

    /// <summary>
    /// An upper bound on how far any point of the body moves between local times t0 and t1: the centre's path length,
    /// plus the bounding radius times the turn of the principal axis (scaled by the largest stretch) and the change of stretch.
    /// </summary>
    public readonly float MaxDisplacement(float t0, float t1)
    {
        Vector3 v0 = Velocity + Gravity * t0;
        Vector3 v1 = Velocity + Gravity * t1;
        float speed0 = v0.Length();
        float speed1 = v1.Length();
        // Speed along a parabola is convex in time, so its maximum over [t0, t1] is at an end.
        float maxSpeed = MathF.Max(speed0, speed1);
        float tMin = t0 + Ballistic.TimeOfMinSpeed(v0, Gravity, t1 - t0);
        float minSpeed = (Velocity + Gravity * tMin).Length();
        float sHigh = Stretch.FreeSpace(maxSpeed, MaxStretch, StretchRate);
        float sLow = Stretch.FreeSpace(minSpeed, MaxStretch, StretchRate);
        float turn = TurnAngle(v0, v1);
        return maxSpeed * (t1 - t0) + BoundingRadius * (sHigh * turn + (sHigh - sLow) * 1.0001f);
    }

    /// <summary>
    /// An upper bound on the angle the direction of travel sweeps between two velocities of one parabola: it turns
    /// monotonically in one plane, so the sweep is the angle between the ends, and angle &lt;= (pi/2) chord for angles
    /// up to pi (no trigonometry on this hot path).
    /// </summary>
    private readonly float TurnAngle(Vector3 v0, Vector3 v1)
    {
        float l0 = v0.Length();
        float l1 = v1.Length();
        if (Gravity == Vector3.Zero || l0 <= 0f || l1 <= 0f)
        {
            return Gravity == Vector3.Zero ? 0f : MathF.PI;
        }

        Vector3 cross = Vector3.Cross(v0, Gravity);
        if (cross.LengthSquared() <= 1e-12f * l0 * l0 * Gravity.LengthSquared())
        {
            // A vertical path: the axis stays on the vertical line (the reversal flips the forward sign, not the body).
            return 0f;
        }

        return MathF.Min(MathF.PI, 0.5f * MathF.PI * (v0 / l0 - v1 / l1).Length());
    }
}
