using XnaVector2 = Microsoft.Xna.Framework.Vector2;

namespace CartoonSim.MonoGame;

/// <summary>
/// Where and how to draw a body's sprite with <c>SpriteBatch.Draw</c>: screen position of the body's centre (pixels,
/// Y down), rotation (radians, clockwise on screen, as SpriteBatch turns) and scale; the sprite's origin is its centre.
/// </summary>
/// <param name="Position">Screen position of the body's centre (pixels).</param>
/// <param name="Rotation">SpriteBatch rotation (radians).</param>
/// <param name="Scale">SpriteBatch scale: the texture's size times this is the drawn size.</param>
public readonly record struct PlanarSprite(XnaVector2 Position, float Rotation, XnaVector2 Scale);
