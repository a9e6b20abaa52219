using System;
using System.Numerics;
using Microsoft.Xna.Framework.Graphics;
using XnaColor = Microsoft.Xna.Framework.Color;
using XnaVector2 = Microsoft.Xna.Framework.Vector2;

namespace CartoonSim.MonoGame;

/// <summary>
/// The screen mapping of a planar world (<see cref="DeformationMode.Planar"/>, the XY plane in metres, Y up) for
/// SpriteBatch (pixels, Y down): screen = <see cref="Origin"/> + (x · <see cref="PixelsPerMetre"/>, −y · <see cref="PixelsPerMetre"/>).
/// <see cref="Sprite"/> turns a pose into SpriteBatch's position, rotation and Vector2 scale.
/// </summary>
public readonly struct PlanarView
{
    /// <summary>Creates a view with <paramref name="pixelsPerMetre"/> and the screen pixel <paramref name="origin"/> of the world origin.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="pixelsPerMetre"/> is not finite and &gt; 0, or the origin is not finite.</exception>
    public PlanarView(float pixelsPerMetre, XnaVector2 origin)
    {
        if (!(pixelsPerMetre > 0f) || !float.IsFinite(pixelsPerMetre))
        {
            throw new ArgumentOutOfRangeException(nameof(pixelsPerMetre), pixelsPerMetre, "pixelsPerMetre must be finite and > 0.");
        }

        if (!float.IsFinite(origin.X) || !float.IsFinite(origin.Y))
        {
            throw new ArgumentOutOfRangeException(nameof(origin), origin, "origin must have finite components.");
        }

        PixelsPerMetre = pixelsPerMetre;
        Origin = origin;
    }

    /// <summary>Screen pixels per world metre.</summary>
    public float PixelsPerMetre { get; }

    /// <summary>Screen position (pixels) of the world origin.</summary>
    public XnaVector2 Origin { get; }

    /// <summary>The screen point of a world point (its Z is dropped).</summary>
    public XnaVector2 ToScreen(Vector3 world) => new(Origin.X + (world.X * PixelsPerMetre), Origin.Y - (world.Y * PixelsPerMetre));

    /// <summary>The world point (Z = 0) under a screen point.</summary>
    public Vector3 ToWorld(XnaVector2 screen) => new((screen.X - Origin.X) / PixelsPerMetre, (Origin.Y - screen.Y) / PixelsPerMetre, 0f);

    /// <summary>
    /// The sprite of a body at <paramref name="pose"/> for a texture of <paramref name="textureSize"/> pixels that shows the
    /// undeformed body's <paramref name="restSize"/> (full width along local X and height along local Y, metres; 2r × 2r
    /// for a circle of radius r), drawn with its origin at the texture's centre. The scale carries the stretch
    /// (s along the principal axis, 1/s across it); the rotation is the principal axis's angle, negated for Y down
    /// (planar orientations are rotations about Z: the core rejects others).
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">A size component is not finite and &gt; 0.</exception>
    public PlanarSprite Sprite(in BodyPose pose, Vector2 restSize, XnaVector2 textureSize)
    {
        Positive(restSize.X, restSize.Y, nameof(restSize));
        Positive(textureSize.X, textureSize.Y, nameof(textureSize));
        Matrix4x4 m = pose.Matrix; // rows 1 and 2: world images of the local X and Y axes (scaled)
        float lengthX = MathF.Sqrt((m.M11 * m.M11) + (m.M12 * m.M12));
        float lengthY = MathF.Sqrt((m.M21 * m.M21) + (m.M22 * m.M22));
        return new PlanarSprite(
            ToScreen(pose.Center),
            -MathF.Atan2(m.M12, m.M11),
            new XnaVector2(lengthX * PixelsPerMetre * restSize.X / textureSize.X, lengthY * PixelsPerMetre * restSize.Y / textureSize.Y));
    }

    /// <summary>Draws <paramref name="texture"/> (showing the undeformed body's <paramref name="restSize"/>, metres) at <paramref name="pose"/>.</summary>
    public void Draw(SpriteBatch spriteBatch, Texture2D texture, in BodyPose pose, Vector2 restSize, XnaColor color, float layerDepth = 0f)
    {
        ArgumentNullException.ThrowIfNull(spriteBatch);
        ArgumentNullException.ThrowIfNull(texture);
        var size = new XnaVector2(texture.Width, texture.Height);
        PlanarSprite sprite = Sprite(pose, restSize, size);
        spriteBatch.Draw(texture, sprite.Position, null, color, sprite.Rotation, size * 0.5f, sprite.Scale, SpriteEffects.None, layerDepth);
    }

    private static void Positive(float x, float y, string name)
    {
        if (!(x > 0f) || !(y > 0f) || !float.IsFinite(x) || !float.IsFinite(y))
        {
            throw new ArgumentOutOfRangeException(name, $"{name} must have finite components > 0; got ({x}, {y}).");
        }
    }
}
