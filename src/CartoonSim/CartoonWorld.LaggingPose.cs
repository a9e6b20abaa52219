using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The pose of a free body that lags: held at its own clock for the rest of the step (its event budget spent at an
/// instant of pushes, say), it shows the pose its free path has there, stretched along its velocity and turned onto it,
/// unless that pose reaches deeper into a collider than the pose it holds (model.md, "Body–body contact").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Poses free body <paramref name="i"/>, held at its own clock <paramref name="time"/> for the rest of the step, as
    /// its free path poses it there. A change of velocity (a push apart, a body freed from rest) leaves the stored stretch
    /// and axis as they were until the body is next moved, and the searches and the pushes' room see the path's pose: a
    /// box freed from rest in the 300-body pit, stretched along its new 4.1 m/s and pushed at a grazing angle ten times at
    /// one instant, each push clear at that pose, ended the step there in its resting pose, 0.9 mm in the floor. The
    /// path's turn and stretch at that instant are not searched, though: where they would leave the body deeper in a
    /// collider than the pose it holds, it keeps that pose, and the path's first instant meets the collider when the body
    /// next moves, as it would have within the step.
    /// </summary>
    private void HoldFreePose(StepLane lane, int i, double time)
    {
        if (_body[i].Mode != BodyMode.FreeSpace || !(time >= _ot[i]))
        {
            return;
        }

        Quaternion q = OrientationOf(i);
        float sign = _sign[i];
        float stretch = _stretch[i];
        AdvanceFree(i, time);
        var held = new TrajectoryPose { Center = CenterOf(i), Local = Affine.FromRotationScale(q, Stretch.Scale(stretch, _deformation), Vector3.Zero) };
        bool keep = ReachesDeeperIntoCollider(lane, i, time, held);
        if (keep)
        {
            // The held pose is the shallower: the path's turn into the collider is left to the path's first instant.
            SetOrientation(i, q);
            _sign[i] = sign;
            _stretch[i] = stretch;
        }
    }
}
