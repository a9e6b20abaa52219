using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A crease the support drags the body into: a body sliding on a moving support (a body under it, a kinematic collider)
/// that carries it across the line it shares with a second surface into that surface (a box carried into a wall by the
/// box it lies on) is pressed there by its support's friction, not by gravity. The second surface holds it: across that
/// line it keeps the second surface's pace while its support moves on under it, and along the line gravity and friction
/// move it as in any crease (model.md, "Decision (a crease the support drags the body into)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when sliding body <paramref name="i"/> (its state at <paramref name="time"/>), on <paramref name="support"/>
    /// (its frame <paramref name="frame"/>) of unit normal <paramref name="n1"/> (world), is dragged by that support into
    /// <paramref name="other"/> (unit normal <paramref name="n2"/>, world) across <paramref name="line"/> (unit, world),
    /// the line the two share: the support's motion against that surface, across the line and at least
    /// <see cref="SlideSpeed"/>, runs into it, and the push into it of the friction the body takes from the support held
    /// still there, with gravity's in the support's plane, is positive. Only where neither surface turns and a body
    /// support slides or rests (see <see cref="SupportAcceleration"/>): the held segment keeps the crease's line and
    /// normal fixed in the support's frame, and a turning support or one squashing in a collision carries them off it
    /// (on a slowly turning kinematic box, a body held so was carried 0.4 mm into the face beside it: soak world
    /// 1zX1df846-q1).
    /// </summary>
    private bool SupportDragsInto(int i, double time, in Surface support, in SurfaceFrame frame, Vector3 n1, in Surface other, Vector3 n2, Vector3 line)
    {
        float mu = _body[i].Style.Friction;
        float press = -Vector3.Dot(_gravity, n1);
        if (!(mu > 0f) || !(press > 0f) || frame.AngularVelocity != Vector3.Zero ||
            (support.Kind == SurfaceKind.Body && _body[support.Index].Mode is not (BodyMode.Slide or BodyMode.Rest)))
        {
            return false;
        }

        Double3 center = CenterOf(i);
        SurfaceFrame otherFrame = SurfaceFrameAt(other, time);
        if (otherFrame.AngularVelocity != Vector3.Zero)
        {
            return false;
        }

        Vector3 u = frame.PointVelocity((center - frame.Origin).ToVector3()) - otherFrame.PointVelocity((center - otherFrame.Origin).ToVector3());
        u -= Vector3.Dot(u, n1) * n1;
        Vector3 across = u - Vector3.Dot(u, line) * line;
        float speed = u.Length();
        if (!(across.Length() >= SlideSpeed) || !(Vector3.Dot(across, n2) < 0f))
        {
            return false;
        }

        // Held still against the surface, the body slides on its support at -u: friction pulls it along +u.
        Vector3 gt = _gravity + press * n1;
        float push = -(mu * press / speed) * Vector3.Dot(across, n2) - Vector3.Dot(gt - Vector3.Dot(gt, line) * line, n2);
        if (!(push > 0f))
        {
            return false;
        }

        return true;
    }

    /// <summary>
    /// The velocity <paramref name="v"/> and acceleration <paramref name="a"/> (the support's frame, in its plane) of a
    /// dragged crease segment of sliding body <paramref name="i"/> starting at <paramref name="time"/>: across the crease
    /// line the body keeps the crease surface's pace (its support's own acceleration is taken out, so it stays there as
    /// the support speeds up or slows down); along the line, gravity and the friction of its slide on the support move
    /// it. False when the support no longer drags it into the crease surface (the crease is then left).
    /// </summary>
    private bool DraggedSegment(int i, double time, in SurfaceFrame frame, out Vector3 v, out Vector3 a)
    {
        ref readonly SlideState sl = ref _slide[i];
        v = Vector3.Zero;
        a = Vector3.Zero;
        Vector3 n1 = frame.Rotate(sl.Normal);
        Vector3 line = frame.Rotate(sl.Crease);
        Vector3 n2 = frame.Rotate(sl.CreaseNormal);
        if (!SupportDragsInto(i, time, sl.Support, frame, n1, sl.CreaseSurface, n2, line))
        {
            return false;
        }

        Double3 center = CenterOf(i);
        SurfaceFrame wall = SurfaceFrameAt(sl.CreaseSurface, time);
        Vector3 q = wall.PointVelocity((center - wall.Origin).ToVector3());
        Vector3 p = frame.PointVelocity((center - frame.Origin).ToVector3());
        Vector3 w = VelocityOf(i);
        Vector3 held = q + Vector3.Dot(w - q, line) * line;
        Vector3 relative = held - p;
        relative -= Vector3.Dot(relative, n1) * n1;
        float speed = relative.Length();
        float press = -Vector3.Dot(_gravity, n1);
        float along = Vector3.Dot(_gravity, line) - (speed > 0f ? _body[i].Style.Friction * press * Vector3.Dot(relative, line) / speed : 0f);
        Vector3 supportAcceleration = SupportAcceleration(sl.Support, time);
        supportAcceleration -= Vector3.Dot(supportAcceleration, n1) * n1;
        v = frame.Unrotate(relative);
        a = frame.Unrotate(along * line - supportAcceleration);
        return true;
    }

    /// <summary>
    /// The acceleration (world) of support <paramref name="s"/> at <paramref name="time"/> as far as a slide on it needs
    /// it: a body sliding along its own support speeds up or slows down by its slide's acceleration; anything else (a
    /// collider, a resting body, a frame) is taken as moving at constant velocity between segment starts.
    /// </summary>
    private Vector3 SupportAcceleration(in Surface s, double time)
    {
        if (s.Kind != SurfaceKind.Body || !BodySupportAlive(s) || _body[s.Index].Mode != BodyMode.Slide)
        {
            return Vector3.Zero;
        }

        ref readonly SlideState under = ref _slide[s.Index];
        return SurfaceFrameAt(under.Support, time).Rotate(under.Acceleration);
    }
}
