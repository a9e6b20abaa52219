using System;
using System.Numerics;

namespace CartoonSim.Rendering;

/// <summary>
/// Look-at camera, perspective or orthographic. Matrices are System.Numerics ROW-VECTOR convention
/// (p_clip = p * View * Projection) with OpenGL clip depth (-w..w). World is Y-up, right-handed.
/// </summary>
public sealed class Camera
{
    public Vector3 Position { get; set; } = new(0, 2, 8);

    public Vector3 Target { get; set; } = Vector3.Zero;

    public Vector3 Up { get; set; } = Vector3.UnitY;

    /// <summary>Vertical field of view in degrees (perspective mode).</summary>
    public float FovYDegrees { get; set; } = 45f;

    public float Near { get; set; } = 0.05f;

    public float Far { get; set; } = 500f;

    /// <summary>When true, an orthographic projection showing <see cref="OrthoHeight"/> world units vertically.</summary>
    public bool Orthographic { get; set; }

    public float OrthoHeight { get; set; } = 10f;

    public static Camera Perspective(Vector3 position, Vector3 target, float fovYDegrees = 45f) =>
        new() { Position = position, Target = target, FovYDegrees = fovYDegrees };

    public static Camera Ortho(Vector3 position, Vector3 target, float viewHeight) =>
        new() { Position = position, Target = target, Orthographic = true, OrthoHeight = viewHeight };

    /// <summary>Camera on a sphere around <paramref name="target"/>: yaw about +Y (0 = looking along -Z), pitch up, in radians.</summary>
    public static Camera Orbit(Vector3 target, float distance, float yaw, float pitch, float fovYDegrees = 45f)
    {
        Vector3 back = new(MathF.Sin(yaw) * MathF.Cos(pitch), MathF.Sin(pitch), MathF.Cos(yaw) * MathF.Cos(pitch));
        return Perspective(target + (back * distance), target, fovYDegrees);
    }

    public Matrix4x4 View => Matrix4x4.CreateLookAt(Position, Target, SafeUp());

    /// <summary>GL-convention projection for the given aspect ratio (width / height).</summary>
    public Matrix4x4 Projection(float aspect)
    {
        float n = Near, f = Far;
        if (Orthographic)
        {
            float h = OrthoHeight, w = h * aspect;
            return new Matrix4x4(
                2f / w, 0, 0, 0,
                0, 2f / h, 0, 0,
                0, 0, -2f / (f - n), 0,
                0, 0, -(f + n) / (f - n), 1);
        }

        float t = 1f / MathF.Tan(FovYDegrees * MathF.PI / 360f);
        return new Matrix4x4(
            t / aspect, 0, 0, 0,
            0, t, 0, 0,
            0, 0, (f + n) / (n - f), -1,
            0, 0, 2f * f * n / (n - f), 0);
    }

    /// <summary>View * Projection (row-vector convention).</summary>
    public Matrix4x4 ViewProjection(float aspect) => View * Projection(aspect);

    /// <summary>
    /// Projects a world point to pixel coordinates of a width x height image (x right, y DOWN, as in the PNG;
    /// pixel centres at +0.5). Also returns the clip w (negative = behind the camera).
    /// </summary>
    public (Vector2 Pixel, float W) WorldToPixel(Vector3 world, int width, int height)
    {
        Vector4 c = Vector4.Transform(new Vector4(world, 1f), ViewProjection(width / (float)height));
        Vector2 ndc = new(c.X / c.W, c.Y / c.W);
        return (new Vector2((ndc.X + 1f) * 0.5f * width, (1f - ndc.Y) * 0.5f * height), c.W);
    }

    /// <summary>Pixels per world unit at the image centre for an orthographic camera.</summary>
    public float OrthoPixelsPerUnit(int height) => height / OrthoHeight;

    private Vector3 SafeUp()
    {
        Vector3 fwd = Target - Position;
        return Vector3.Cross(fwd, Up).LengthSquared() < 1e-10f * Math.Max(fwd.LengthSquared(), 1e-10f)
            ? (MathF.Abs(fwd.Y) > 0f ? -Vector3.UnitZ : Vector3.UnitY)
            : Up;
    }
}
