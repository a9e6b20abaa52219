using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Numerics;
using CartoonSim.Demo.Drawing;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using CartoonSim.Scenes;
using ImGuiNET;
using SDL;

namespace CartoonSim.Demo.Interactive;

/// <summary>
/// The interactive demo: the paper's scenes (looping once they settle) and a playground in an SDL3 window, a live
/// ImGui parameter panel (gravity and the style of every body, restart with the edited style, scene picker,
/// pause/step/slow motion, the simulation step's time in µs), ghost (strobe) mode, and bodies thrown with the mouse.
/// Without a display it runs the same frames offscreen (for <c>--frames N --screenshot FILE</c> and the tests).
/// </summary>
public sealed class DemoApp : IDisposable
{
    /// <summary>Simulation step (s).</summary>
    public const float Dt = 1f / 60f;

    /// <summary>Most bodies a scene may hold after throwing.</summary>
    public const int MaxBodies = 400;

    /// <summary>Width of the panel's sliders and scene picker at font scale 1 (window units).</summary>
    public const float SliderWidth = 200f;

    /// <summary>The panel's slider labels, also used to size the panel so that none is clipped.</summary>
    private static readonly string[] s_sliderLabels =
        ["slow motion", "gravity m/s^2", "r restitution", "s_max", "s_min", "k_str s/m", "k_sq", "rest speed m/s", "ghost every N steps"];

    /// <summary>The widest step-time line the panel makes room for (up to 99 ms a step).</summary>
    private const string WidestTimingLine = "world.Step 00000.0 \u00b5s (avg 00000.0 \u00b5s over 120)";

    private readonly GlHost _host;
    private readonly ImGuiGl3Backend _ui;
    private readonly PictureRenderer _pictures;
    private readonly List<DemoScene> _scenes;
    private readonly string[] _labels;
    private readonly Strobe _strobe = new(14) { Fade = StrobeFade.Lighten, FadeColour = Palette.Background, OldestOpacity = 0.35f };
    private readonly Stopwatch _stepWatch = new();
    private readonly List<int> _sceneBodyCounts = new();
    private readonly List<CartoonWorld> _worlds = new();
    private readonly SceneLoop _loop = new();
    private List<SceneView> _views = new();
    private Bounds3 _frame;
    private int _sceneIndex;
    private double _accumulator;
    private int _stepsSinceGhost;
    private int _thrown;

    // Panel state.
    private float _gravity = 9.81f, _r, _sMax, _sMin, _kStr, _kSq, _restSpeed;
    private bool _paused, _stepOnce, _ghosts, _perspective, _styleEdited;
    private float _timeScale = 1f;
    private int _ghostEvery = 6;
    private float _yaw = 0.6f, _pitch = 0.45f, _zoom = 1f;
    private bool _orbiting, _dragging;
    private Vector3 _dragStart;
    private string _status = "";
    private float _panelWidest;
    private int _panelItems;

    /// <summary>Creates the demo on <paramref name="host"/> (its GL context current on this thread); call <see cref="SelectScene"/> next.</summary>
    public DemoApp(GlHost host, IReadOnlyList<DemoScene> scenes)
    {
        ArgumentNullException.ThrowIfNull(host);
        ArgumentNullException.ThrowIfNull(scenes);
        if (scenes.Count == 0)
        {
            throw new ArgumentException("at least one scene is needed", nameof(scenes));
        }

        _host = host;
        _ui = new ImGuiGl3Backend(host.GL);
        _pictures = new PictureRenderer(host);
        _scenes = scenes.ToList();
        _labels = _scenes.Select(s => s.Label).ToArray();
    }

    /// <summary>The picker's entries.</summary>
    public IReadOnlyList<DemoScene> Scenes => _scenes;

    /// <summary>Index of the scene shown.</summary>
    public int SceneIndex => _sceneIndex;

    /// <summary>Simulated time of the scene shown since it was (re)started (s).</summary>
    public double SceneTime => _views.Count == 0 ? 0 : _views[0].World.Time;

    /// <summary>How often the scene shown has started over by itself (<see cref="SceneLoop"/>).</summary>
    public int Restarts { get; private set; }

    /// <summary>The step-time readout of the panel.</summary>
    public StepTiming Timing { get; } = new();

    /// <summary>Where the panel's items were drawn in the last frame.</summary>
    public PanelLayout? Panel { get; private set; }

    /// <summary>The panel's status line (last load, throw or error).</summary>
    public string Status => _status;

    /// <summary>Opens the window and runs until it is closed; falls back to the headless picture when no window can be opened.</summary>
    public static int Run(DefaultOptions options, TextWriter stdout, TextWriter stderr)
    {
        ArgumentNullException.ThrowIfNull(options);
        ArgumentNullException.ThrowIfNull(stdout);
        ArgumentNullException.ThrowIfNull(stderr);
        (int w, int h) = options.Size ?? (1280, 720);
        GlHost host;
        try
        {
            host = GlHost.Create(new GlHostOptions { Title = "CartoonSim: Simulating Cartoon Style Animation", Width = w, Height = h, Headless = options.Windowed ? false : null });
        }
        catch (Exception ex) when (ex is InvalidOperationException or DllNotFoundException or TypeInitializationException)
        {
            stderr.WriteLine($"error: cannot open a window ({ex.Message}); run with --headless for a picture.");
            return ExitCodes.Failure;
        }

        if (host.IsHeadless && options.Screenshot is null)
        {
            host.Dispose();
            stdout.WriteLine("the window could not be opened; rendering the headless picture instead");
            return HeadlessDefault.Run(options with { Interactive = false }, stdout, stderr);
        }

        using (host)
        {
            stdout.WriteLine($"CartoonSim demo: {host.VideoDriver}, {host.GlRenderer}{(host.IsHeadless ? " (offscreen: one 1/60 s step per frame)" : "")}");
            using var app = new DemoApp(host, DemoScenes.All(options.Scene));
            return app.Loop(options, stdout, stderr);
        }
    }

    /// <summary>Shows scene <paramref name="index"/> of <see cref="Scenes"/> with the styles of its file; false (reason in <see cref="Status"/>) when it cannot be loaded.</summary>
    public bool SelectScene(int index, TextWriter stderr)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(index, _scenes.Count);
        ArgumentNullException.ThrowIfNull(stderr);
        return Load(index, keepStyle: false, keepView: false, stderr);
    }

    /// <summary>
    /// One frame: feeds <paramref name="events"/> to the panel and the mouse/keyboard controls, advances the scenes by
    /// <paramref name="frameDt"/> seconds of wall time (fixed 1/60 s steps, at most 8), restarts a looping scene that
    /// has settled, and draws the scene and the panel into the host's target (<see cref="GlHost.Present"/> shows it).
    /// </summary>
    public void Frame(IReadOnlyList<SDL_Event> events, float frameDt, TextWriter stderr)
    {
        ArgumentNullException.ThrowIfNull(events);
        ArgumentNullException.ThrowIfNull(stderr);
        if (_views.Count == 0)
        {
            throw new InvalidOperationException("no scene is loaded: call SelectScene first");
        }

        _ui.ProcessEvents(events);
        HandleInput(events);
        Advance(frameDt, stderr);
        Draw(frameDt, stderr);
    }

    /// <inheritdoc />
    public void Dispose()
    {
        _pictures.Dispose();
        _ui.Dispose();
    }

    private int Loop(DefaultOptions options, TextWriter stdout, TextWriter stderr)
    {
        if (!SelectScene(0, stderr))
        {
            return ExitCodes.BadScene;
        }

        var clock = Stopwatch.StartNew();
        double last = 0;
        for (long frame = 0; !_host.QuitRequested; frame++)
        {
            double now = clock.Elapsed.TotalSeconds;
            // Offscreen there is no vsync to pace the loop: each frame is one step, so a screenshot after N frames
            // shows the same simulated time on every machine.
            float frameDt = _host.IsHeadless ? Dt : (float)Math.Clamp(now - last, 1e-4, 0.1);
            last = now;

            Frame(_host.PollEvents(), frameDt, stderr);

            if (options.QuitAfterFrames is int quit && frame + 1 >= quit)
            {
                if (options.Screenshot is not null)
                {
                    PngWriter.Write(options.Screenshot, _host.Capture());
                    stdout.WriteLine($"wrote {Path.GetFullPath(options.Screenshot)}");
                }

                break;
            }

            _host.Present();
        }

        return ExitCodes.Ok;
    }

    private bool Load(int index, bool keepStyle, bool keepView, TextWriter stderr)
    {
        var defs = new List<SceneDef>();
        var errors = new StringWriter();
        foreach (string file in _scenes[index].Files)
        {
            if (SceneFiles.TryLoad(file, errors, out List<(string Path, SceneDef Scene)> loaded) != ExitCodes.Ok)
            {
                _status = errors.ToString().Trim();
                stderr.WriteLine(_status);
                return false;
            }

            defs.Add(loaded[0].Scene);
        }

        if (keepStyle)
        {
            defs = defs.ConvertAll(d => Restyle(d, CurrentStyle(), new Vector3(0, -_gravity, 0)));
        }
        else
        {
            CartoonStyle s = defs[0].Bodies.Count > 0 ? defs[0].Bodies[0].Style : CartoonStyle.Figure1;
            (_r, _sMax, _sMin, _kStr, _kSq, _restSpeed) = (s.Restitution, s.MaxStretch, s.MinSquash, s.StretchRate, s.SquashRate, s.RestSpeed);
            _gravity = -defs[0].Gravity.Y;
            _styleEdited = false;
        }

        (List<SceneView> views, Bounds3 frame, Bounds3 motion) = _pictures.Prepare(defs, frames: 300, fps: 60);
        _views = views;
        _worlds.Clear();
        _worlds.AddRange(views.Select(v => v.World));
        _frame = frame;
        if (!keepView || index != _sceneIndex)
        {
            _perspective = !Framing.IsFlat(motion);
            _zoom = 1f;
            Restarts = 0;
        }

        _sceneIndex = index;
        _sceneBodyCounts.Clear();
        _sceneBodyCounts.AddRange(views.Select(v => v.Bodies.Count));
        _strobe.Clear();
        _loop.Reset();
        _accumulator = 0;
        Timing.Clear();
        _status = $"loaded {string.Join(", ", _scenes[index].Files.Select(Path.GetFileName))}";
        return true;
    }

    private static SceneDef Restyle(SceneDef d, CartoonStyle style, Vector3 gravity) =>
        new(d.Name, d.Deformation == DeformationMode.Planar ? gravity with { Z = 0 } : gravity, d.Deformation,
            d.Bodies.Select(b => new SceneBody(b.Shape, b.Position, b.Velocity, b.Orientation, style, b.UserTag)), d.Colliders);

    private CartoonStyle CurrentStyle() => new(_r, _sMax, _sMin, _kStr, _kSq, _restSpeed);

    private void ApplyStyle()
    {
        CartoonStyle style = CurrentStyle();
        foreach (SceneView v in _views)
        {
            v.World.Gravity = new Vector3(0, -_gravity, 0);
            foreach (BodyId b in v.Bodies)
            {
                v.World.SetStyle(b, style);
            }
        }
    }

    private void Advance(float frameDt, TextWriter stderr)
    {
        if (!_paused)
        {
            _accumulator += frameDt * _timeScale;
        }
        else if (_stepOnce)
        {
            _accumulator += Dt;
        }

        _stepOnce = false;
        bool settled = false;
        for (int n = 0; _accumulator >= Dt && n < 8 && !settled; n++)
        {
            _stepWatch.Restart();
            foreach (SceneView v in _views)
            {
                // The instance plays the scene's kinematic scripts before stepping its world.
                v.Instance.Step(Dt);
            }

            _stepWatch.Stop();
            Timing.Add(_stepWatch.Elapsed);
            _accumulator -= Dt;
            if (_ghosts && ++_stepsSinceGhost >= _ghostEvery)
            {
                _stepsSinceGhost = 0;
                _strobe.Record(_views.SelectMany(v => v.Snapshot()).ToArray());
            }

            settled = _scenes[_sceneIndex].Loops && _loop.Observe(_worlds, Dt);
        }

        _accumulator = Math.Min(_accumulator, Dt);
        if (settled)
        {
            // A figure has played out: start it over with the panel's style if it was edited, the camera kept.
            int restarts = Restarts + 1;
            if (Load(_sceneIndex, keepStyle: _styleEdited, keepView: true, stderr))
            {
                Restarts = restarts;
                _status = $"the scene settled: restarted {string.Join(", ", _scenes[_sceneIndex].Files.Select(Path.GetFileName))}";
            }
        }
    }

    private Camera CurrentCamera()
    {
        float aspect = _host.Width / (float)Math.Max(1, _host.Height);
        if (_perspective)
        {
            return Framing.Perspective(_frame, aspect, _yaw, _pitch, zoom: _zoom);
        }

        Camera cam = Framing.SideOrtho(_frame, aspect);
        cam.OrthoHeight *= _zoom;
        return cam;
    }

    private void Draw(float frameDt, TextWriter stderr)
    {
        Camera camera = CurrentCamera();
        _host.BeginFrame();
        ToonRenderer toon = _pictures.Toon;
        toon.BeginFrame(camera, Palette.Background);
        CartoonWorld w0 = _views[0].World;
        double t = w0.PreviousTime + (Math.Clamp(_accumulator / Dt, 0, 1) * (w0.Time - w0.PreviousTime)); // render interpolation
        foreach (SceneView v in _views)
        {
            v.DrawColliders(toon, camera);
            v.DrawBodies(toon, Math.Clamp(t, v.World.PreviousTime, v.World.Time));
        }

        if (_ghosts)
        {
            _strobe.Draw(toon);
        }

        toon.EndFrame();
        _ui.NewFrame(_host, frameDt);
        DrawPanel(stderr);
        _ui.Render();
    }

    private void DrawPanel(TextWriter stderr)
    {
        ImGuiStylePtr style = ImGui.GetStyle();
        float scale = ImGui.GetIO().FontGlobalScale;
        float sliderWidth = SliderWidth * scale;
        ImGui.SetNextWindowPos(new Vector2(10, 10), ImGuiCond.FirstUseEver);
        ImGui.SetNextWindowSize(new Vector2(PanelWidth(style, sliderWidth), 0), ImGuiCond.Always); // height: fit the content
        ImGui.Begin("CartoonSim", ImGuiWindowFlags.NoResize);
        _panelWidest = float.NegativeInfinity;
        _panelItems = 0;
        ImGui.PushItemWidth(sliderWidth);

        ImGui.SetNextItemWidth(-float.Epsilon); // the picker spans the panel: the longest scene name fits
        int scene = _sceneIndex;
        if (ImGui.Combo("##scene", ref scene, _labels, _labels.Length) && scene != _sceneIndex)
        {
            Load(scene, keepStyle: false, keepView: false, stderr);
        }

        Measure();
        int bodies = _views.Sum(v => v.Bodies.Count);
        ImGui.Text(Timing.Describe());
        Measure();
        ImGui.Text(string.Create(CultureInfo.InvariantCulture, $"t = {SceneTime:F2} s, {bodies} bodies{(!_scenes[_sceneIndex].Loops ? "" : Restarts == 0 ? " (loops when settled)" : $" (loop {Restarts})")}"));
        Measure();
        ImGui.Checkbox("pause (space)", ref _paused);
        Measure();
        ImGui.SameLine();
        if (ImGui.Button("step (S)"))
        {
            _stepOnce = true;
            _paused = true;
        }

        Measure();
        ImGui.SliderFloat(s_sliderLabels[0], ref _timeScale, 0.05f, 1f, "%.2fx");
        Measure();

        ImGui.Separator();
        ImGui.TextDisabled("style of every body (live)");
        Measure();
        bool changed = false;
        changed |= Slider(s_sliderLabels[1], ref _gravity, 0f, 30f, "%.2f");
        changed |= Slider(s_sliderLabels[2], ref _r, 0f, 1f, "%.2f");
        changed |= Slider(s_sliderLabels[3], ref _sMax, 1f, 4f, "%.2f");
        changed |= Slider(s_sliderLabels[4], ref _sMin, 0.05f, 1f, "%.2f");
        changed |= Slider(s_sliderLabels[5], ref _kStr, 0f, 2f, "%.3f", ImGuiSliderFlags.Logarithmic);
        changed |= Slider(s_sliderLabels[6], ref _kSq, 0.1f, 5f, "%.2f", ImGuiSliderFlags.Logarithmic);
        changed |= Slider(s_sliderLabels[7], ref _restSpeed, 0f, 10f, "%.2f");
        if (changed)
        {
            _styleEdited = true;
            ApplyStyle();
        }

        if (ImGui.Button("restart with this style"))
        {
            _styleEdited = true;
            Load(_sceneIndex, keepStyle: true, keepView: true, stderr);
        }

        Measure();
        ImGui.SameLine();
        if (ImGui.Button("reset scene"))
        {
            Load(_sceneIndex, keepStyle: false, keepView: false, stderr);
        }

        Measure();
        ImGui.Separator();
        ImGui.TextDisabled("view");
        Measure();
        if (ImGui.Checkbox("ghosts / strobe (G)", ref _ghosts))
        {
            _strobe.Clear();
        }

        Measure();
        ImGui.SliderInt(s_sliderLabels[8], ref _ghostEvery, 1, 30);
        Measure();
        ImGui.Checkbox("perspective", ref _perspective);
        Measure();
        if (ImGui.Button("clear thrown bodies"))
        {
            ClearThrown();
        }

        Measure();
        ImGui.TextWrapped(_perspective
            ? "left click: throw a body along the mouse ray; right drag: orbit; wheel: zoom"
            : "left drag: throw a body (drag = velocity); wheel: zoom");
        Measure();
        if (_status.Length > 0)
        {
            ImGui.TextWrapped(_status);
            Measure();
        }

        ImGui.PopItemWidth();
        Panel = new PanelLayout(ImGui.GetWindowPos(), ImGui.GetWindowSize(), ImGui.GetWindowPos().X + ImGui.GetWindowContentRegionMax().X,
            _panelWidest, ImGui.GetScrollMaxY(), ImGui.GetIO().DisplaySize, _panelItems);
        ImGui.End();
    }

    /// <summary>A slider of the style section, measured.</summary>
    private bool Slider(string label, ref float value, float min, float max, string format, ImGuiSliderFlags flags = ImGuiSliderFlags.None)
    {
        bool changed = ImGui.SliderFloat(label, ref value, min, max, format, flags);
        Measure();
        return changed;
    }

    /// <summary>Notes how far right the last item (label included) reaches.</summary>
    private void Measure()
    {
        _panelWidest = Math.Max(_panelWidest, ImGui.GetItemRectMax().X);
        _panelItems++;
    }

    /// <summary>The panel width that fits the sliders with their labels, the step-time line and every scene name.</summary>
    private float PanelWidth(ImGuiStylePtr style, float sliderWidth)
    {
        float label = 0;
        foreach (string l in s_sliderLabels)
        {
            label = Math.Max(label, ImGui.CalcTextSize(l).X);
        }

        float scene = 0;
        foreach (string l in _labels)
        {
            scene = Math.Max(scene, ImGui.CalcTextSize(l).X);
        }

        float content = Math.Max(sliderWidth + style.ItemInnerSpacing.X + label, ImGui.CalcTextSize(WidestTimingLine).X);
        content = Math.Max(content, scene + ImGui.GetFrameHeight() + (2 * style.FramePadding.X)); // name + arrow button
        float display = ImGui.GetIO().DisplaySize.X;
        return Math.Min(MathF.Ceiling(content + (2 * style.WindowPadding.X) + 1), Math.Max(display - 20, 100));
    }

    private void HandleInput(IReadOnlyList<SDL_Event> events)
    {
        bool mouseFree = !_ui.WantCaptureMouse, keysFree = !_ui.WantCaptureKeyboard;
        foreach (SDL_Event e in events)
        {
            switch (e.Type)
            {
                case SDL_EventType.SDL_EVENT_MOUSE_BUTTON_DOWN when mouseFree:
                    if (e.button.button == 1)
                    {
                        (Vector3 origin, Vector3 dir) = MouseRay(e.button.x, e.button.y);
                        if (_perspective)
                        {
                            ThrowAlongRay(origin, dir);
                        }
                        else
                        {
                            _dragging = true;
                            _dragStart = origin with { Z = 0 };
                        }
                    }
                    else if (e.button.button == 3)
                    {
                        _orbiting = true;
                    }

                    break;
                case SDL_EventType.SDL_EVENT_MOUSE_BUTTON_UP:
                    if (e.button.button == 1 && _dragging)
                    {
                        _dragging = false;
                        Vector3 end = MouseRay(e.button.x, e.button.y).Origin with { Z = 0 };
                        Throw(_dragStart, 3f * (end - _dragStart));
                    }
                    else if (e.button.button == 3)
                    {
                        _orbiting = false;
                    }

                    break;
                case SDL_EventType.SDL_EVENT_MOUSE_MOTION when _orbiting:
                    _yaw -= e.motion.xrel * 0.01f;
                    _pitch = Math.Clamp(_pitch + (e.motion.yrel * 0.01f), -0.3f, 1.45f);
                    break;
                case SDL_EventType.SDL_EVENT_MOUSE_WHEEL when mouseFree:
                    _zoom = Math.Clamp(_zoom * (1f - (0.1f * e.wheel.y)), 0.2f, 5f);
                    break;
                case SDL_EventType.SDL_EVENT_KEY_DOWN when keysFree:
                    if (e.key.key == SDL_Keycode.SDLK_SPACE)
                    {
                        _paused = !_paused;
                    }
                    else if (e.key.key == SDL_Keycode.SDLK_S)
                    {
                        _stepOnce = true;
                        _paused = true;
                    }
                    else if (e.key.key == SDL_Keycode.SDLK_G)
                    {
                        _ghosts = !_ghosts;
                        _strobe.Clear();
                    }

                    break;
            }
        }
    }

    /// <summary>The world ray under a mouse position (window units).</summary>
    private (Vector3 Origin, Vector3 Direction) MouseRay(float x, float y)
    {
        (int w, int h) = _host.WindowSize;
        Camera cam = CurrentCamera();
        Matrix4x4.Invert(cam.ViewProjection(_host.Width / (float)Math.Max(1, _host.Height)), out Matrix4x4 inv);
        Vector2 ndc = new((2f * x / w) - 1f, 1f - (2f * y / h));
        Vector4 near = Vector4.Transform(new Vector4(ndc, -1f, 1f), inv), far = Vector4.Transform(new Vector4(ndc, 1f, 1f), inv);
        Vector3 a = new Vector3(near.X, near.Y, near.Z) / near.W, b = new Vector3(far.X, far.Y, far.Z) / far.W;
        return (a, Vector3.Normalize(b - a));
    }

    private void ThrowAlongRay(Vector3 origin, Vector3 dir)
    {
        // Start inside the scene: the point of the ray nearest the middle, kept a metre inside the walls.
        Bounds3 inner = _frame.Expand(-1.2f);
        Vector3 c = _frame.Center;
        Vector3 p = origin + (dir * Vector3.Dot(c - origin, dir));
        p = Vector3.Clamp(p, inner.Min, inner.Max) with { Y = Math.Clamp(p.Y, _frame.Min.Y + 2f, MathF.Max(_frame.Min.Y + 2f, inner.Max.Y)) };
        Throw(p, (dir * 10f) + new Vector3(0, 2f, 0));
    }

    private void Throw(Vector3 position, Vector3 velocity)
    {
        SceneView view = _views.OrderBy(v => Vector3.DistanceSquared(v.Offset, position)).First();
        if (view.Bodies.Count >= MaxBodies)
        {
            _status = $"at most {MaxBodies} bodies; 'clear thrown bodies' first";
            return;
        }

        if (view.World.Deformation == DeformationMode.Planar)
        {
            velocity.Z = 0;
            position.Z = 0;
        }

        BodyId id = view.World.CreateBody(new BodyDef
        {
            Shape = PlaygroundScene.ShapeForThrow(_thrown++).ToShapeDef(),
            Position = position - view.Offset,
            Velocity = velocity,
            Style = CurrentStyle(),
        });
        view.AddBody(id);
        _status = $"threw body {_thrown} at {velocity.Length():F1} m/s";
    }

    private void ClearThrown()
    {
        for (int i = 0; i < _views.Count; i++)
        {
            SceneView v = _views[i];
            for (int k = v.Bodies.Count - 1; k >= _sceneBodyCounts[i]; k--)
            {
                v.World.DestroyBody(v.Bodies[k]);
            }

            v.TrimBodies(_sceneBodyCounts[i]);
        }

        _strobe.Clear();
    }
}
