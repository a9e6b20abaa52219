using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks.Floor;

/// <summary>
/// One body's free-flight state as the floor kernels keep it, and the scalar per-body step: the exact work
/// CartoonSim's free-flight path does per body and step (ballistic segment in closed form, stretch from speed,
/// alignment of the principal axis with the velocity by minimal rotation, re-base after 30 s), written out in plain
/// float and double arithmetic in a fixed operation order that the SIMD kernel repeats lane by lane.
/// </summary>
public struct FreeFlightBody
{
    /// <summary>A segment whose local time exceeds this (s) is re-based at the end of the step.</summary>
    public const float RebaseSeconds = 30f;

    /// <summary>Squared speed (m^2/s^2) below which the direction of travel is undefined and the orientation is held.</summary>
    public const float HoldSpeedSquared = 1e-8f;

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
        body.StretchAndAlign();
        return body;
    }

    /// <summary>Moves the body to world time <paramref name="end"/> under gravity (<paramref name="gx"/>, <paramref name="gy"/>, <paramref name="gz"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Advance(double end, float gx, float gy, float gz)
    {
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
        StretchAndAlign();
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

    /// <summary>Stretch from the current speed, then the principal axis turned onto the velocity (held below <see cref="HoldSpeedSquared"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void StretchAndAlign()
    {
        float speedSq = (VX * VX) + (VY * VY) + (VZ * VZ);
        float speed = MathF.Sqrt(speedSq);
        float k = StretchRate * speed;
        Stretch = ((k * MaxStretch) + 1f) / (k + 1f);
        if (speedSq < HoldSpeedSquared)
        {
            return;
        }

        float qx = QX, qy = QY, qz = QZ, qw = QW;
        float ax = 1f - (2f * ((qy * qy) + (qz * qz)));
        float ay = 2f * ((qx * qy) + (qw * qz));
        float az = 2f * ((qx * qz) - (qw * qy));
        float scale = Sign / speed;
        float tx = VX * scale, ty = VY * scale, tz = VZ * scale;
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
