using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Model;
using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks.Floor;

/// <summary>
/// One body's free-flight state as the floor kernels keep it, and the scalar per-body step: the exact work
/// CartoonSim's free-flight path does per body and step (ballistic segment in closed form, stretch from speed,
/// alignment of the principal axis by minimal rotation onto the velocity or, on a steep path near its apex, onto the
/// leaning target of <see cref="Alignment.AlignAlongPath"/>, re-base after 30 s), written out in plain float and double
/// arithmetic in a fixed operation order that the SIMD kernel repeats lane by lane. (A non-steep path through its
/// apex is aligned through the apex direction by CartoonSim: the two turns and the direct one lie in the plane of the
/// parabola, so they give the same orientation up to round-off and the floor takes the direct one.)
/// </summary>
public struct FreeFlightBody
{
    /// <summary>A segment whose local time exceeds this (s) is re-based at the end of the step.</summary>
    public const float RebaseSeconds = 30f;

    /// <summary>Squared speed (m^2/s^2) below which the direction of travel is undefined and the orientation is held (<see cref="Alignment.HoldSpeed"/>²).</summary>
    public const float HoldSpeedSquared = Alignment.HoldSpeed * Alignment.HoldSpeed;

    /// <summary>Centre at <see cref="OriginTime"/> (m).</summary>
    public double OriginX, OriginY, OriginZ;

    /// <summary>World time (s) the ballistic segment starts at.</summary>
    public double OriginTime;

    /// <summary>Centre at the current time (m).</summary>
    public double CenterX, CenterY, CenterZ;

    /// <summary>Velocity at <see cref="OriginTime"/> (m/s).</summary>
    public float V0X, V0Y, V0Z;

    /// <summary>Velocity at the current time (m/s).</summary>
    public float VX, VY, VZ;

    /// <summary>Orientation of the deformation frame (local x = principal axis).</summary>
    public float QX, QY, QZ, QW;

    /// <summary>+1 when local x points along travel, -1 against.</summary>
    public float Sign;

    /// <summary>Free-space stretch s.</summary>
    public float Stretch;

    /// <summary>The style's s_max.</summary>
    public float MaxStretch;

    /// <summary>The style's k_str.</summary>
    public float StretchRate;

    /// <summary>
    /// The state CartoonSim gives a new body of <paramref name="def"/> created at world time
    /// <paramref name="time"/>: segment at its position and velocity, normalised orientation aligned once with the
    /// velocity (forward sign +1 before that), stretch from the initial speed.
    /// </summary>
    public static FreeFlightBody FromScene(SceneBody def, double time)
    {
        ArgumentNullException.ThrowIfNull(def);
        Quaternion q = Quaternion.Normalize(def.Orientation);
        var body = new FreeFlightBody
        {
            OriginX = def.Position.X,
            OriginY = def.Position.Y,
            OriginZ = def.Position.Z,
            OriginTime = time,
            CenterX = def.Position.X,
            CenterY = def.Position.Y,
            CenterZ = def.Position.Z,
            V0X = def.Velocity.X,
            V0Y = def.Velocity.Y,
            V0Z = def.Velocity.Z,
            VX = def.Velocity.X,
            VY = def.Velocity.Y,
            VZ = def.Velocity.Z,
            QX = q.X,
            QY = q.Y,
            QZ = q.Z,
            QW = q.W,
            Sign = 1f,
            MaxStretch = def.Style.MaxStretch,
            StretchRate = def.Style.StretchRate,
        };
        body.Stretch = body.StretchOf(body.SpeedSquared(body.VX, body.VY, body.VZ));
        body.Align(body.VX, body.VY, body.VZ);
        return body;
    }

    /// <summary>Moves the body to world time <paramref name="end"/> under <paramref name="gravity"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Advance(double end, in FreeFlightGravity gravity)
    {
        float gx = gravity.X, gy = gravity.Y, gz = gravity.Z;
        // The velocity at the step start decides whether the path is steep (as AlignAlongPath's from).
        float fx = VX, fy = VY, fz = VZ;
        float t = (float)(end - OriginTime);
        VX = V0X + (gx * t);
        VY = V0Y + (gy * t);
        VZ = V0Z + (gz * t);
        float ht = 0.5f * t;
        float dx = (V0X + (ht * gx)) * t;
        float dy = (V0Y + (ht * gy)) * t;
        float dz = (V0Z + (ht * gz)) * t;
        CenterX = OriginX + dx;
        CenterY = OriginY + dy;
        CenterZ = OriginZ + dz;
        Stretch = StretchOf(SpeedSquared(VX, VY, VZ));
        Target(fx, fy, fz, gravity, out float ex, out float ey, out float ez);
        Align(ex, ey, ez);
        if (t > RebaseSeconds)
        {
            OriginX = CenterX;
            OriginY = CenterY;
            OriginZ = CenterZ;
            V0X = VX;
            V0Y = VY;
            V0Z = VZ;
            OriginTime = end;
        }
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private readonly float SpeedSquared(float x, float y, float z) => (x * x) + (y * y) + (z * z);

    /// <summary>The free-space stretch at squared speed <paramref name="speedSq"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private readonly float StretchOf(float speedSq)
    {
        float k = StretchRate * MathF.Sqrt(speedSq);
        return ((k * MaxStretch) + 1f) / (k + 1f);
    }

    /// <summary>
    /// The direction the axis follows after a step from velocity (<paramref name="fx"/>, ..) to the current one: the
    /// velocity, except on a steep path (across gravity under <see cref="Alignment.SteepSpeed"/>, decided from the
    /// start) inside its window (|along| under sqrt(across |g| / MaxApexTurnRate)), where the across part is scaled
    /// by (along / window)², as <see cref="Alignment.AlignAlongPath"/> does.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private readonly void Target(float fx, float fy, float fz, in FreeFlightGravity gravity, out float ex, out float ey, out float ez)
    {
        ex = VX;
        ey = VY;
        ez = VZ;
        if (!gravity.HasDirection)
        {
            return;
        }

        float gx = gravity.X, gy = gravity.Y, gz = gravity.Z, g = gravity.Length;
        float c = ((((fx * gx) + (fy * gy)) + (fz * gz)) / g) / g;
        float ax = fx - (gx * c), ay = fy - (gy * c), az = fz - (gz * c);
        float acrossSq = ((ax * ax) + (ay * ay)) + (az * az);
        if (!(acrossSq < gravity.SteepSquared))
        {
            return;
        }

        float along = (((VX * gx) + (VY * gy)) + (VZ * gz)) / g;
        float d = along / g;
        float bx = VX - (gx * d), by = VY - (gy * d), bz = VZ - (gz * d);
        float window = MathF.Sqrt((MathF.Sqrt(acrossSq) * g) / Alignment.MaxApexTurnRate);
        float u = MathF.Abs(along);
        if (!(u < window))
        {
            return;
        }

        float k = u / window;
        float kk = k * k;
        ex = (gravity.DownX * along) + (bx * kk);
        ey = (gravity.DownY * along) + (by * kk);
        ez = (gravity.DownZ * along) + (bz * kk);
    }

    /// <summary>The principal axis turned onto (<paramref name="ex"/>, <paramref name="ey"/>, <paramref name="ez"/>) by minimal rotation, flipping the forward sign past 90 degrees (held below <see cref="HoldSpeedSquared"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void Align(float ex, float ey, float ez)
    {
        float speedSq = SpeedSquared(ex, ey, ez);
        if (speedSq < HoldSpeedSquared)
        {
            return;
        }

        float speed = MathF.Sqrt(speedSq);

        float qx = QX, qy = QY, qz = QZ, qw = QW;
        float ax = 1f - (2f * ((qy * qy) + (qz * qz)));
        float ay = 2f * ((qx * qy) + (qw * qz));
        float az = 2f * ((qx * qz) - (qw * qy));
        float scale = Sign / speed;
        float tx = ex * scale, ty = ey * scale, tz = ez * scale;
        float c = (ax * tx) + (ay * ty) + (az * tz);
        if (c < 0f)
        {
            Sign = -Sign;
            tx = -tx;
            ty = -ty;
            tz = -tz;
            c = -c;
        }

        float w = 1f + c;
        float inv = 1f / MathF.Sqrt(2f * w);
        float rx = ((ay * tz) - (az * ty)) * inv;
        float ry = ((az * tx) - (ax * tz)) * inv;
        float rz = ((ax * ty) - (ay * tx)) * inv;
        float rw = w * inv;
        // r * q, System.Numerics order: cross(r, q) + r * q.w + q * r.w, and r.w q.w - dot(r, q).
        float nx = (rx * qw) + (qx * rw) + ((ry * qz) - (rz * qy));
        float ny = (ry * qw) + (qy * rw) + ((rz * qx) - (rx * qz));
        float nz = (rz * qw) + (qz * rw) + ((rx * qy) - (ry * qx));
        float nw = (rw * qw) - ((rx * qx) + (ry * qy) + (rz * qz));
        float renorm = 0.5f * (3f - ((nx * nx) + (ny * ny) + (nz * nz) + (nw * nw)));
        QX = nx * renorm;
        QY = ny * renorm;
        QZ = nz * renorm;
        QW = nw * renorm;
    }
}
