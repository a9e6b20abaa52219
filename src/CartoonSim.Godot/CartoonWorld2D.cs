using Godot;

namespace CartoonSim.Godot;

/// <summary>
/// A node owning a planar <see cref="CartoonWorld"/> (<see cref="DeformationMode.Planar"/>: area-preserving squash in
/// the XY plane) for 2D games. Everything on the 2D nodes is in canvas units (pixels, Y down); the world runs in metres,
/// Y up, with canvas = (x · <see cref="PixelsPerMetre"/>, −y · <see cref="PixelsPerMetre"/>) (<see cref="PlanarCanvas"/>).
/// Steps in <c>_PhysicsProcess</c>, signals events on its <see cref="CartoonBody2D"/> descendants and poses them in
/// <c>_Process</c>. Add colliders to <see cref="World"/> in metres (convert with <see cref="PlanarCanvas.ToWorld"/>).
/// Declare <c>[GlobalClass] public partial class MyWorld : CartoonWorld2D { }</c> in the game.
/// </summary>
public partial class CartoonWorld2D : Node2D
{
    private CartoonStage? _stage;
    private Vector2 _gravity = new(0f, 980f);
    private float _pixelsPerMetre = 100f;

    /// <summary>Canvas pixels per world metre. Read when the world is created.</summary>
    [Export(PropertyHint.Range, "1,1000,0.1,or_greater")]
    public float PixelsPerMetre
    {
        get => _pixelsPerMetre;
        set
        {
            PlanarCanvas.CheckScale(value);
            _pixelsPerMetre = value;
        }
    }

    /// <summary>Gravity in canvas units (px/s², +Y is down; Godot's 2D default is 980).</summary>
    [Export]
    public Vector2 Gravity
    {
        get => _gravity;
        set
        {
            _gravity = value;
            if (_stage is not null)
            {
                _stage.World.Gravity = PlanarCanvas.ToWorld(value, _pixelsPerMetre);
            }
        }
    }

    /// <summary>World step (s); 0 uses Godot's physics tick. Read when the world is created.</summary>
    [Export(PropertyHint.Range, "0,0.1,0.0001")]
    public float StepSeconds { get; set; }

    /// <summary>Most world steps per physics tick. Read when the world is created.</summary>
    [Export(PropertyHint.Range, "1,64,1")]
    public int MaxStepsPerTick { get; set; } = 8;

    /// <summary>The stepping, event routing and posing logic (created on first use, from the exported settings).</summary>
    public CartoonStage Stage => _stage ??= new CartoonStage(
        new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar, Gravity = PlanarCanvas.ToWorld(_gravity, _pixelsPerMetre) }),
        StepSeconds > 0f ? StepSeconds : 1f / Engine.PhysicsTicksPerSecond,
        MaxStepsPerTick);

    /// <summary>The simulated planar world (metres, Y up).</summary>
    public CartoonWorld World => Stage.World;

    /// <summary>Steps the world by Godot's fixed physics tick.</summary>
    public override void _PhysicsProcess(double delta)
    {
        if (!Engine.IsEditorHint())
        {
            Stage.PhysicsTick(delta);
        }
    }

    /// <summary>Poses the body nodes at the render instant.</summary>
    public override void _Process(double delta)
    {
        if (!Engine.IsEditorHint())
        {
            Stage.Render((float)Engine.GetPhysicsInterpolationFraction());
        }
    }
}
