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
    public double TimeAt(float alpha)
    {
        double a = Math.Clamp((double)alpha, 0.0, 1.0);
        return a >= 1.0 ? _time : _previousTime + ((_time - _previousTime) * a);
    }

    /// <summary>
    /// The body's pose at any <paramref name="time"/> inside the last step, for render interpolation. From the body's
    /// last event (or the step start) to the step end the pose is evaluated exactly from the running free-space segment,
    /// collision or rest; before that event it is blended between the pose at the step start and the pose at the end.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="time"/> is outside [<see cref="PreviousTime"/>, <see cref="Time"/>].</exception>
    public BodyPose GetPose(BodyId body, double time)
    {
        int i = Resolve(body, nameof(body));
        if (!(time >= _previousTime - 1e-9 && time <= _time + 1e-9))
        {
            throw new ArgumentOutOfRangeException(nameof(time), time, $"time must be in [PreviousTime, Time] = [{_previousTime}, {_time}].");
        }

        switch (_mode[i])
        {
            case BodyMode.FreeSpace when time >= _motion[i].OriginTime:
            {
                ref readonly MotionState m = ref _motion[i];
                float t = (float)(time - m.OriginTime);
                Vector3 v = Ballistic.Velocity(m.OriginVelocity, _gravity, t);
                Quaternion q = _deform[i].Orientation;
                float sign = _deform[i].ForwardSign;
                Alignment.Align(ref q, ref sign, v);
                return new BodyPose(Ballistic.Position(m.Origin, m.OriginVelocity, _gravity, t), q, Stretch.FreeSpace(v.Length(), _style[i]), BodyMode.FreeSpace, _deformation);
            }

            case BodyMode.Collision when time >= _collision[i].StartTime:
            {
                CollisionPose(i, time, out Affine pose, out Quaternion q, out float s);
                ResolvePendingContacts(i, ref pose);
                return new BodyPose(pose.T, q, s, BodyMode.Collision, _deformation);
            }

            case BodyMode.Rest when time >= _motion[i].OriginTime:
                return GetPose(body);

            default:
            {
                double span = _time - _previousTime;
                float alpha = span > 0 ? (float)Math.Clamp((time - _previousTime) / span, 0, 1) : 1f;
                ref readonly PoseSample p = ref _previous[i];
                return new BodyPose(
                    Vector3.Lerp(p.Center, _motion[i].Center, alpha),
                    Quaternion.Slerp(p.Orientation, _deform[i].Orientation, alpha),
                    p.Stretch + (_deform[i].Stretch - p.Stretch) * alpha,
                    alpha < 1f ? p.Mode : _mode[i],
                    _deformation);
            }
        }
    }
}
