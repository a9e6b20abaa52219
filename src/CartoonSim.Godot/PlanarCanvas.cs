using System;
using System.Numerics;
using GodotTransform2D = Godot.Transform2D;
using GodotVector2 = Godot.Vector2;

namespace CartoonSim.Godot;

/// <summary>
/// Conversions between a planar CartoonSim world (the XY plane, metres, Y up) and Godot's 2D canvas (pixels, Y down):
/// canvas = (x · pixelsPerMetre, −y · pixelsPerMetre). Pure functions over Godot's managed math types.
/// </summary>
public static class PlanarCanvas
{
    /// <summary>A world point or vector (its Z dropped) in canvas units: scaled and Y-flipped (a scale of 1 only flips a unit normal).</summary>
    public static GodotVector2 ToCanvas(Vector3 world, float pixelsPerMetre) => new(world.X * pixelsPerMetre, -world.Y * pixelsPerMetre);

    /// <summary>A canvas point or vector as a world one on the Z = 0 plane.</summary>
    public static Vector3 ToWorld(GodotVector2 canvas, float pixelsPerMetre) => new(canvas.X / pixelsPerMetre, -canvas.Y / pixelsPerMetre, 0f);

    /// <summary>
    /// The world orientation of a node at canvas rotation <paramref name="rotation"/> (radians; Godot turns clockwise on
    /// screen for positive angles, which is clockwise in the Y-up world too): a rotation of −rotation about Z.
    /// </summary>
    public static Quaternion ToWorldOrientation(float rotation) => Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -rotation);

    /// <summary>
    /// The pose as a canvas transform for a node whose children are drawn in pixels at the body's rest size (the sprite of
    /// an undeformed body), centred on the body: <c>T * q</c> is the canvas point of rest-sprite pixel <c>q</c>. The linear
    /// part is the pose's XY block conjugated by the Y flip (rotation by −θ, scale (s, 1/s)); the origin is the centre.
    /// </summary>
    public static GodotTransform2D ToGodotTransform2D(this in BodyPose pose, float pixelsPerMetre)
    {
        Matrix4x4 m = pose.Matrix;
        return new GodotTransform2D(new GodotVector2(m.M11, -m.M12), new GodotVector2(-m.M21, m.M22), ToCanvas(pose.Center, pixelsPerMetre));
    }

    /// <summary>Checks a pixels-per-metre scale.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="pixelsPerMetre"/> is not finite and &gt; 0.</exception>
    public static void CheckScale(float pixelsPerMetre)
    {
        if (!(pixelsPerMetre > 0f) || !float.IsFinite(pixelsPerMetre))
        {
            throw new ArgumentOutOfRangeException(nameof(pixelsPerMetre), pixelsPerMetre, "pixelsPerMetre must be finite and > 0.");
        }
    }
}
