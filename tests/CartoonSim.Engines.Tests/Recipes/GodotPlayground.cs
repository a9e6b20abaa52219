using CartoonSim.Colliders;
using CartoonSim.Godot;
using Godot;

namespace MyGame;

// In a Godot project each class below goes in its own file named after it (Godot maps a script to its file).
[GlobalClass]
public partial class Playground : CartoonWorld3D                 // a Node3D: the world, stepped in _PhysicsProcess
{
    public override void _Ready() => World.AddCollider(ColliderDef.Floor());
}

[GlobalClass]
public partial class Ball : CartoonBody3D                        // a Node3D under Playground; a child MeshInstance3D is the 0.5 m sphere
{
    public override void _Ready()
    {
        Impact += (point, normal, speed) => GD.Print($"impact at {point}, {speed:0.0} m/s");
        Rest += () => WorldNode!.World.SetVelocity(Body, new(0f, 6f, 0f));   // hop again (CartoonSim takes System.Numerics)
    }
}

[GlobalClass]
public partial class BallStyle : CartoonStyleResource { }         // New Resource > BallStyle, tune it, drop it on Ball.Style
