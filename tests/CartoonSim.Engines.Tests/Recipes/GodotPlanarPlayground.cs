using CartoonSim.Colliders;
using CartoonSim.Godot;
using Godot;

namespace MyGame;

[GlobalClass]
public partial class PlanarPlayground : CartoonWorld2D            // a Node2D; PixelsPerMetre = 100, Gravity = (0, 980) px/s²
{
    public override void _Ready()
    {
        float floorY = GetViewportRect().Size.Y;                  // the bottom of the screen, in canvas pixels
        World.AddCollider(ColliderDef.Floor(PlanarCanvas.ToWorld(new Vector2(0f, floorY), PixelsPerMetre).Y));
    }
}

[GlobalClass]
public partial class Puck : CartoonBody2D { }                     // a Node2D under PlanarPlayground; a child Sprite2D drawn at Radius squashes with it
