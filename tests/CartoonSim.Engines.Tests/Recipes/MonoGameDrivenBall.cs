using CartoonSim;
using CartoonSim.MonoGame;
using Microsoft.Xna.Framework;
using Quaternion = System.Numerics.Quaternion;
using Vector3 = System.Numerics.Vector3;

namespace MyGame;

// The game's own physics (here a ball bouncing on y = 0, written by hand) drives a cartoon body the component draws.
public class DrivenBallGame : Game
{
    private Vector3 _position = new(0f, 3f, 0f), _velocity = new(1f, 0f, 0f);
    private bool _onFloor;

    public DrivenBallGame()
    {
        _ = new GraphicsDeviceManager(this);
        var world = new CartoonWorld(new WorldDef());
        var cartoon = new CartoonWorldComponent(this, world);                 // steps the cartoon world and draws it
        Components.Add(cartoon);
        BodyId ball = world.CreateDrivenBody(new DrivenBodyDef { Position = _position, Velocity = _velocity });
        cartoon.Bodies.AddDriven(ball, FeedBall);                             // fed before every cartoon step
    }

    protected override void Update(GameTime gameTime)
    {
        float dt = (float)gameTime.ElapsedGameTime.TotalSeconds;              // the game's physics step
        _velocity.Y -= 9.81f * dt;
        _position += _velocity * dt;
        _onFloor = _position.Y < 0.5f;
        if (_onFloor && _velocity.Y < 0f)
        {
            _position.Y = 0.5f;
            _velocity.Y *= -0.8f;
        }

        base.Update(gameTime);                                                // then the component steps the cartoon world
    }

    // The host body's contacts (a new one is an impact: the squash), then its motion.
    private void FeedBall(HostContacts host)
    {
        if (_onFloor)
        {
            host.Touch(1, new Vector3(_position.X, 0f, _position.Z), Vector3.UnitY, Vector3.Zero);
        }

        host.Drive(_position, _velocity, Quaternion.Identity);
    }
}
