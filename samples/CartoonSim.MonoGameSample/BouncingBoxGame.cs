using System.Collections.Generic;
using CartoonSim;
using CartoonSim.Colliders;
using CartoonSim.MonoGame;
using CartoonSim.Shapes;
using Microsoft.Xna.Framework;
using Microsoft.Xna.Framework.Graphics;
using NVector3 = System.Numerics.Vector3;

namespace CartoonSim.MonoGameSample;

/// <summary>Five bodies (sphere, box, cylinder, prism, hull) bouncing in a box, drawn by a CartoonWorldComponent.</summary>
public class BouncingBoxGame : Game
{
    private readonly Dictionary<BodyId, Color> _colors = new();
    private RestShapeBuffers? _floor;
    private BasicEffect? _floorEffect;

    public BouncingBoxGame()
    {
        _ = new GraphicsDeviceManager(this) { PreferredBackBufferWidth = 640, PreferredBackBufferHeight = 360 };
    }

    public CartoonWorldComponent Cartoon { get; private set; } = null!;

    public IReadOnlyDictionary<BodyId, Color> Colors => _colors;

    protected override void Initialize()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());                                           // the box: a floor and four walls
        world.AddCollider(ColliderDef.HalfSpace(NVector3.UnitX, new NVector3(-5f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-NVector3.UnitX, new NVector3(5f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(NVector3.UnitZ, new NVector3(0f, 0f, -2f)));
        world.AddCollider(ColliderDef.HalfSpace(-NVector3.UnitZ, new NVector3(0f, 0f, 2f)));
        Add(world, ShapeDef.Sphere(0.5f), -3.6f, 3.0f, Color.Red);                         // one lane each along X
        Add(world, ShapeDef.Box(new NVector3(0.5f, 0.35f, 0.35f)), -1.8f, 4.0f, Color.Lime);
        Add(world, ShapeDef.Cylinder(0.35f, 0.5f), 0f, 3.5f, Color.Blue);
        Add(world, ShapeDef.Cylinder(0.4f, 0.45f, sides: 6), 1.8f, 4.5f, Color.Yellow);
        Add(world, ShapeDef.ConvexHull([new(0.6f, 0f, 0f), new(-0.6f, 0f, 0f), new(0f, 0.45f, 0f), new(0f, -0.45f, 0f), new(0f, 0f, 0.45f), new(0f, 0f, -0.45f)]), 3.6f, 2.5f, Color.Magenta);

        Cartoon = new CartoonWorldComponent(this, world, stepSeconds: 1f / 120f)
        {
            View = Matrix.CreateLookAt(new Vector3(0f, 2.5f, 12f), new Vector3(0f, 2f, 0f), Vector3.Up),
            ColorOf = body => _colors[body],
        };
        Components.Add(Cartoon);                                                          // steps in Update, draws in Draw
        base.Initialize();
    }

    protected override void LoadContent()
    {
        _floor = new RestShapeBuffers(GraphicsDevice, RestShapeMesh.Build(ShapeDef.Box(new NVector3(5f, 0.05f, 2f))));
        _floorEffect = new BasicEffect(GraphicsDevice) { DiffuseColor = new Vector3(0.35f), World = Matrix.CreateTranslation(0f, -0.05f, 0f) };
        _floorEffect.EnableDefaultLighting();
        base.LoadContent();
    }

    protected override void Draw(GameTime gameTime)
    {
        GraphicsDevice.Clear(Color.White);
        _floorEffect!.View = Cartoon.View;
        _floorEffect.Projection = Matrix.CreatePerspectiveFieldOfView(MathHelper.PiOver4, GraphicsDevice.Viewport.AspectRatio, 0.1f, 200f);
        _floor!.Draw(GraphicsDevice, _floorEffect);
        base.Draw(gameTime);                                                              // the component draws the bodies
    }

    protected override void UnloadContent()
    {
        _floor?.Dispose();
        _floorEffect?.Dispose();
        base.UnloadContent();
    }

    private void Add(CartoonWorld world, ShapeDef shape, float x, float height, Color color)
    {
        BodyId body = world.CreateBody(new BodyDef { Shape = shape, Position = new NVector3(x, height, 0f), Velocity = new NVector3(0f, 0f, 1.5f) });
        _colors.Add(body, color);
    }
}
