using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A pair of bodies whose time-of-impact search makes no progress (touching without closing or leaving, overlapping,
/// or hitting again and again at the same place while both squash against other things) becomes a contact that is
/// resolved at once instead of stopping both bodies: a body pressed by gravity onto a resting body rests on it; any other
/// pair is taken out of its collisions, pushed apart to the contact skin (by inverse mass) and given an impulse in the
/// centre-of-mass frame that leaves them separating at no less than the push floor (momentum is conserved).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Hits of one pair within one island step after which the pair is resolved as a contact.</summary>
    private const int StuckPairHits = 3;

    private byte[] _pairHits = new byte[16];

    /// <summary>
    /// Resolves the stuck pair <paramref name="a"/>, <paramref name="b"/> at <paramref name="time"/> (both states are
    /// there). With <paramref name="bStill"/> body B waits or has stopped: its state is at its own clock (where A's search
    /// held it still), A is pushed clear of that pose alone, A leaves it at no less than the push floor, and B takes the
    /// opposite impulse at its own clock (so momentum is still conserved).
    /// </summary>
    private void ResolvePairContact(StepLane lane, int a, int b, double time, bool bStill = false)
    {
        var pa = new TrajectoryPose { Center = CenterOf(a), Local = LocalPoseOf(a) };
        var pb = new TrajectoryPose { Center = CenterOf(b), Local = LocalPoseOf(b) };
        float d = BodyDistance(a, pa, b, pb, out Double3 point, out Vector3 n);
        if (_deformation == DeformationMode.Planar)
        {
            n.Z = 0f;
        }

        if (!(n.LengthSquared() > 0.5f))
        {
            n = _deformation == DeformationMode.Planar ? Vector3.UnitX : Vector3.UnitY;
        }

        n = Vector3.Normalize(n);

        // Pressed together by gravity onto a body that rests: the upper one rests on it (the lower one's support takes it).
        if (TryRestOnBody(lane, a, b, time, point, n, d) || (!bStill && TryRestOnBody(lane, b, a, time, point, -n, d)))
        {
            return;
        }

        double timeB = bStill ? _loopClock[b] : time;
        FreeForContact(lane, a, time);
        FreeForContact(lane, b, timeB);

        pa = new TrajectoryPose { Center = CenterOf(a), Local = LocalPoseOf(a) };
        pb = new TrajectoryPose { Center = CenterOf(b), Local = LocalPoseOf(b) };
        d = BodyDistance(a, pa, b, pb, out point, out Vector3 n2);
        if (_deformation == DeformationMode.Planar)
        {
            n2.Z = 0f;
        }

        if (n2.LengthSquared() > 0.5f)
        {
            n = Vector3.Normalize(n2);
        }

        float ma = _body[a].Mass;
        float mb = _body[b].Mass;
        float total = ma + mb;
        // A still body is immovable for this contact (it goes on from its own clock unchanged).
        float wa = bStill ? 1f : mb / total;
        float wb = bStill ? 0f : ma / total;
        if (d < 0.5f * ContactTolerance)
        {
            // Apart to the middle of the contact skin, each by the other's share of the mass (the centre of mass stays).
            float push = 0.5f * ContactTolerance - d;
            SetCenter(a, CenterOf(a) + (wa * push) * n);
            SetCenter(b, CenterOf(b) - (wb * push) * n);
        }

        Vector3 va = VelocityOf(a);
        Vector3 vb = VelocityOf(b);
        float rate = Vector3.Dot(va - vb, n);
        if (DebugIsl) System.IO.File.AppendAllText("/tmp/isl/stop.log", $"RESOLVE t={time:F6} a={a} {_body[a].Mode} b={b} {_body[b].Mode} still={bStill} d={d} n={n} va={va} vb={vb} rate={rate} ca={CenterOf(a)} cb={CenterOf(b)}\n");
        float e = PairRestitution(_body[a].Style.Restitution, _body[b].Style.Restitution);
        float target = MathF.Max(rate < 0f ? -e * rate : rate, MinPushSpeed);
        float dv = target - rate;
        if (bStill)
        {
            // B is held where it is until its clock comes: A must leave that pose itself.
            dv = MathF.Max(dv, (MinPushSpeed - Vector3.Dot(va, n)) / wa);
        }

        // Equal and opposite impulses: m_a (wa dv) = m_b (wb dv) = m_a m_b dv / (m_a + m_b).
        SetVelocityState(a, va + (wa * dv) * n);
        SetVelocityState(b, vb - (wb * dv) * n);
        RebaseFree(a, time);
        RebaseFree(b, timeB);
        float closing = MathF.Max(-rate, 0f);
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(a), default, time, point.ToVector3(), n, closing, Handle(b)));
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(b), default, timeB, point.ToVector3(), -n, closing, Handle(a)));
    }

    /// <summary>
    /// Body <paramref name="i"/> comes to rest on resting body <paramref name="j"/> when gravity presses it onto it along
    /// <paramref name="n"/> (from j toward i), friction holds it there and it is not leaving faster than the push floor.
    /// </summary>
    private bool TryRestOnBody(StepLane lane, int i, int j, double time, Double3 point, Vector3 n, float distance)
    {
        if (_body[j].Mode != BodyMode.Rest || _body[i].Mode == BodyMode.Rest || distance < -TimeOfImpact.Slack)
        {
            return false;
        }

        float press = -Vector3.Dot(_gravity, n);
        float slope = (_gravity + press * n).Length();
        if (!(press > 0f) || slope > _body[i].Style.Friction * press + 1e-6f)
        {
            return false;
        }

        Vector3 relative = VelocityOf(i) - VelocityOf(j);
        if (relative.Length() > VisibleBounceSpeed(i) + MinPushSpeed)
        {
            return false;
        }

        if (_body[i].Mode == BodyMode.Collision)
        {
            _body[i].Mode = BodyMode.FreeSpace;
        }

        _stretch[i] = 1f;
        EnterRest(lane, i, time, BodySurface(j, point, Vector3.Zero, time), n, default);
        return true;
    }

    /// <summary>Takes body <paramref name="i"/> out of whatever holds it (a collision, rest, a slide) into free flight with its velocity state.</summary>
    private void FreeForContact(StepLane lane, int i, double time)
    {
        ref BodyState b = ref _body[i];
        switch (b.Mode)
        {
            case BodyMode.Collision:
                b.Mode = BodyMode.FreeSpace;
                _pending[i].Clear();
                _lift[i].Active = false;
                _stretch[i] = Stretch.FreeSpace(VelocityOf(i).Length(), b.Style);
                AlignForStart(i);
                b.Flags |= BodyFlags.Depenetrate;
                RebaseFree(i, time);
                lane.Push(new CartoonEvent(CartoonEventKind.TakeOff, Handle(i), default, time, CenterOf(i).ToVector3(), Vector3.Zero, VelocityOf(i).Length()));
                break;
            case BodyMode.Rest:
                WakeFromRest(lane, i, time, default);
                break;
            case BodyMode.Slide:
                EndSlideToFree(lane, i, time);
                break;
        }

        _lift[i].Active = false;
    }
}
