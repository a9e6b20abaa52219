using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A body squashing against another body (a body support, <see cref="SurfaceKind.Body"/>) is posed in that body's frame:
/// a material point of it, turning with it. The supporting body's pose can change at once at a change of mode (woken and
/// stretched along its new velocity, its axis turned onto it, paper §3.2), and the frame, read from that pose, jumped
/// with it: a ball squashing on a resting ball was swung 29 cm round it, into the ball that had just hit the one under
/// it, when that one woke (in the 200-body crowd, 26 cm down into the floor within 49 µs). Across an event of the
/// supporting body the frame keeps its place and its turn; it still moves with the supporting body's centre (a push
/// apart carries what squashes on it), and from there on follows that body's motion as before.
/// </summary>
public sealed partial class CartoonWorld
{
    private int[] _heldFrameBodies = [];
    private int _heldFrameCount;
    private Double3[] _heldFrameOrigin = [];
    private Quaternion[] _heldFrameRotation = [];
    private Double3[] _heldSupportCenter = [];

    private void EnsureHeldFrameCapacity(int n)
    {
        if (_heldFrameBodies.Length >= n)
        {
            return;
        }

        Array.Resize(ref _heldFrameBodies, n);
        Array.Resize(ref _heldFrameOrigin, n);
        Array.Resize(ref _heldFrameRotation, n);
        Array.Resize(ref _heldSupportCenter, n);
    }

    /// <summary>
    /// Island body <paramref name="j"/> squashes against body <paramref name="i"/> as a body support, whose motion is
    /// about to change at <paramref name="time"/>: that support's frame and <paramref name="i"/>'s centre there are noted
    /// (see <see cref="KeepHeldFrames"/>).
    /// </summary>
    private void HoldSupportFrame(int j, int i, double time)
    {
        ref readonly CollisionState c = ref _collision[j];
        if (_body[j].Mode != BodyMode.Collision || c.Surface.Kind != SurfaceKind.Body || c.Surface.Index != i || !BodySupportAlive(c.Surface))
        {
            return;
        }

        for (int k = 0; k < _heldFrameCount; k++)
        {
            if (_heldFrameBodies[k] == j)
            {
                return;
            }
        }

        SurfaceFrame f = SurfaceFrameAt(c.Surface, time);
        BodySupportPose(i, time, out Double3 center, out _, out _);
        int slot = _heldFrameCount++;
        _heldFrameBodies[slot] = j;
        _heldFrameOrigin[slot] = f.Origin;
        _heldFrameRotation[slot] = f.Rotation;
        _heldSupportCenter[slot] = center;
    }

    /// <summary>
    /// After the event at <paramref name="time"/>: every body noted by <see cref="HoldSupportFrame"/> that still squashes
    /// against the same body support has that support re-anchored so its frame is where it was, moved only by the
    /// supporting body's centre, and turned as it was: the squash goes on from the pose it had.
    /// </summary>
    private void KeepHeldFrames(double time)
    {
        for (int k = 0; k < _heldFrameCount; k++)
        {
            int j = _heldFrameBodies[k];
            ref CollisionState c = ref _collision[j];
            if (_body[j].Mode != BodyMode.Collision || c.Surface.Kind != SurfaceKind.Body || !BodySupportAlive(c.Surface))
            {
                continue;
            }

            int i = c.Surface.Index;
            if (!CanSupport(i))
            {
                // The supporting body has left (woken, freed, sliding): read on, its free pose (stretched along its new
                // velocity about its centre) would carry the squash with it wherever it goes. The squash ends against
                // a still frame where the support was, as against a removed collider; the pair's search, no longer
                // held, keeps the two apart from here.
                Surface frozen = BodySurface(i, _heldFrameOrigin[k], Vector3.Zero, time);
                frozen.FrameRotation = _heldFrameRotation[k];
                c.Surface = frozen;
                // Its motion changes with it (no longer carried by the support's): predicted and searched again. Read
                // from the still frame it reads no body's state, so the support's change no longer marks it.
                MarkChanged(j);
                continue;
            }

            BodySupportPose(i, time, out Double3 center, out Quaternion q, out Affine local);
            Double3 origin = _heldFrameOrigin[k] + (center - _heldSupportCenter[k]);
            Quaternion rotation = _heldFrameRotation[k];
            SurfaceFrame now = SurfaceFrameAt(c.Surface, time);
            if (now.Origin == origin && now.Rotation == rotation)
            {
                continue;
            }

            // origin = centre + local · point, and rotation = q · conj(reference): solved for the point and the reference.
            c.Surface.BodyPoint = local.InverseTransform((origin - center).ToVector3());
            c.Surface.ColliderOrientation = rotation == Quaternion.Identity ? q : Quaternion.Normalize(Quaternion.Conjugate(rotation) * q);
        }

        _heldFrameCount = 0;
    }
}
