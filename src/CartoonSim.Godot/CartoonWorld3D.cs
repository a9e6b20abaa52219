using Godot;

namespace CartoonSim.Godot;

/// <summary>
/// A node owning a 3D <see cref="CartoonWorld"/>: steps it in <c>_PhysicsProcess</c> (fixed step, default Godot's physics
/// tick), emits each step's events as signals on its <see cref="CartoonBody3D"/> descendants and, in <c>_Process</c>,
/// sets their global transforms to the pose at the render instant. CartoonSim metres are Godot's global space. Add
/// colliders to <see cref="World"/> in code. Declare <c>[GlobalClass] public partial class MyWorld : CartoonWorld3D { }</c>
/// in the game (Godot registers script classes from the game's assembly only).
/// </summary>
public partial class CartoonWorld3D : Node3D
{
    private CartoonStage? _stage;
    private Vector3 _gravity = new(0f, -9.81f, 0f);

    /// <summary>Gravity (m/s²); setting it while running re-bases every flying body.</summary>
    [Export]
    public Vector3 Gravity
    {
        get => _gravity;
        set
        {
            _gravity = value;
            if (_stage is not null)
            {
                _stage.World.Gravity = value.ToNumerics();
            }
        }
    }

    /// <summary>World step (s); 0 uses Godot's physics tick (1 / physics_ticks_per_second). Read when the world is created.</summary>
    [Export(PropertyHint.Range, "0,0.1,0.0001")]
    public float StepSeconds { get; set; }

    /// <summary>Most world steps per physics tick (time beyond is dropped after a hitch). Read when the world is created.</summary>
    [Export(PropertyHint.Range, "1,64,1")]
    public int MaxStepsPerTick { get; set; } = 8;

    /// <summary>The stepping, event routing and posing logic (created on first use, from the exported settings).</summary>
    public CartoonStage Stage => _stage ??= new CartoonStage(
        new CartoonWorld(new WorldDef { Gravity = _gravity.ToNumerics() }),
        StepSeconds > 0f ? StepSeconds : 1f / Engine.PhysicsTicksPerSecond,
        MaxStepsPerTick);

    /// <summary>The simulated world: add colliders here, read bodies, change velocities.</summary>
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
