using System;
using System.Collections.Generic;
using System.IO;
using CartoonSim.Colliders;
using CartoonSim.MonoGame;
using CartoonSim.MonoGameSample;
using Microsoft.Xna.Framework;
using Microsoft.Xna.Framework.Graphics;
using NUnit.Framework;
using NQuaternion = System.Numerics.Quaternion;
using NVector2 = System.Numerics.Vector2;
using NVector3 = System.Numerics.Vector3;

namespace CartoonSim.Engines.Tests;

/// <summary>
/// Real MonoGame DesktopGL games rendered headless (SDL offscreen driver, Mesa llvmpipe through EGL; see
/// <see cref="Headless"/>), the back buffer read before present, and the pixels compared with where the world says
/// each body is. Each test creates, runs and disposes its game on its own thread.
/// </summary>
[NonParallelizable]
public class MonoGameRenderTests
{
    private static string OutputDir
    {
        get
        {
            string dir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "monogame-test-output");
            Directory.CreateDirectory(dir);
            return dir;
        }
    }

    [Test]
    public void CartoonWorldComponent_DrawsEveryBodyWhereTheWorldSaysItIs_InTheBouncingBoxSample()
    {
        Headless.UseOffscreenVideo();
        using var game = new BouncingBoxGame();
        var grab = new BackBufferGrab(game);
        game.Components.Add(grab);
        game.RunOneFrame(); // Initialize and LoadContent: the component's effect exists from here
        game.Cartoon.Effect!.LightingEnabled = false; // flat colours: a body's pixels are exactly its colour

        const int frames = 40;
        for (int f = 0; f < frames; f++)
        {
            grab.Armed = f == frames - 1;
            game.RunOneFrame();
        }

        Assert.That(grab.Pixels, Has.Length.EqualTo(640 * 360), "the last frame was not captured");
        Save(game, grab, "bouncing-box-unlit");
        CartoonWorld world = game.Cartoon.World;
        Assert.That(world.StepCount, Is.GreaterThanOrEqualTo(frames * 2), "the component did not step the world in Update (2 steps of 1/120 s per 1/60 s update)");
        Assert.That(world.Time, Is.EqualTo(world.StepCount / 120.0).Within(1e-6));

        BasicEffect effect = game.Cartoon.Effect;
        Viewport viewport = game.GraphicsDevice.Viewport;
        int checkedBodies = 0;
        foreach (BodyId body in world.Bodies)
        {
            BodyPose pose = world.GetPose(body, game.Cartoon.RenderTime);
            Color color = game.Colors[body];
            Matrix model = pose.ToXnaMatrix();

            (float minX, float minY, float maxX, float maxY) = (float.MaxValue, float.MaxValue, float.MinValue, float.MinValue);
            foreach (VertexPositionNormalTexture v in RestShapeMesh.Build(world.GetShape(body), game.Cartoon.Segments).Vertices)
            {
                Vector3 s = viewport.Project(v.Position, effect.Projection, effect.View, model);
                (minX, minY, maxX, maxY) = (MathF.Min(minX, s.X), MathF.Min(minY, s.Y), MathF.Max(maxX, s.X), MathF.Max(maxY, s.Y));
            }

            (int x0, int y0, int x1, int y1) = Extent(grab, color, (int)minX - 12, (int)minY - 12, (int)maxX + 12, (int)maxY + 12);
            string what = $"{world.GetShape(body).Kind} ({color}) at {pose.Center}, stretch {pose.Stretch}";
            // A pixel is covered when its centre is inside a triangle: an edge lands up to half a pixel either side of
            // the projected extent, and the rasterizer's fill rule and the float projection add up to another half
            // (a CI run once saw 1.03 px on a hull's right edge).
            const float EdgeTolerance = 1.5f;
            Assert.That(x0, Is.EqualTo(minX).Within(EdgeTolerance), what + ": left edge");
            Assert.That(x1 + 1, Is.EqualTo(maxX).Within(EdgeTolerance), what + ": right edge");
            Assert.That(y0, Is.EqualTo(minY).Within(EdgeTolerance), what + ": top edge");
            Assert.That(y1 + 1, Is.EqualTo(maxY).Within(EdgeTolerance), what + ": bottom edge");

            Vector3 centre = viewport.Project(pose.Center.ToXna(), effect.Projection, effect.View, Matrix.Identity);
            Assert.That(grab.Pixels[((int)centre.Y * grab.Width) + (int)centre.X], Is.EqualTo(color), what + ": centre pixel");
            checkedBodies++;
        }

        Assert.That(checkedBodies, Is.EqualTo(5));
    }

    [Test]
    public void PlanarView_DrawsSpritesWithThePosesRotationAndStretch_ThroughARealSpriteBatch()
    {
        Headless.UseOffscreenVideo();
        using var game = new PlanarSpriteGame();
        var grab = new BackBufferGrab(game);
        game.Components.Add(grab);
        game.RunOneFrame();
        grab.Armed = true;
        game.RunOneFrame();
        Assert.That(grab.Pixels, Has.Length.EqualTo(PlanarSpriteGame.Width * PlanarSpriteGame.Height));
        Save(game, grab, "planar-sprites");

        int inside = 0, wrong = 0;
        for (int y = 0; y < grab.Height; y++)
        {
            for (int x = 0; x < grab.Width; x++)
            {
                Color expected = game.Expected(new Vector2(x + 0.5f, y + 0.5f), out bool nearEdge);
                if (nearEdge)
                {
                    continue;
                }

                inside += expected == Color.Black ? 0 : 1;
                wrong += grab.Pixels[(y * grab.Width) + x] == expected ? 0 : 1;
            }
        }

        Assert.That(inside, Is.GreaterThan(3000), "the sprites cover too little to test");
        Assert.That(wrong, Is.Zero, $"{wrong} pixels (more than 1 px from any edge) differ from the poses' prediction");
    }

    private static (int X0, int Y0, int X1, int Y1) Extent(BackBufferGrab grab, Color color, int left, int top, int right, int bottom)
    {
        (int x0, int y0, int x1, int y1) = (int.MaxValue, int.MaxValue, int.MinValue, int.MinValue);
        for (int y = Math.Max(0, top); y <= Math.Min(grab.Height - 1, bottom); y++)
        {
            for (int x = Math.Max(0, left); x <= Math.Min(grab.Width - 1, right); x++)
            {
                if (grab.Pixels[(y * grab.Width) + x] == color)
                {
                    (x0, y0, x1, y1) = (Math.Min(x0, x), Math.Min(y0, y), Math.Max(x1, x), Math.Max(y1, y));
                }
            }
        }

        Assert.That(x1, Is.GreaterThanOrEqualTo(x0), $"no pixel of {color} near where the body should be");
        return (x0, y0, x1, y1);
    }

    private static void Save(Game game, BackBufferGrab grab, string name)
    {
        string path = Path.Combine(OutputDir, name + ".png");
        using var texture = new Texture2D(game.GraphicsDevice, grab.Width, grab.Height);
        texture.SetData(grab.Pixels);
        using FileStream file = File.Create(path);
        texture.SaveAsPng(file, grab.Width, grab.Height);
        TestContext.Out.WriteLine("picture: " + path);
    }

    /// <summary>
    /// A planar world drawn with <see cref="PlanarView"/>: a 1×2 texture (top texel white, bottom red) stretched over
    /// each box body's rest size with point sampling, so the picture shows which way the body's local +Y points.
    /// </summary>
    private sealed class PlanarSpriteGame : Game
    {
        public const int Width = 320, Height = 240;
        private static readonly NVector2 RestSize = new(1.2f, 0.6f);
        private readonly List<BodyPose> _poses = new();
        private readonly PlanarView _view = new(80f, new Vector2(160f, 200f));
        private SpriteBatch? _batch;
        private Texture2D? _texture;

        public PlanarSpriteGame()
        {
            _ = new GraphicsDeviceManager(this) { PreferredBackBufferWidth = Width, PreferredBackBufferHeight = Height };
            var world = new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar });
            world.AddCollider(ColliderDef.Floor());
            var shape = Shapes.ShapeDef.Box(new NVector3(RestSize.X / 2f, RestSize.Y / 2f, 0.3f));
            BodyId flying = world.CreateBody(new BodyDef { Shape = shape, Position = new NVector3(-1.4f, 1.2f, 0f), Velocity = new NVector3(6f, 8f, 0f) });
            BodyId turned = world.CreateBody(new BodyDef
            {
                Shape = shape,
                Position = new NVector3(1.6f, 1.1f, 0f),
                Velocity = new NVector3(-5f, 7f, 0f),
                Orientation = NQuaternion.CreateFromAxisAngle(NVector3.UnitZ, MathF.PI), // turned over: local +Y points down the world
            });
            for (int k = 0; k < 6; k++)
            {
                world.Step(1f / 60f);
            }

            _poses.Add(world.GetPose(flying));
            _poses.Add(world.GetPose(turned));
            Assert.That(_poses.TrueForAll(p => p.Stretch > 1.2f), "the sprites should be visibly stretched");
        }

        /// <summary>The colour the poses predict at a screen point; <paramref name="nearEdge"/> when within 1 px of a sprite edge or the colour split.</summary>
        public Color Expected(Vector2 screen, out bool nearEdge)
        {
            nearEdge = false;
            for (int i = _poses.Count - 1; i >= 0; i--) // the last drawn is on top
            {
                BodyPose pose = _poses[i];
                System.Numerics.Matrix4x4.Invert(pose.Matrix, out System.Numerics.Matrix4x4 inverse);
                NVector3 local = NVector3.Transform(_view.ToWorld(screen), inverse);
                float pixelsPerLocalUnit = _view.PixelsPerMetre / MathF.Max(pose.Stretch, 1f / pose.Stretch);
                float margin = 1f / pixelsPerLocalUnit; // 1 px, in the body's rest units (a lower bound over directions)
                float dx = (RestSize.X / 2f) - MathF.Abs(local.X), dy = (RestSize.Y / 2f) - MathF.Abs(local.Y);
                if (MathF.Abs(dx) < margin || (dx > 0f && (MathF.Abs(dy) < margin || MathF.Abs(local.Y) < margin)))
                {
                    nearEdge = true;
                    return Color.Black;
                }

                if (dx > 0f && dy > 0f)
                {
                    return local.Y > 0f ? Color.White : Color.Red;
                }
            }

            return Color.Black;
        }

        protected override void LoadContent()
        {
            _batch = new SpriteBatch(GraphicsDevice);
            _texture = new Texture2D(GraphicsDevice, 1, 2);
            _texture.SetData([Color.White, Color.Red]);
            base.LoadContent();
        }

        protected override void Draw(GameTime gameTime)
        {
            GraphicsDevice.Clear(Color.Black);
            _batch!.Begin(samplerState: SamplerState.PointClamp);
            foreach (BodyPose pose in _poses)
            {
                _view.Draw(_batch, _texture!, pose, RestSize, Color.White);
            }

            _batch.End();
            base.Draw(gameTime);
        }

        protected override void UnloadContent()
        {
            _batch?.Dispose();
            _texture?.Dispose();
            base.UnloadContent();
        }
    }
}
