using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Model;

/// <summary>
/// Keeps the principal axis on the line of travel by minimal rotation (parallel transport), so roll about the
/// axis is never snapped to a world basis. A sharp reversal (more than 90 degrees) flips the forward sign
/// instead of turning the body over (paper §3.2).
/// </summary>
internal static class Alignment
{
    /// <summary>Below this speed (m/s, 1 cm/s) the direction of travel is too uncertain to follow (it turns fast and its stretch is nil): the orientation is held.</summary>
    public const float HoldSpeed = 1e-2f;

    /// <summary>
    /// Turns <paramref name="orientation"/> so that its local x axis lies along <paramref name="velocity"/> times
    /// the forward sign, flipping the sign when the turn would exceed 90 degrees.
    /// </summary>
    /// <param name="orientation">Orientation in and out (unit quaternion).</param>
    /// <param name="forwardSign">+1 when local x points along travel, -1 when it points against; updated on a reversal.</param>
    /// <param name="velocity">Current velocity.</param>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Align(ref Quaternion orientation, ref float forwardSign, Vector3 velocity)
    {
        if (!AxisOntoTravel(orientation, forwardSign, velocity, out Vector3 axis, out Vector3 target, out float cos))
        {
            return;
        }

        if (cos < 0f)
        {
            // More than 90 degrees: the body keeps its pose and the forward direction changes sign.
            forwardSign = -forwardSign;
            target = new Vector3(-target.X, -target.Y, -target.Z);
            cos = -cos;
        }

        TurnAxis(ref orientation, axis, target, cos);
    }

    /// <summary>
    /// The terms of a turn of <paramref name="orientation"/>'s principal axis onto <paramref name="velocity"/> times
    /// <paramref name="forwardSign"/>: the axis, the unit target and their cosine; false (the orientation is held) below
    /// <see cref="HoldSpeed"/>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool AxisOntoTravel(Quaternion orientation, float forwardSign, Vector3 velocity, out Vector3 axis, out Vector3 target, out float cos)
    {
        // Written component by component in a fixed order: the SIMD free-flight pass repeats exactly these
        // operations, so both give bit-identical results.
        float vx = velocity.X, vy = velocity.Y, vz = velocity.Z;
        float speedSq = vx * vx + vy * vy + vz * vz;
        if (speedSq < HoldSpeed * HoldSpeed)
        {
            axis = target = default;
            cos = 0f;
            return false;
        }

        float qx = orientation.X, qy = orientation.Y, qz = orientation.Z, qw = orientation.W;
        float inv = forwardSign / MathF.Sqrt(speedSq);
        float tx = vx * inv, ty = vy * inv, tz = vz * inv;
        // The principal axis: local x of the orientation (the first column of its rotation matrix).
        float ax = 1f - 2f * (qy * qy + qz * qz);
        float ay = 2f * (qx * qy + qw * qz);
        float az = 2f * (qx * qz - qw * qy);
        axis = new Vector3(ax, ay, az);
        target = new Vector3(tx, ty, tz);
        cos = ax * tx + ay * ty + az * tz;
        return true;
    }

    /// <summary>
    /// Turns <paramref name="orientation"/> by the minimal rotation taking its unit principal axis <paramref name="axis"/>
    /// onto unit <paramref name="target"/>, <paramref name="cos"/> their cosine (at or above zero).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void TurnAxis(ref Quaternion orientation, Vector3 axis, Vector3 target, float cos)
    {
        // Component by component, as AxisOntoTravel (the SIMD free-flight pass repeats these operations too).
        float qx = orientation.X, qy = orientation.Y, qz = orientation.Z, qw = orientation.W;
        float ax = axis.X, ay = axis.Y, az = axis.Z;
        float tx = target.X, ty = target.Y, tz = target.Z;
        // r = (axis x target, 1 + cos) / sqrt(2 (1 + cos)) is the minimal rotation between the two unit vectors.
        float w = 1f + cos;
        float k = 1f / MathF.Sqrt(2f * w);
        float rx = (ay * tz - az * ty) * k;
        float ry = (az * tx - ax * tz) * k;
        float rz = (ax * ty - ay * tx) * k;
        float rw = w * k;
        // q' = r q (Hamilton product).
        float nx = rw * qx + rx * qw + (ry * qz - rz * qy);
        float ny = rw * qy + ry * qw + (rz * qx - rx * qz);
        float nz = rw * qz + rz * qw + (rx * qy - ry * qx);
        float nw = rw * qw - (rx * qx + ry * qy + rz * qz);
        // Both factors are unit, so |q'|^2 = 1 + e with e at round-off: one Newton step of the inverse square root,
        // (3 - |q'|^2) / 2, renormalises it without a square root or a division.
        float m = 0.5f * (3f - (nx * nx + ny * ny + nz * nz + nw * nw));
        orientation = new Quaternion(nx * m, ny * m, nz * m, nw * m);
    }

    /// <summary>
    /// An axis whose cosine with the line of travel is within this of zero lies across the line: which end of the line
    /// <see cref="Align"/> turns it onto is then round-off's choice.
    /// </summary>
    public const float AcrossCosine = 1e-4f;

    /// <summary>
    /// Turns <paramref name="orientation"/> by minimal rotation so that its local x axis lies along
    /// <paramref name="velocity"/> times <paramref name="forwardSign"/>, never flipping the sign (the axis must be within
    /// 90 degrees of that end, or nearly: the turn is taken as <see cref="Align"/> takes it for a cosine at or above zero).
    /// </summary>
    public static void TurnOnto(ref Quaternion orientation, float forwardSign, Vector3 velocity)
    {
        // The same terms and turn as Align's, so where Align keeps the sign both give the same bits.
        if (AxisOntoTravel(orientation, forwardSign, velocity, out Vector3 axis, out Vector3 target, out float cos))
        {
            TurnAxis(ref orientation, axis, target, cos);
        }
    }

    /// <summary>Fastest the axis turns at a steep path's apex (rad/s): one turn a second.</summary>
    public const float MaxApexTurnRate = 2f * MathF.PI;

    /// <summary>
    /// Fastest the axis of a free path turns (rad/s) while its pose is continuous: 16 × <see cref="MaxApexTurnRate"/>,
    /// the lean of the narrowest start window (<see cref="MinStartWindow"/>); a path that is not steep turns at most at
    /// <see cref="MaxApexTurnRate"/>.
    /// </summary>
    public const float MaxFreeTurnRate = MaxApexTurnRate / (MinStartWindow * MinStartWindow);

    /// <summary>
    /// A path whose speed across gravity is under this (m/s, for gravity of magnitude <paramref name="gravity"/>) is
    /// steep: at its apex the direction of travel turns faster than <see cref="MaxApexTurnRate"/>, which reads as a pop.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float SteepSpeed(float gravity) => gravity / MaxApexTurnRate;

    /// <summary>
    /// Aligns along a stretch of free flight whose velocity goes from <paramref name="from"/> to <paramref name="to"/>
    /// under <paramref name="gravity"/>, by minimal rotation as <see cref="Align"/>, so that the same motion gives the
    /// same orientation whatever steps it is cut into. A path that passes its apex turns the axis through the apex
    /// direction. A steep path (speed across gravity <c>a</c> under <see cref="SteepSpeed"/>, a nearly vertical bounce)
    /// would swing its axis through the horizontal at its apex faster than <see cref="MaxApexTurnRate"/>: while its speed
    /// along gravity <c>u</c> is under the window <c>W = sqrt(a |g| / MaxApexTurnRate)</c> the axis follows the velocity
    /// with its across part scaled by (u / W)², so it leans by atan(u MaxApexTurnRate / |g|) only, passes upright
    /// through the apex (where the forward sign flips), turns no faster than MaxApexTurnRate, and meets the velocity
    /// again at the window's edge. A path that starts inside the window uses the narrower window its start axis shows
    /// (<see cref="SteepWindowFrom(Quaternion, Vector3, float, float, float)"/>), so the axis never jumps where a stretch starts.
    /// </summary>
    public static void AlignAlongPath(ref Quaternion orientation, ref float forwardSign, Vector3 from, Vector3 to, Vector3 gravity)
    {
        if (!AlignAlongPathBeforeVelocity(ref orientation, ref forwardSign, from, to, gravity))
        {
            Align(ref orientation, ref forwardSign, to);
        }
    }

    /// <summary>
    /// <see cref="AlignAlongPath"/> where it is more than <see cref="Align"/> onto <paramref name="to"/> from the
    /// orientation given: true when it aligned <paramref name="orientation"/> (through an apex, a steep window or its start
    /// lean); false, leaving both untouched, when the whole of <see cref="AlignAlongPath"/> is
    /// <c>Align(ref orientation, ref forwardSign, to)</c>, so a pass that already holds that alignment keeps it.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static bool AlignAlongPathBeforeVelocity(ref Quaternion orientation, ref float forwardSign, Vector3 from, Vector3 to, Vector3 gravity)
    {
        float gg = gravity.X * gravity.X + gravity.Y * gravity.Y + gravity.Z * gravity.Z;
        if (gg > MinGravitySquared)
        {
            float g = MathF.Sqrt(gg);
            float steep = SteepSpeed(g);
            // Steepness is decided from where the stretch starts (the speed across gravity is constant along a path).
            float alongFrom = (from.X * gravity.X + from.Y * gravity.Y + from.Z * gravity.Z) / g;
            Vector3 acrossFrom = from - gravity * (alongFrom / g);
            float acrossSq = acrossFrom.LengthSquared();
            if (acrossSq < steep * steep)
            {
                float alongTo = (to.X * gravity.X + to.Y * gravity.Y + to.Z * gravity.Z) / g;
                Vector3 down = gravity * (1f / g);
                float window = SteepWindowFrom(orientation, down, alongFrom, MathF.Sqrt(acrossSq), g, out bool noWindow);
                bool throughApex = alongFrom < 0f && alongTo > 0f;
                if (!noWindow && !throughApex && !(MathF.Abs(alongTo) < window) && !FollowsInHoldBand(from, to, window))
                {
                    // Out of the window at both ends, no start lean, no apex, not followed through the hold band:
                    // SteepTarget is the velocity itself.
                    return false;
                }

                Vector3 across = to - gravity * (alongTo / g);
                if (noWindow)
                {
                    // The start axis shows no usable window (docs/model.md, the apex): it turns onto the start's own lean
                    // first, decided once from the start state, and follows the lean from there. Turned from the start
                    // axis at every time instead, the pose was not continuous where the flight starts: exactly at the apex
                    // the lean has no length (the axis was held on its start line at tau = 0 and upright at any later
                    // time, a 90 degree turn in the first instant), and within round-off of it the turn from a level
                    // axis onto the near-upright lean went one way or the other pose by pose.
                    Align(ref orientation, ref forwardSign, SteepTarget(from, down, alongFrom, acrossFrom, window));
                }

                if (throughApex)
                {
                    // Through the apex, where the lean passes upright (SteepTarget's limit there): the axis turns through
                    // the vertical, as the same path cut into short stretches turns. The leans on either side add up
                    // to more than 90 degrees in a narrow window, and one turn from the first onto the second then took
                    // the other way round, through the level (a hull taking off near its apex swung 78 degrees one way
                    // in a 1/30 s step and 102 degrees the other in two 1/60 s steps, and its take-off lift, held out
                    // of the box it left, moved its centre by 8 mm: seed c56jP00U0A_1). Each half turns under 90
                    // degrees, so neither flips on the way; the flip is taken at the apex.
                    Align(ref orientation, ref forwardSign, down);
                }

                // A stretch that starts at or above the hold speed follows the lean through the band round the apex
                // where the velocity itself is slower (the lean has a direction there): held instead, the axis kept the
                // lean of wherever the stretch started, and a stretch cut in that band read its window from that held
                // axis, not from the path's lean (seed 0ssUZrP0SrU2, Model/SteepHoldBandTests).
                float fromSq = (from.X * from.X) + (from.Y * from.Y) + (from.Z * from.Z);
                Vector3 target = SteepTarget(to, down, alongTo, across, window, fromSq >= HoldSpeed * HoldSpeed);
                Align(ref orientation, ref forwardSign, target);
                return true;
            }

            Vector3 change = to - from;
            float span = (change.X * gravity.X + change.Y * gravity.Y + change.Z * gravity.Z) / gg;
            float apex = -(from.X * gravity.X + from.Y * gravity.Y + from.Z * gravity.Z) / gg;
            if (apex > 0f && apex <= span)
            {
                // Through the apex direction: each half turns less than 90 degrees, so no flip is taken on the way.
                Align(ref orientation, ref forwardSign, from + gravity * apex);
                Align(ref orientation, ref forwardSign, to);
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// True where <see cref="SteepTarget(Vector3, Vector3, float, Vector3, float, bool)"/> lengthens a velocity slower than
    /// the hold speed that <see cref="Align"/> would hold: a stretch that starts at or above the hold speed, with a window.
    /// (Decided with SteepTarget's own sums: the velocity's length as <see cref="Vector3.LengthSquared"/> gives it.)
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static bool FollowsInHoldBand(Vector3 from, Vector3 to, float window) =>
        window > 0f && to.LengthSquared() < HoldSpeed * HoldSpeed &&
        (from.X * from.X) + (from.Y * from.Y) + (from.Z * from.Z) >= HoldSpeed * HoldSpeed;

    /// <summary>Below this |g|² (m²/s⁴, float) gravity gives a path no direction: <see cref="AlignAlongPath"/> follows the velocity itself.</summary>
    internal const float MinGravitySquared = 1e-30f;

    /// <summary>True when <see cref="AlignAlongPath"/> applies its gravity rules (apex, steep path) for <paramref name="gravity"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static bool HasDirection(Vector3 gravity) => gravity.X * gravity.X + gravity.Y * gravity.Y + gravity.Z * gravity.Z > MinGravitySquared;

    /// <summary>The along-gravity speed (m/s) within which a steep path's axis leans less than its velocity.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static float SteepWindow(float across, float gravity) => MathF.Sqrt(across * gravity / MaxApexTurnRate);

    /// <summary>Lean (tangent from the vertical) up to which a start axis counts as upright: about ten times the float round-off of a unit axis's components.</summary>
    internal const float AxisRoundOff = 1e-6f;

    /// <summary>Narrowest start window, as a fraction of <see cref="SteepWindow"/>: the lean turns at most 1/0.25² = 16 times <see cref="MaxApexTurnRate"/>.</summary>
    internal const float MinStartWindow = 0.25f;

    /// <summary>
    /// The window of a steep path that starts at along-gravity speed <paramref name="alongFrom"/> with
    /// <paramref name="orientation"/>: <see cref="SteepWindow"/>, unless the path starts inside it. Then the window is the
    /// one whose lean the start axis already shows (at least |<paramref name="alongFrom"/>|, where the lean is the
    /// velocity's own), so the axis is continuous where the stretch starts: a body taking off along its velocity, or a
    /// segment re-based in the middle of a lean, keeps its axis at the start. A start within a quarter of the window
    /// of the apex (or a body almost still) whose axis shows a window under a quarter takes the full window: its axis
    /// turns onto the lean at the start. One that shows a quarter or more keeps it, so a path cut there (by a step or
    /// an event) turns as the uncut path does.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static float SteepWindowFrom(Quaternion orientation, Vector3 down, float alongFrom, float across, float gravity) =>
        SteepWindowFrom(orientation, down, alongFrom, across, gravity, out _);

    /// <summary>
    /// <see cref="SteepWindowFrom(Quaternion, Vector3, float, float, float)"/>, and whether the start axis shows no usable
    /// window (<paramref name="noWindow"/>: the full window is taken and the axis turns onto its lean at the start).
    /// </summary>
    internal static float SteepWindowFrom(Quaternion orientation, Vector3 down, float alongFrom, float across, float gravity, out bool noWindow)
    {
        noWindow = false;
        float window = SteepWindow(across, gravity);
        float u0 = MathF.Abs(alongFrom);
        if (!(u0 < window))
        {
            // Outside the window the start axis is the velocity's, which the lean meets.
            return window;
        }

        // The target's lean from the vertical is tan = across u / W² inside the window; the start axis's lean gives W².
        Vector3 axis = PrincipalAxis(orientation);
        float axisAlong = MathF.Abs(Vector3.Dot(axis, down));
        float axisAcross = (axis - Vector3.Dot(axis, down) * down).Length();
        // A lean within round-off of upright (a unit axis's components carry ~1e-7) shows no window: the axis is upright,
        // as the full window's lean is this near the apex. Read as a lean, a start 1.5e-8 m/s from the apex with an axis
        // 1.2e-7 off upright showed a window a third of the full one, which turned the axis at 78 rad/s (12 times
        // MaxApexTurnRate) on round-off alone, and the pair contact's opening rate read that as 15 m/s.
        float w2 = axisAcross > AxisRoundOff * axisAlong ? across * u0 * axisAlong / axisAcross : window * window;
        float shown = MathF.Min(window, MathF.Max(u0, MathF.Sqrt(w2)));
        if (u0 < MinStartWindow * window && !(shown >= MinStartWindow * window))
        {
            // At the apex itself (or still) a window narrower than a quarter would turn the axis without bound, so the
            // start aligns onto the full window's lean at once there. A window of a quarter or more that the axis shows is
            // kept even this near the apex: it is the lean of a path cut here (a re-based segment, a search started
            // mid-flight), and taking the full window there would swing the axis where the uncut path does not.
            noWindow = true;
            return window;
        }

        return shown;
    }

    /// <summary>
    /// The direction a steep path's axis follows at velocity <paramref name="v"/> (<paramref name="along"/> its
    /// component along unit gravity <paramref name="down"/>, <paramref name="across"/> the rest): the velocity itself
    /// once |along| reaches <paramref name="window"/>, its across part scaled by (along / window)² within.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Vector3 SteepTarget(Vector3 v, Vector3 down, float along, Vector3 across, float window) =>
        SteepTarget(v, down, along, across, window, false);

    /// <summary>
    /// <see cref="SteepTarget(Vector3, Vector3, float, Vector3, float)"/>, never shorter than the hold speed where
    /// <paramref name="follow"/> is set and the path has a window (the stretch started at or above the hold speed, so its
    /// axis is on the lean, not held).
    /// </summary>
    internal static Vector3 SteepTarget(Vector3 v, Vector3 down, float along, Vector3 across, float window, bool follow)
    {
        float u = MathF.Abs(along);
        Vector3 target = v;
        if (u < window)
        {
            float k = u / window;
            target = down * along + across * (k * k);
        }

        float targetSq = target.LengthSquared();
        float speedSq = v.LengthSquared();
        bool fast = speedSq >= HoldSpeed * HoldSpeed;
        if (targetSq < HoldSpeed * HoldSpeed && (fast || (follow && window > 0f)))
        {
            // Near the apex the lean's direction shrinks faster than the velocity: at the velocity's length, so
            // the axis is held only where the velocity itself is that slow. Held in a band round the apex, the
            // axis kept whatever lean the last step before the band left it, and a path cut inside the band
            // ended turned otherwise than the same path uncut (which the searches see). Where the velocity itself is
            // that slow, a stretch that started faster follows the lean too (at twice the hold speed, which
            // Align never holds): the path's lean has a direction there wherever the path has a window.
            float length = fast ? MathF.Sqrt(speedSq) : 2f * HoldSpeed;
            if (targetSq > 0f)
            {
                // (Scaled to its largest component first: a lean of denormal length has no finite ratio.)
                float largest = MathF.Max(MathF.Abs(target.X), MathF.Max(MathF.Abs(target.Y), MathF.Abs(target.Z)));
                Vector3 unit = target / largest;
                return unit * (length / unit.Length());
            }

            // Exactly at the apex the lean has no length: its limit from either side, the vertical line (held there
            // instead, the axis stood on its start line at the apex and upright an instant later).
            return down * length;
        }

        return target;
    }

    /// <summary>
    /// Aligns a body that starts a free segment with <paramref name="velocity"/> under <paramref name="gravity"/>: as
    /// <see cref="Align"/>, except that a body too slow to have a direction is aligned with the line it is about to move
    /// along (it falls), so its free flight never snaps it round a moment later.
    /// </summary>
    public static void AlignForStart(ref Quaternion orientation, ref float forwardSign, Vector3 velocity, Vector3 gravity) =>
        Align(ref orientation, ref forwardSign, StartLine(velocity, gravity));

    /// <summary>
    /// The line <see cref="AlignForStart"/> aligns a body with: <paramref name="velocity"/>, or for a body too slow to have
    /// a direction, the line it is about to move along under <paramref name="gravity"/> (shorter than
    /// <see cref="HoldSpeed"/>, it holds the axis, where neither has a direction).
    /// </summary>
    public static Vector3 StartLine(Vector3 velocity, Vector3 gravity)
    {
        float g = gravity.Length();
        // (A gravity too weak to have a length in float — denormal — has no direction to fall along either.)
        return velocity.LengthSquared() >= HoldSpeed * HoldSpeed || !(g > 1e-20f) ? velocity : velocity + gravity * (2f * HoldSpeed / g);
    }

    /// <summary>
    /// True when a path starting at <paramref name="velocity"/> under <paramref name="gravity"/> is steep and starts within
    /// a quarter of its window of its apex (<see cref="MinStartWindow"/>): where the start rules of the steep window apply.
    /// </summary>
    public static bool StartsNearSteepApex(Vector3 velocity, Vector3 gravity) =>
        SteepStart(velocity, gravity, out float g, out float along, out _, out float acrossSq)
        && MathF.Abs(along) < MinStartWindow * SteepWindow(MathF.Sqrt(acrossSq), g);

    /// <summary>
    /// The terms of a path starting at <paramref name="velocity"/> under <paramref name="gravity"/> (|g|, the speed along
    /// gravity, the velocity across it and its square), computed as <see cref="AlignAlongPath"/> computes them; false when
    /// the path is not steep (or gravity is nil, or the body slower than the hold speed).
    /// </summary>
    private static bool SteepStart(Vector3 velocity, Vector3 gravity, out float g, out float along, out Vector3 across, out float acrossSq)
    {
        g = along = acrossSq = 0f;
        across = default;
        float gg = gravity.X * gravity.X + gravity.Y * gravity.Y + gravity.Z * gravity.Z;
        if (!(gg > MinGravitySquared) || velocity.LengthSquared() < HoldSpeed * HoldSpeed)
        {
            return false;
        }

        g = MathF.Sqrt(gg);
        float steep = SteepSpeed(g);
        along = (velocity.X * gravity.X + velocity.Y * gravity.Y + velocity.Z * gravity.Z) / g;
        across = velocity - gravity * (along / g);
        acrossSq = across.LengthSquared();
        return acrossSq < steep * steep;
    }

    /// <summary>
    /// Turns <paramref name="orientation"/> onto the start lean of a steep path that starts at <paramref name="velocity"/>
    /// under <paramref name="gravity"/> with no usable window (within a quarter of the window of its apex, the axis
    /// showing a narrower one: <see cref="SteepWindowFrom(Quaternion, Vector3, float, float, float, out bool)"/>), as
    /// <see cref="AlignAlongPath"/> poses it at the path's start: upright at the apex itself. Returns false, changing
    /// nothing, for any other start (there the path's start pose is the velocity's, or the start axis's own window).
    /// </summary>
    public static bool TurnOntoSteepStart(ref Quaternion orientation, ref float forwardSign, Vector3 velocity, Vector3 gravity)
    {
        // The same terms as AlignAlongPath's, so the pose set here is the one the path starts in.
        if (!SteepStart(velocity, gravity, out float g, out float along, out Vector3 across, out float acrossSq))
        {
            return false;
        }

        Vector3 down = gravity * (1f / g);
        float window = SteepWindowFrom(orientation, down, along, MathF.Sqrt(acrossSq), g, out bool noWindow);
        if (!noWindow)
        {
            return false;
        }

        Align(ref orientation, ref forwardSign, SteepTarget(velocity, down, along, across, window));
        return true;
    }

    /// <summary>
    /// The minimal rotation taking unit <paramref name="from"/> to unit <paramref name="to"/>, given their dot
    /// product (must be &gt;= 0 here, so the half-vector form never degenerates).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Quaternion Between(Vector3 from, Vector3 to, float cos)
    {
        Vector3 c = Vector3.Cross(from, to);
        // q = (c, 1 + cos) normalised is the rotation by the angle between the vectors about their common normal;
        // |q|^2 = sin^2 + (1 + cos)^2 = 2 (1 + cos) for unit vectors, so one reciprocal square root normalises it.
        float w = 1f + cos;
        float inv = 1f / MathF.Sqrt(2f * w);
        return new Quaternion(c * inv, w * inv);
    }

    /// <summary>The local x axis of <paramref name="q"/> in world space (the first column of its rotation matrix).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Vector3 PrincipalAxis(Quaternion q) => new(
        1f - 2f * (q.Y * q.Y + q.Z * q.Z),
        2f * (q.X * q.Y + q.W * q.Z),
        2f * (q.X * q.Z - q.W * q.Y));

    /// <summary>The minimal rotation from one unit vector to another, for any angle (uses a perpendicular axis at 180 degrees).</summary>
    internal static Quaternion BetweenAny(Vector3 from, Vector3 to)
    {
        float cos = Vector3.Dot(from, to);
        if (cos > -0.9999f)
        {
            return Between(from, to, cos);
        }

        Vector3 perp = Vector3.Cross(from, MathF.Abs(from.X) < 0.9f ? Vector3.UnitX : Vector3.UnitY);
        return Quaternion.CreateFromAxisAngle(Vector3.Normalize(perp), MathF.PI);
    }
}
