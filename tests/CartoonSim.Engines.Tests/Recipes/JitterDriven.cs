using System.Numerics;
using CartoonSim;
using CartoonSim.Jitter2;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;
using Jitter2.LinearMath;

namespace MyGame;

public static class JitterDriven
{
    // Jitter2 owns the motion; CartoonSim draws the squash and stretch on top of it.
    public static void Run()
    {
        var jitter = new Jitter2.World { Gravity = new JVector(0f, -9.81f, 0f) };
        var cartoon = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        using var binding = new JitterBinding(jitter, cartoon);          // drives after every Jitter2 step

        RigidBody floor = jitter.CreateRigidBody();
        floor.AddShape(new BoxShape(20f, 1f, 20f));
        floor.Position = new JVector(0f, -0.5f, 0f);
        floor.MotionType = MotionType.Static;
        binding.AddStaticColliders(floor);                               // keeps stretched shapes out of it from the first frame

        RigidBody ball = jitter.CreateRigidBody();
        ball.AddShape(new SphereShape(0.5f));
        ball.Position = new JVector(0f, 5f, 0f);
        BodyId drawn = binding.Bind(ball, CartoonStyle.Figure1);         // BeginCollide contacts become squashes

        for (int frame = 0; frame < 300; frame++)
        {
            binding.Step(1f / 60f);                                      // Jitter2 step, then the cartoon step
            Matrix4x4 render = cartoon.GetPose(drawn).Matrix;            // draw the 0.5 m sphere mesh with this
            _ = render;
        }
    }
}
