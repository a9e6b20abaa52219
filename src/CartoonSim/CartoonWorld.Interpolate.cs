using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>
    /// The world time <paramref name="alpha"/> of the way through the last step (alpha clamped to [0, 1]):
    /// <see cref="PreviousTime"/> at 0, <see cref="Time"/> at 1. Feed it to <see cref="GetPose(BodyId, double)"/>.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="alpha"/> is NaN.</exception>
    public double TimeAt(float alpha)
    {
        if (float.IsNaN(alpha))
        {
            throw new ArgumentOutOfRangeException(nameof(alpha), alpha, "alpha must be a number (it is clamped to [0, 1]); got NaN.");
        }

        double a = Math.Clamp((double)alpha, 0.0, 1.0);
        return a >= 1.0 ? _time : _previousTime + ((_time - _previousTime) * a);
    }

    /// <summary>
    /// The body's pose at any <paramref name="time"/> inside the last step, for render interpolation. From the body's
    /// last event (or the step start) to the step end the pose is evaluated exactly from the running free-space segment,
    /// collision, rest or slide; before that event it is blended between the pose at the step start and the pose at
    /// the end (an approximation: see docs/integration.md).
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="time"/> is outside [<see cref="PreviousTime"/>, <see cref="Time"/>].</exception>
    public BodyPose GetPose(BodyId body, double time)
    {
        int i = Resolve(body, nameof(body));
        CheckRenderTime(time, nameof(time));
        return PoseAt(i, time);
    }

    private void CheckRenderTime(double time, string name)
    {
        if (!(time >= _previousTime - 1e-9 && time <= _time + 1e-9))
        {
            throw new ArgumentOutOfRangeException(name, time, $"{name} must be in [PreviousTime, Time] = [{_previousTime}, {_time}].");
        }
    }

    /// <summary>Body <paramref name="i"/>'s pose at <paramref name="time"/> inside the last step.</summary>
    private BodyPose PoseAt(int i, double time)
    {
        if (IsDrivenIndex(i))
        {
            return DrivenPoseAt(i, time);
        }

        ref readonly BodyState b = ref _body[i];
        double clock = ClockOf(i);
        if (time >= clock)
        {
            return new BodyPose(PublishedCenter(i), OrientationOf(i), _stretch[i], b.Mode, _deformation);
        }

        switch (b.Mode)
        {
            case BodyMode.FreeSpace when time >= _ot[i]:
            {
                float t = (float)(time - _ot[i]);
                Vector3 v0 = new(_ovx[i], _ovy[i], _ovz[i]);
                Vector3 v = Ballistic.Velocity(v0, _gravity, t);
                Quaternion q = OrientationOf(i);
                if ((b.Flags & BodyFlags.HoldAxis) == 0)
                {
                    // Back along the path from the current state: the velocity changes by -g per second going back.
                    float sign = _sign[i];
                    Alignment.AlignAlongPath(ref q, ref sign, VelocityOf(i), v, -_gravity);
                }

                // (A held axis keeps its pose, as the step keeps it: turned onto the path it would show the body swung
                // into the collider the hold keeps it out of, and jump back at the step's end.)
                Double3 center = new Double3(_ox[i], _oy[i], _oz[i]) + (v0 + 0.5f * t * _gravity) * t;
                float s = Stretch.FreeSpace(v.Length(), _maxStretch[i], _stretchRate[i]);
                if (_relax[i].Active)
                {
                    s = _relax[i].StretchAt(time, s);
                }

                if (_lift[i].Active)
                {
                    // Held out of the take-off plane, as the step evaluated it.
                    var local = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), Vector3.Zero);
                    float lift = LiftHeight(i, center, local, time, out Vector3 n);
                    center += lift * LiftState.Direction(n, _gravity);
                }

                return new BodyPose(center.ToVector3(), q, s, BodyMode.FreeSpace, _deformation);
            }

            case BodyMode.Collision when time >= _collision[i].StartTime:
            {
                CollisionPose(i, time, out TrajectoryPose pose, out Quaternion q, out float s);
                Vector3 n = SurfaceFrameAt(_collision[i].Surface, time).Rotate(_collision[i].Normal);
                return new BodyPose(pose.Center.ToVector3Outward(n), q, s, BodyMode.Collision, _deformation);
            }

            case BodyMode.Rest when time >= _ot[i]:
            {
                var rest = new RestTrajectory { World = this, Body = i, Start = time, Reach = b.BoundingRadius };
                rest.PoseAt(0.0, out TrajectoryPose pose);
                SurfaceFrame frame = SurfaceFrameAt(_rest[i].Support, time);
                Quaternion q = frame.Unrotated ? _rest[i].Orientation : Quaternion.Normalize(frame.Rotation * _rest[i].Orientation);
                return new BodyPose(pose.Center.ToVector3Outward(frame.Rotate(_rest[i].Normal)), q, 1f, BodyMode.Rest, _deformation);
            }

            case BodyMode.Slide when time >= _slide[i].SegmentStart:
            {
                SlidePose(i, time, out TrajectoryPose pose, out Quaternion q, out float s, out _, out _);
                return new BodyPose(pose.Center.ToVector3(), q, s, BodyMode.Slide, _deformation);
            }

            default:
            {
                double span = clock - _previousTime;
                float alpha = span > 0 ? (float)Math.Clamp((time - _previousTime) / span, 0, 1) : 1f;
                ref readonly PoseSample p = ref _previous[i];
                Double3 c = CenterOf(i);
                Vector3 from = p.Center.ToVector3();
                return new BodyPose(
                    from + (c - p.Center).ToVector3() * alpha,
                    Quaternion.Slerp(p.Orientation, OrientationOf(i), alpha),
                    p.Stretch + (_stretch[i] - p.Stretch) * alpha,
                    alpha < 1f ? p.Mode : b.Mode,
                    _deformation);
            }
        }
    }
}
