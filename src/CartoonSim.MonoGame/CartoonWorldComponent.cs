using System;
using System.Collections.Generic;
using CartoonSim.Shapes;
using Microsoft.Xna.Framework;
using Microsoft.Xna.Framework.Graphics;

namespace CartoonSim.MonoGame;

/// <summary>
/// A drop-in <see cref="DrawableGameComponent"/> for a <see cref="CartoonWorld"/>: steps it at a fixed rate in
/// <c>Update</c> and, in <c>Draw</c>, draws every body of the world at the render instant with a mesh built from its
/// rest shape (<see cref="RestShapeMesh"/>), a <see cref="BasicEffect"/> with default lighting and the body's colour
/// (<see cref="ColorOf"/>). Add it to <c>Game.Components</c>; set <see cref="View"/> and <see cref="Projection"/>.
/// Set <c>Visible = false</c> to draw the bodies yourself from <see cref="Bodies"/> or <see cref="RenderTime"/>.
/// Driven mode: bodies added with <see cref="CartoonBodies.AddDriven"/> take the game's own physics (position,
/// velocity, orientation, contacts) before every step, and are drawn with the cartoon pose on top.
/// </summary>
public class CartoonWorldComponent : DrawableGameComponent
{
    private readonly Dictionary<ShapeDef, RestShapeBuffers> _meshes = new();
    private BasicEffect? _effect;

    /// <summary>Creates the component for <paramref name="world"/>, stepping every <paramref name="stepSeconds"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The step or the step cap is out of range (see <see cref="FixedStepper"/>).</exception>
    public CartoonWorldComponent(Game game, CartoonWorld world, float stepSeconds = 1f / 60f, int maxStepsPerUpdate = 8)
        : base(game)
    {
        Stepper = new FixedStepper(world, stepSeconds, maxStepsPerUpdate);
        Bodies = new CartoonBodies(world);
        Stepper.BeforeStep += DriveHosts; // driven bodies take their host's motion and contacts before every step
    }

    /// <summary>The world being stepped and drawn.</summary>
    public CartoonWorld World => Stepper.World;

    /// <summary>The fixed-step accumulator (its <see cref="FixedStepper.Stepped"/> callback sees every step's events).</summary>
    public FixedStepper Stepper { get; }

    /// <summary>Bodies whose XNA world matrices are interpolated after each update, for drawing them yourself.</summary>
    public CartoonBodies Bodies { get; }

    /// <summary>Camera view matrix (default: from (0, 3, 10) towards (0, 1, 0)).</summary>
    public Matrix View { get; set; } = Matrix.CreateLookAt(new Vector3(0f, 3f, 10f), new Vector3(0f, 1f, 0f), Vector3.Up);

    /// <summary>Camera projection; when left at its default (zero) value, a 45° perspective at the viewport's aspect ratio, 0.1 to 200 m.</summary>
    public Matrix Projection { get; set; }

    /// <summary>Each body's diffuse colour (default: orange-red for every body).</summary>
    public Func<BodyId, Color> ColorOf { get; set; } = static _ => Color.OrangeRed;

    /// <summary>Tessellation of spheres and round cylinders (segments around), in [3, 128]; read when a shape's mesh is first built.</summary>
    public int Segments { get; set; } = 32;

    /// <summary>The effect the bodies are drawn with (null before <c>LoadContent</c>); change its lights or fog freely.</summary>
    public BasicEffect? Effect => _effect;

    /// <summary>The world time the last <c>Draw</c> rendered (every body at <c>World.GetPose(body, RenderTime)</c>).</summary>
    public double RenderTime { get; private set; }

    /// <summary>Steps the world by the frame's elapsed game time and interpolates <see cref="Bodies"/>.</summary>
    public override void Update(GameTime gameTime)
    {
        ArgumentNullException.ThrowIfNull(gameTime);
        Stepper.Advance(gameTime.ElapsedGameTime.TotalSeconds);
        Bodies.Interpolate(Stepper.Alpha);
        base.Update(gameTime);
    }

    /// <summary>Draws every body of the world at <c>Stepper.RenderTime()</c>.</summary>
    public override void Draw(GameTime gameTime)
    {
        BasicEffect effect = _effect ??= CreateEffect();
        GraphicsDevice device = GraphicsDevice;
        device.BlendState = BlendState.Opaque;
        device.DepthStencilState = DepthStencilState.Default;
        device.RasterizerState = RasterizerState.CullCounterClockwise;
        effect.View = View;
        effect.Projection = Projection == default
            ? Matrix.CreatePerspectiveFieldOfView(MathHelper.PiOver4, device.Viewport.AspectRatio, 0.1f, 200f)
            : Projection;
        double time = Stepper.RenderTime();
        RenderTime = time;
        foreach (BodyId body in World.Bodies)
        {
            effect.World = World.GetPose(body, time).ToXnaMatrix();
            effect.DiffuseColor = ColorOf(body).ToVector3();
            MeshOf(World.GetShape(body)).Draw(device, effect);
        }

        base.Draw(gameTime);
    }

    /// <summary>The GPU mesh for <paramref name="shape"/>, built on first use and kept until the component is disposed.</summary>
    public RestShapeBuffers MeshOf(in ShapeDef shape)
    {
        if (!_meshes.TryGetValue(shape, out RestShapeBuffers? mesh))
        {
            mesh = new RestShapeBuffers(GraphicsDevice, RestShapeMesh.Build(shape, Segments));
            _meshes.Add(shape, mesh);
        }

        return mesh;
    }

    /// <summary>Creates the effect.</summary>
    protected override void LoadContent()
    {
        _effect ??= CreateEffect();
        base.LoadContent();
    }

    /// <summary>Releases the meshes and the effect.</summary>
    protected override void UnloadContent()
    {
        ReleaseGpu();
        base.UnloadContent();
    }

    /// <summary>Releases the meshes and the effect.</summary>
    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            ReleaseGpu();
        }

        base.Dispose(disposing);
    }

    private void DriveHosts(CartoonWorld world) => Bodies.DriveHosts();

    private BasicEffect CreateEffect()
    {
        var effect = new BasicEffect(GraphicsDevice);
        effect.EnableDefaultLighting();
        effect.PreferPerPixelLighting = true;
        return effect;
    }

    private void ReleaseGpu()
    {
        foreach (RestShapeBuffers mesh in _meshes.Values)
        {
            mesh.Dispose();
        }

        _meshes.Clear();
        _effect?.Dispose();
        _effect = null;
    }
}
