using System.Numerics;
using CartoonSim;
using CartoonSim.Jitter2;
using CartoonSim.MonoGame;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;
using Jitter2.LinearMath;
using Microsoft.Xna.Framework;

namespace MyGame;

public class JitterBallsGame : Game
{
    private readonly Jitter2.World _jitter = new() { Gravity = new JVector(0f, -9.81f, 0f) };
    private readonly CartoonWorld _cartoon = new(new WorldDef { Gravity = new System.Numerics.Vector3(0f, -9.81f, 0f) });
    private readonly JitterBinding _binding;

    public JitterBallsGame()
    {
        _ = new GraphicsDeviceManager(this);
        _binding = new JitterBinding(_jitter, _cartoon);
        var cartoon = new CartoonWorldComponent(this, _cartoon);              // steps the cartoon world and draws every body
        cartoon.Stepper.BeforeStep += _ => _jitter.Step(1f / 60f);           // Jitter2 first: its PostStep drives the bodies
        Components.Add(cartoon);

        RigidBody floor = _jitter.CreateRigidBody();
        floor.AddShape(new BoxShape(20f, 1f, 20f));
        floor.Position = new JVector(0f, -0.5f, 0f);
        floor.MotionType = MotionType.Static;
        _binding.AddStaticColliders(floor);
        for (int i = 0; i < 3; i++)
        {
            RigidBody body = _jitter.CreateRigidBody();
            body.AddShape(i == 1 ? new BoxShape(0.8f) : new SphereShape(0.4f));   // boxes tumble: the drawn box follows
            body.Position = new JVector(i * 1.5f - 1.5f, 3f + i, 0f);
            body.Restitution = 0.6f;
            _binding.Bind(body, CartoonStyle.Soft);
        }
    }
}
