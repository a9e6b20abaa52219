using System.Collections.Generic;
using CartoonSim;
using CartoonSim.Godot;
using Godot;

namespace MyGame;

// Godot's own physics drives: put a CartoonRigidBall (a Node3D whose child mesh is the 0.5 m sphere) under a
// CartoonWorld3D, point Host at a RigidBody3D with a 0.5 m sphere shape and no mesh of its own.
[GlobalClass]
public partial class CartoonRigidBall : Node3D
{
    [Export] public RigidBody3D? Host { get; set; }

    private CartoonWorld3D? _world;
    private BodyId _body;
    private System.Numerics.Vector3 _velocityBefore;
    private readonly HashSet<ulong> _touching = new(), _touchingNow = new();

    public override void _Ready()
    {
        _world = GetParent<CartoonWorld3D>();
        Host!.ContactMonitor = true;                                  // Godot reports the contacts...
        Host.MaxContactsReported = 4;
        ProcessPhysicsPriority = -1;                                  // ...and this node drives before the world steps
        _body = _world.World.CreateDrivenBody(new DrivenBodyDef
        {
            Position = Host.GlobalPosition.ToNumerics(),
            Velocity = Host.LinearVelocity.ToNumerics(),
            Orientation = Host.GlobalBasis.GetRotationQuaternion().ToNumerics(),
        });
    }

    public override void _PhysicsProcess(double delta)
    {
        CartoonWorld world = _world!.World;
        PhysicsDirectBodyState3D state = PhysicsServer3D.BodyGetDirectState(Host!.GetRid());
        _touchingNow.Clear();
        for (int k = 0; k < state.GetContactCount(); k++)
        {
            var point = state.GetContactLocalPosition(k).ToNumerics();      // global, despite the name
            var normal = state.GetContactLocalNormal(k).ToNumerics();       // away from the other body
            ulong other = state.GetContactColliderId(k);
            _touchingNow.Add(other);
            if (!_touching.Contains(other))                                 // a new contact: the impact, at the speed before it
            {
                world.ReportImpact(_body, point, normal, _velocityBefore - state.GetContactColliderVelocityAtPosition(k).ToNumerics());
            }

            world.ReportContact(_body, point, normal);                      // every touching step: keeps the drawn shape out
        }

        _touching.Clear();
        _touching.UnionWith(_touchingNow);
        _velocityBefore = Host.LinearVelocity.ToNumerics();
        world.Drive(_body, Host.GlobalPosition.ToNumerics(), _velocityBefore, Host.GlobalBasis.GetRotationQuaternion().ToNumerics());
    }

    public override void _Process(double delta) => GlobalTransform = _world!.World.GetPose(_body).ToGodotTransform();
}
