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

    /// <summary>Orthographic, looking straight down (-Y) with +X to the right: a table seen from above.</summary>
    Top,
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
    public const float SceneGap = 3f;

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
    public static Camera CameraFor(Bounds3 frame, Bounds3 motion, float aspect, CameraMode mode) =>
        mode == CameraMode.Top ? Framing.TopOrtho(frame, aspect)
        : mode == CameraMode.Side || (mode == CameraMode.Auto && Framing.IsFlat(motion))
            ? Framing.SideOrtho(frame, aspect)
            : Framing.Perspective(frame, aspect, yaw: 0.55f, pitch: 0.5f);

    /// <summary>
    /// Shifts that put boxes side by side, left to right (or, <paramref name="stacked"/>, top to bottom),
    /// <paramref name="gap"/> apart; the first stays put.
    /// </summary>
    public static Vector3[] SideBySide(IReadOnlyList<Bounds3> bounds, float gap, bool stacked = false)
    {
        ArgumentNullException.ThrowIfNull(bounds);
        var shifts = new Vector3[bounds.Count];
        float edge = float.NaN;
        for (int i = 0; i < bounds.Count; i++)
        {
            Bounds3 b = bounds[i].IsEmpty ? new Bounds3(Vector3.Zero, Vector3.Zero) : bounds[i];
            if (stacked)
            {
                shifts[i] = i == 0 ? Vector3.Zero : new Vector3(bounds[0].Min.X - b.Min.X, edge - gap - b.Max.Y, 0);
                edge = b.Min.Y + shifts[i].Y;
            }
            else
            {
                shifts[i] = i == 0 ? Vector3.Zero : new Vector3(edge + gap - b.Min.X, 0, 0);
                edge = b.Max.X + shifts[i].X;
            }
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
            view.Instance.Step(1f / fps);
            b = b.Union(view.BodyBounds());
        }

        return b;
    }

    /// <summary>
    /// Creates views of <paramref name="scenes"/> side by side, lays out their floors and walls for the motion of
    /// the next <paramref name="frames"/> frames, and returns the box to frame.
    /// </summary>
    public (List<SceneView> Views, Bounds3 Frame, Bounds3 Motion) Prepare(IReadOnlyList<SceneDef> scenes, int frames, int fps)
    {
        ArgumentNullException.ThrowIfNull(scenes);
        var motion = new List<Bounds3>();
        foreach (SceneDef s in scenes)
        {
            motion.Add(MotionBounds(s, frames, fps));
        }

        Vector3[] shifts = SideBySide(motion, SceneGap);
        var views = new List<SceneView>();
        Bounds3 frame = Bounds3.Empty, all = Bounds3.Empty;
        for (int i = 0; i < scenes.Count; i++)
        {
            var view = new SceneView(Meshes, scenes[i].CreateWorld(), shifts[i]) { DrawHalfSpaces = DrawHalfSpaces };
            frame = frame.Union(view.LayoutHalfSpaces(motion[i].Translate(shifts[i]), Margin(motion[i])));
            all = all.Union(motion[i].Translate(shifts[i]));
            views.Add(view);
        }

        return (views, frame, all);
    }

    /// <summary>Draws the views' current state (or their state at <paramref name="time"/> inside the last step) with <paramref name="camera"/> into a picture.</summary>
    public Image RenderFrame(IReadOnlyList<SceneView> views, Camera camera, int width, int height, double? time = null)
    {
        ArgumentNullException.ThrowIfNull(views);
        Begin(camera, width, height);
        foreach (SceneView v in views)
        {
            v.DrawColliders(Toon, camera);
            v.DrawBodies(Toon, time);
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
        (List<SceneView> views, Bounds3 frame, Bounds3 motion) = Prepare(scenes, frames, fps);
        Camera camera = CameraFor(frame, motion, width / (float)height, mode);
        for (int f = 0; f < frames; f++)
        {
            if (f > 0)
            {
                foreach (SceneView v in views)
                {
                    v.Instance.Step(1f / fps);
                }
            }

            sink(f, RenderFrame(views, camera, width, height));
        }
    }

    /// <summary>Picture height for <paramref name="width"/> that fits <paramref name="frame"/> side-on without empty bands (clamped to [160, 2 * width]).</summary>
    public static int AutoHeight(Bounds3 frame, int width)
    {
        Vector3 s = frame.Size;
        return Math.Clamp((int)Math.Round(width * 1.08f * s.Y / MathF.Max(s.X, 1e-3f) / 2) * 2, 160, 2 * width);
    }

    /// <summary>
    /// A time-lapse picture (<paramref name="height"/> 0 = <see cref="AutoHeight"/>): each scene is simulated from 0 to <see cref="StrobeOptions.To"/>, sampled as
    /// <paramref name="options"/> says, and its ghosts composited (older ones lighter). Several scenes stand side by side.
    /// </summary>
    public StrobeResult RenderStrobe(IReadOnlyList<SceneDef> scenes, StrobeOptions options, int width, int height, CameraMode mode = CameraMode.Auto, bool stacked = false)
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
            List<Sample> list = TakeSamples(view, Window(scene, options));
            Bounds3 b = Bounds3.Empty;
            foreach (Sample s in list)
            {
                b = b.Union(s.Bounds);
            }

            views.Add(view);
            samples.Add(list);
            bounds.Add(b);
        }

        Vector3[] shifts = SideBySide(bounds, stacked ? SceneGap * 0.5f : SceneGap, stacked);
        Bounds3 frame = Bounds3.Empty, motion = Bounds3.Empty;
        for (int i = 0; i < views.Count; i++)
        {
            views[i].Offset = shifts[i];
            motion = motion.Union(bounds[i].Translate(shifts[i]));
            frame = frame.Union(views[i].LayoutHalfSpaces(bounds[i].Translate(shifts[i]), Margin(bounds[i])));
        }

        if (height <= 0)
        {
            height = AutoHeight(frame, width);
        }

        Camera camera = CameraFor(frame, motion, width / (float)height, mode);
        var strobes = new List<Strobe>();
        var times = new List<double>();
        for (int i = 0; i < views.Count; i++)
        {
            var strobe = new Strobe(Math.Max(1, samples[i].Count))
            {
                Fade = StrobeFade.Lighten,
                FadeColour = Palette.Background,
                OldestOpacity = options.OldestOpacity,
            };
            for (int g = 0; g < samples[i].Count; g++)
            {
                Sample s = samples[i][g];
                Matrix4x4 shift = Matrix4x4.CreateTranslation(shifts[i] + GhostPush(camera, samples[i].Count - 1 - g));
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

        camera.Far += GhostPush(camera, MaxCount(samples)).Length();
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

    /// <summary>Time of the first impact of any body within <paramref name="maxSeconds"/> (a throw-away run), or null.</summary>
    public static double? FirstImpact(SceneDef scene, int fps, double maxSeconds)
    {
        ArgumentNullException.ThrowIfNull(scene);
        SceneInstance instance = scene.CreateWorld();
        CartoonWorld world = instance.World;
        for (long f = 0; f < maxSeconds * fps; f++)
        {
            instance.Step(1f / fps);
            foreach (ref readonly CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    return e.Time;
                }
            }
        }

        return null;
    }

    /// <summary>
    /// Like <see cref="RenderStrobe"/>, but as a grid of panels, left to right and top to bottom (the layout of the
    /// paper's Figure 7): panel <c>p</c> shows the body at one sampled instant, solid, over faint ghosts of the
    /// samples before it. Every panel uses the same camera.
    /// </summary>
    public StrobeResult RenderStrobeGrid(SceneDef scene, StrobeOptions options, int columns, int rows, int panelWidth, int panelHeight, float ghostOpacity = 0.3f)
    {
        ArgumentNullException.ThrowIfNull(scene);
        ArgumentNullException.ThrowIfNull(options);
        options.Validate();
        var view = new SceneView(Meshes, scene.CreateWorld()) { DrawHalfSpaces = DrawHalfSpaces };
        List<Sample> samples = TakeSamples(view, Window(scene, options));
        Bounds3 b = Bounds3.Empty;
        foreach (Sample s in samples)
        {
            b = b.Union(s.Bounds);
        }

        Bounds3 frame = view.LayoutHalfSpaces(b, Margin(b));
        Camera camera = CameraFor(frame, b, panelWidth / (float)panelHeight, CameraMode.Auto);
        camera.Far += GhostPush(camera, samples.Count).Length();
        int panels = Math.Min(columns * rows, samples.Count);
        const int border = 3;
        int width = (columns * panelWidth) + ((columns + 1) * border), height = (rows * panelHeight) + ((rows + 1) * border);
        byte[] rgba = new byte[width * height * 4];
        Array.Fill(rgba, (byte)255);
        var times = new List<double>();
        var shownSamples = new List<int>();
        for (int p = 0; p < panels; p++)
        {
            // Panels at evenly spaced sample indices; the ghosts in a panel are the instants of the panels before it.
            int shown = panels == 1 ? 0 : (int)Math.Round(p * (samples.Count - 1) / (double)(panels - 1));
            times.Add(samples[shown].Time);
            Begin(camera, panelWidth, panelHeight);
            view.DrawColliders(Toon, camera);
            for (int j = 0; j < shownSamples.Count; j++)
            {
                Matrix4x4 push = Matrix4x4.CreateTranslation(GhostPush(camera, shownSamples.Count - j));
                foreach (StrobePose pose in samples[shownSamples[j]].Poses)
                {
                    Vector3 c = Vector3.Lerp(Palette.Background, pose.Colour, ghostOpacity);
                    Vector3 outline = Vector3.Lerp(Palette.Background, Vector3.Zero, ghostOpacity);
                    Toon.Draw(pose.Mesh, pose.World * push, c, new DrawStyle { OutlineColour = outline, Highlight = false });
                }
            }

            foreach (StrobePose pose in samples[shown].Poses)
            {
                Toon.Draw(pose.Mesh, pose.World, pose.Colour);
            }

            shownSamples.Add(shown);

            Image panel = End();
            int ox = border + ((p % columns) * (panelWidth + border)), oy = border + ((p / columns) * (panelHeight + border));
            for (int y = 0; y < panelHeight; y++)
            {
                Buffer.BlockCopy(panel.Rgba, y * panelWidth * 4, rgba, (((oy + y) * width) + ox) * 4, panelWidth * 4);
            }
        }

        return new StrobeResult(new Image(width, height, rgba), panels, times, camera);
    }

    private static StrobeOptions Window(SceneDef scene, StrobeOptions o)
    {
        if (o.AroundFirstImpact is not (double before, double after))
        {
            return o;
        }

        double impact = FirstImpact(scene, o.Fps, 60) ?? before;
        return o with { From = Math.Max(0, impact - before), To = impact + after, AroundFirstImpact = null };
    }

    /// <summary>
    /// Side-on (orthographic) pictures move older ghosts back along the view direction, which changes nothing in the
    /// picture but the depth order: newer ghosts are drawn over older ones, as in a time-lapse.
    /// </summary>
    /// Seen from above, the push is half a millimetre per ghost, so older ghosts stay above the floor they roll on.
    private static Vector3 GhostPush(Camera camera, int age)
    {
        if (!camera.Orthographic)
        {
            return Vector3.Zero;
        }

        Vector3 view = Vector3.Normalize(camera.Target - camera.Position);
        return view * ((view.Y < -0.99f ? 5e-4f : 1.5f) * age);
    }

    private static int MaxCount(List<List<Sample>> samples)
    {
        int n = 0;
        foreach (List<Sample> l in samples)
        {
            n = Math.Max(n, l.Count);
        }

        return n;
    }

    /// <summary>Border (m) around a scene's content for its floors and walls.</summary>
    public static float Margin(Bounds3 content) => MathF.Max(0.6f, 0.08f * MathF.Max(content.Size.X, content.Size.Y));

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
            if (t < o.From - (0.25 * dt) || t > o.To + (0.25 * dt) || t - last < 0.45 * dt)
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
            view.Instance.Step(dt);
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
