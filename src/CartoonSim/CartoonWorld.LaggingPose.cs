using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The pose of a free body that lags: held at its own clock for the rest of the step (its event budget spent at an
/// instant of pushes, say), it shows the pose its free path has there, stretched along its velocity and turned onto it,
/// unless that pose reaches deeper into a collider or a body than the pose it holds (model.md, "Body–body contact").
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
    /// collider or a body than the pose it holds, it keeps that pose (a body closing on it was searched against that
    /// pose: a box squashing toward a held ball stood 0.69 mm inside its path's stretch in the 200-body crowd), and the
    /// path's first instant meets the collider when the body next moves, as it would have within the step.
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
        bool keep = ReachesDeeperIntoCollider(lane, i, time, held) || ReachesDeeperIntoBody(i, time, held);
        if (keep)
        {
            // The held pose is the shallower: the path's turn into the collider is left to the path's first instant.
            SetOrientation(i, q);
            _sign[i] = sign;
            _stretch[i] = stretch;
        }
    }

    /// <summary>
    /// True when free body <paramref name="i"/>'s pose (its state at <paramref name="time"/>) reaches into some body it
    /// may touch further, by more than <see cref="JumpReach"/>, than pose <paramref name="before"/> did (or than its
    /// surface, when <paramref name="before"/> was clear of it), each body posed as a support sees it there.
    /// </summary>
    private bool ReachesDeeperIntoBody(int i, double time, in TrajectoryPose before)
    {
        if (!_bodyContacts)
        {
            return false;
        }

        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        float reach = _body[i].BoundingRadius * MathF.Max(1f, _stretch[i]) + 4f * ContactTolerance;
        Double3 center = CenterOf(i);
        for (int j = 0; j < _bodyHighWater; j++)
        {
            if (j == i || !_bodySlots[j].Alive || !BodiesTouch(i, j))
            {
                continue;
            }

            float far = reach + _body[j].BoundingRadius * KeptMaxScale(j);
            if ((CenterOf(j) - center).LengthSquared() > (double)far * far)
            {
                continue;
            }

            // Each as a support sees it at that instant, and as it stands at its own clock (ahead, lagging less, it
            // shows that pose beside this one's at the step's end).
            BodySupportPose(j, time, out Double3 at, out _, out Affine local);
            var other = new TrajectoryPose { Center = at, Local = local };
            var stored = new TrajectoryPose { Center = CenterOf(j), Local = LocalPoseOf(j) };
            if (ReachesDeeper(i, pose, before, j, other) || ReachesDeeper(i, pose, before, j, stored))
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>True when body <paramref name="i"/> posed at <paramref name="pose"/> reaches into body <paramref name="j"/> (posed at <paramref name="other"/>) further, by more than <see cref="JumpReach"/>, than posed at <paramref name="before"/> (or than its surface, when clear).</summary>
    private bool ReachesDeeper(int i, in TrajectoryPose pose, in TrajectoryPose before, int j, in TrajectoryPose other)
    {
        float d = BodyDistance(i, pose, j, other, out _, out _);
        return d < -JumpReach && d < MathF.Min(BodyDistance(i, before, j, other, out _, out _), 0f) - JumpReach;
    }
}
