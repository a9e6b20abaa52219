using System;
using System.Numerics;
using CartoonSim.Rendering;

namespace CartoonSim.Demo.Drawing;

/// <summary>Cameras that frame a box of the world.</summary>
public static class Framing
{
    /// <summary>
    /// Orthographic camera looking along -Z (side-on, as the paper's figures), showing all of <paramref name="bounds"/>
    /// with a <paramref name="margin"/> fraction of border.
    /// </summary>
    public static Camera SideOrtho(Bounds3 bounds, float aspect, float margin = 0.04f)
    {
        Vector3 c = bounds.Center, s = bounds.Size;
        float height = MathF.Max(MathF.Max(s.Y, s.X / aspect) * (1f + (2f * margin)), 0.5f);
        float distance = s.Z + 20f;
        Camera cam = Camera.Ortho(c + new Vector3(0, 0, distance), c, height);
        cam.Near = 0.1f;
        cam.Far = (2f * distance) + s.Z;
        return cam;
    }

    /// <summary>
    /// Orthographic camera looking straight down (-Y, with -Z up in the picture so +X runs to the right), showing the
    /// XZ extent of <paramref name="bounds"/> with a <paramref name="margin"/> fraction of border.
    /// </summary>
    public static Camera TopOrtho(Bounds3 bounds, float aspect, float margin = 0.04f)
    {
        Vector3 c = bounds.Center, s = bounds.Size;
        float height = MathF.Max(MathF.Max(s.Z, s.X / aspect) * (1f + (2f * margin)), 0.5f);
        float distance = s.Y + 20f;
        Camera cam = Camera.Ortho(c + new Vector3(0, distance, 0), c, height);
        cam.Up = -Vector3.UnitZ;
        cam.Near = 0.1f;
        cam.Far = (2f * distance) + s.Y;
        return cam;
    }

    /// <summary>Perspective camera orbiting the centre of <paramref name="bounds"/> (yaw, pitch in radians) that fits its bounding sphere.</summary>
    public static Camera Perspective(Bounds3 bounds, float aspect, float yaw, float pitch, float fovYDegrees = 40f, float zoom = 1f)
    {
        float half = fovYDegrees * MathF.PI / 360f;
        float halfX = MathF.Atan(MathF.Tan(half) * aspect);
        float distance = bounds.Radius / MathF.Sin(MathF.Min(half, halfX)) * zoom;
        Camera cam = Camera.Orbit(bounds.Center, distance, yaw, pitch, fovYDegrees);
        cam.Near = MathF.Max(0.02f, distance * 0.01f);
        cam.Far = distance * 4f;
        return cam;
    }

    /// <summary>True when everything moves in (or close to) the XY plane, so a side-on view shows it all.</summary>
    public static bool IsFlat(Bounds3 bounds)
    {
        Vector3 s = bounds.Size;
        return s.Z <= 0.35f * MathF.Max(s.X, s.Y) + 1.5f;
    }
}
