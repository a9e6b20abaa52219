using System.Numerics;
using CartoonSim;
using CartoonSim.Colliders;
using CartoonSim.MonoGame;
using Microsoft.Xna.Framework.Graphics;
using XnaColor = Microsoft.Xna.Framework.Color;
using XnaVector2 = Microsoft.Xna.Framework.Vector2;

namespace MyGame;

/// <summary>A planar world drawn with SpriteBatch: a ball sprite (any texture of the ball at rest) squashes on the floor.</summary>
public sealed class PlanarSprites
{
    private readonly CartoonWorld _world = new(new WorldDef { Deformation = DeformationMode.Planar });
    private readonly PlanarView _view = new(pixelsPerMetre: 100f, origin: new XnaVector2(400f, 560f)); // world (0, 0) at that pixel
    private readonly FixedStepper _stepper;
    private readonly BodyId _ball;

    public PlanarSprites()
    {
        _world.AddCollider(ColliderDef.Floor());
        _ball = _world.CreateBody(new BodyDef { Position = new Vector3(0f, 4f, 0f), Velocity = new Vector3(1.5f, 0f, 0f) });
        _stepper = new FixedStepper(_world, 1f / 120f);
    }

    public void Update(double elapsedSeconds) => _stepper.Advance(elapsedSeconds);       // from Game.Update

    public void Draw(SpriteBatch batch, Texture2D ballTexture)                            // from Game.Draw
    {
        BodyPose pose = _world.GetPose(_ball, _stepper.RenderTime());
        batch.Begin();
        _view.Draw(batch, ballTexture, pose, restSize: new Vector2(1f, 1f), XnaColor.White); // the default body is a 0.5 m sphere
        batch.End();
    }
}
