using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Demo.Drawing;
using CartoonSim.Rendering;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Headless;

/// <summary>How a picture's camera is chosen.</summary>
public enum CameraMode
{
    /// <summary>Side-on orthographic when the motion is (nearly) in the XY plane, else a perspective three-quarter view.</summary>
    Auto,

    /// <summary>Orthographic, looking along -Z.</summary>
    Side,

    /// <summary>Perspective three-quarter view from above.</summary>
    Perspective,
}

/// <summary>What <see cref="PictureRenderer.RenderStrobe"/> drew.</summary>
public sealed record StrobeResult(Image Image, int Ghosts, IReadOnlyList<double> Times, Camera Camera);

/// <summary>
/// Renders scenes into pictures on a <see cref="GlHost"/> (usually headless): single frames, frame sequences and
/// strobe (time-lapse) composites with <see cref="Strobe"/>.
/// </summary>
public sealed class PictureRenderer : IDisposable
{
    /// <summary>Gap (m) between scenes drawn side by side.</summary>
    public const float SceneGap = 1.5f;

    private readonly GlHost _host;

    /// <summary>Creates the renderer's GL objects on <paramref name="host"/>'s context (current on this thread).</summary>
    public PictureRenderer(GlHost host)
    {
        ArgumentNullException.ThrowIfNull(host);
        _host = host;
        Toon = new ToonRenderer(host.GL);
        Meshes = new MeshCache(Toon);
    }

    /// <summary>The toon renderer.</summary>
    public ToonRenderer Toon { get; }

    /// <summary>Meshes of the bodies and colliders drawn so far.</summary>
    public MeshCache Meshes { get; }

    /// <summary>Draw floors and walls (false: bodies and solid colliders only, e.g. to count ghosts).</summary>
    public bool DrawHalfSpaces { get; set; } = true;

    /// <summary>The camera used for a box of the world.</summary>
    public static Camera CameraFor(Bounds3 frame, float aspect, CameraMode mode) =>
        mode == CameraMode.Side || (mode == CameraMode.Auto && Framing.IsFlat(frame))
            ? Framing.SideOrtho(frame, aspect)
            : Framing.Perspective(frame, aspect, yaw: 0.55f, pitch: 0.5f);

    /// <summary>X shifts that put boxes side by side, left to right, <paramref name="gap"/> apart (the first stays put).</summary>
    public static Vector3[] SideBySide(IReadOnlyList<Bounds3> bounds, float gap)
    {
        ArgumentNullException.ThrowIfNull(bounds);
        var shifts = new Vector3[bounds.Count];
        float right = float.NaN;
        for (int i = 0; i < bounds.Count; i++)
        {
            Bounds3 b = bounds[i].IsEmpty ? new Bounds3(Vector3.Zero, Vector3.Zero) : bounds[i];
            shifts[i] = i == 0 ? Vector3.Zero : new Vector3(right + gap - b.Min.X, 0, 0);
            right = b.Max.X + shifts[i].X;
        }

        return shifts;
    }

    /// <summary>Body bounds of a scene over <paramref name="frames"/> steps of 1/<paramref name="fps"/> s (a throw-away run).</summary>
    public Bounds3 MotionBounds(SceneDef scene, int frames, int fps)
    {
        ArgumentNullException.ThrowIfNull(scene);
        var view = new SceneView(Meshes, scene.CreateWorld());
        Bounds3 b = view.BodyBounds();
        for (int f = 0; f < frames; f++)
        {
            view.World.Step(1f / fps);
            b = b.Union(view.BodyBounds());
        }

        return b;
    }

    /// <summary>
    /// Creates views of <paramref name="scenes"/> side by side, lays out their floors and walls for the motion of
    /// the next <paramref name="frames"/> frames, and returns the box to frame.
    /// </summary>
    public (List<SceneView> Views, Bounds3 Frame) Prepare(IReadOnlyList<SceneDef> scenes, int frames, int fps)
    {
        ArgumentNullException.ThrowIfNull(scenes);
        var motion = new List<Bounds3>();
        foreach (SceneDef s in scenes)
        {
            motion.Add(MotionBounds(s, frames, fps));
        }

        Vector3[] shifts = SideBySide(motion, SceneGap);
        var views = new List<SceneView>();
        Bounds3 frame = Bounds3.Empty;
        for (int i = 0; i < scenes.Count; i++)
        {
            var view = new SceneView(Meshes, scenes[i].CreateWorld(), shifts[i]) { DrawHalfSpaces = DrawHalfSpaces };
            frame = frame.Union(view.LayoutHalfSpaces(motion[i].Translate(shifts[i]), Margin(motion[i])));
            views.Add(view);
        }

        return (views, frame);
    }

    /// <summary>Draws the views' current state with <paramref name="camera"/> into a picture.</summary>
    public Image RenderFrame(IReadOnlyList<SceneView> views, Camera camera, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(views);
        Begin(camera, width, height);
        foreach (SceneView v in views)
        {
            v.DrawColliders(Toon, camera);
            v.DrawBodies(Toon);
        }

        return End();
    }

    /// <summary>
    /// Steps every scene for <paramref name="frames"/> frames and hands each picture to <paramref name="sink"/>
    /// (frame 0 is the initial state). The camera is fixed, framing the whole motion.
    /// </summary>
    public void RenderFrames(IReadOnlyList<SceneDef> scenes, int frames, int fps, int width, int height, CameraMode mode, Action<int, Image> sink)
    {
        ArgumentNullException.ThrowIfNull(sink);
        (List<SceneView> views, Bounds3 frame) = Prepare(scenes, frames, fps);
        Camera camera = CameraFor(frame, width / (float)height, mode);
        for (int f = 0; f < frames; f++)
        {
            if (f > 0)
            {
                foreach (SceneView v in views)
                {
                    v.World.Step(1f / fps);
                }
            }

            sink(f, RenderFrame(views, camera, width, height));
        }
    }

    /// <summary>
    /// A time-lapse picture: each scene is simulated from 0 to <see cref="StrobeOptions.To"/>, sampled as
    /// <paramref name="options"/> says, and its ghosts composited (older ones lighter). Several scenes stand side by side.
    /// </summary>
    public StrobeResult RenderStrobe(IReadOnlyList<SceneDef> scenes, StrobeOptions options, int width, int height, CameraMode mode = CameraMode.Auto)
    {
        ArgumentNullException.ThrowIfNull(scenes);
        ArgumentNullException.ThrowIfNull(options);
        options.Validate();
        var views = new List<SceneView>();
        var samples = new List<List<Sample>>();
        var bounds = new List<Bounds3>();
        foreach (SceneDef scene in scenes)
        {
            var view = new SceneView(Meshes, scene.CreateWorld()) { DrawHalfSpaces = DrawHalfSpaces };
            List<Sample> list = TakeSamples(view, options);
            Bounds3 b = Bounds3.Empty;
            foreach (Sample s in list)
            {
                b = b.Union(s.Bounds);
            }

            views.Add(view);
            samples.Add(list);
            bounds.Add(b);
        }

        Vector3[] shifts = SideBySide(bounds, SceneGap);
        Bounds3 frame = Bounds3.Empty;
        var strobes = new List<Strobe>();
        var times = new List<double>();
        for (int i = 0; i < views.Count; i++)
        {
            views[i].Offset = shifts[i];
            frame = frame.Union(views[i].LayoutHalfSpaces(bounds[i].Translate(shifts[i]), Margin(bounds[i])));
            var strobe = new Strobe(Math.Max(1, samples[i].Count))
            {
                Fade = StrobeFade.Lighten,
                FadeColour = Palette.Background,
                OldestOpacity = options.OldestOpacity,
            };
            Matrix4x4 shift = Matrix4x4.CreateTranslation(shifts[i]);
            foreach (Sample s in samples[i])
            {
                var poses = new StrobePose[s.Poses.Length];
                for (int k = 0; k < poses.Length; k++)
                {
                    poses[k] = s.Poses[k] with { World = s.Poses[k].World * shift };
                }

                strobe.Record(poses);
                times.Add(s.Time);
            }

            strobes.Add(strobe);
        }

        Camera camera = CameraFor(frame, width / (float)height, mode);
        Begin(camera, width, height);
        foreach (SceneView v in views)
        {
            v.DrawColliders(Toon, camera);
        }

        foreach (Strobe s in strobes)
        {
            s.Draw(Toon);
        }

        int ghosts = 0;
        foreach (List<Sample> list in samples)
        {
            ghosts += list.Count;
        }

        return new StrobeResult(End(), ghosts, times, camera);
    }

    /// <inheritdoc />
    public void Dispose()
    {
        Meshes.Dispose();
        Toon.Dispose();
    }

    private static float Margin(Bounds3 content) => MathF.Max(0.6f, 0.08f * MathF.Max(content.Size.X, content.Size.Y));

    private static List<Sample> TakeSamples(SceneView view, StrobeOptions o)
    {
        CartoonWorld world = view.World;
        float dt = 1f / o.Fps;
        long frames = (long)Math.Ceiling((o.To * o.Fps) - 1e-6);
        var list = new List<Sample>();
        var eventTimes = new List<double>();
        double last = double.NegativeInfinity;

        void Take(double? time)
        {
            double t = time ?? world.Time;
            if (t < o.From - 1e-9 || t > o.To + 1e-9 || t - last < 0.45 * dt)
            {
                return;
            }

            var spread = new Vector3(list.Count * o.Spread, 0, 0);
            list.Add(new Sample(t, view.Snapshot(time, spread), view.BodyBounds(time, spread)));
            last = t;
        }

        Take(null);
        for (long f = 1; f <= frames; f++)
        {
            world.Step(dt);
            if (o.AtEvents)
            {
                eventTimes.Clear();
                foreach (ref readonly CartoonEvent e in world.Events)
                {
                    if (e.Kind is CartoonEventKind.Impact or CartoonEventKind.MaxSquash or CartoonEventKind.TakeOff)
                    {
                        eventTimes.Add(e.Time);
                    }
                }

                eventTimes.Sort();
                foreach (double t in eventTimes)
                {
                    Take(t);
                }
            }

            bool colliding = false;
            foreach (BodyId b in view.Bodies)
            {
                colliding |= world.GetMode(b) == BodyMode.Collision;
            }

            int k = colliding && o.CollisionEveryFrames > 0 ? o.CollisionEveryFrames : o.EveryFrames;
            if (k > 0 && f % k == 0)
            {
                Take(null);
            }
        }

        return list;
    }

    private void Begin(Camera camera, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(camera);
        if (_host.Target.Width != width || _host.Target.Height != height)
        {
            _host.Target.Resize(width, height);
        }

        _host.BeginFrame();
        Toon.BeginFrame(camera, Palette.Background);
    }

    private Image End()
    {
        Toon.EndFrame();
        return _host.Capture();
    }

    private readonly record struct Sample(double Time, StrobePose[] Poses, Bounds3 Bounds);
}
