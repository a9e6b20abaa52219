using CartoonSim.Godot;
using Godot;

namespace MyGame;

// Godot's physics drives, built in: a CartoonDrivenBall (a Node3D whose child mesh is the 0.5 m sphere) under a
// CartoonWorld3D, its DrivenBy set in the inspector to a RigidBody3D with a 0.5 m sphere shape and no mesh of its own.
[GlobalClass]
public partial class CartoonDrivenBall : CartoonBody3D
{
    public override void _Ready() => Impact += (point, normal, speed) => GD.Print($"squash at {point}, {speed:F1} m/s");
}
