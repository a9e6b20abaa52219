using System;
using System.Collections.Generic;
using System.Diagnostics;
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
/// The interactive demo: the paper's scenes and a playground in an SDL3 window, a live ImGui parameter panel
/// (gravity and the style of every body, restart with the edited style, scene picker, pause/step/slow motion, the
/// simulation step's frame time), ghost (strobe) mode, and bodies thrown with the mouse.
/// </summary>
public sealed class DemoApp : IDisposable
{
    /// <summary>Simulation step (s).</summary>
    public const float Dt = 1f / 60f;

    /// <summary>Most bodies a scene may hold after throwing.</summary>
    public const int MaxBodies = 400;

    private const int TimingWindow = 120;

    private readonly GlHost _host;
    private readonly ImGuiGl3Backend _ui;
    private readonly PictureRenderer _pictures;
    private readonly List<DemoScene> _scenes;
    private readonly string[] _labels;
    private readonly Strobe _strobe = new(14) { Fade = StrobeFade.Lighten, FadeColour = Palette.Background, OldestOpacity = 0.35f };
    private readonly Stopwatch _stepWatch = new();
    private readonly double[] _stepMs = new double[TimingWindow];
    private readonly List<int> _sceneBodyCounts = new();
    private List<SceneView> _views = new();
    private Bounds3 _frame;
    private int _sceneIndex;
    private int _timingCount;
    private double _lastStepMs;
    private double _accumulator;
    private int _stepsSinceGhost;
    private int _thrown;

    // Panel state.
    private float _gravity = 9.81f, _r, _sMax, _sMin, _kStr, _kSq, _restSpeed;
    private bool _paused, _stepOnce, _ghosts, _perspective;
    private float _timeScale = 1f;
    private int _ghostEvery = 6;
    private float _yaw = 0.6f, _pitch = 0.45f, _zoom = 1f;
    private bool _orbiting, _dragging;
    private Vector3 _dragStart;
    private string _status = "";

    private DemoApp(GlHost host, List<DemoScene> scenes)
    {
        _host = host;
        _ui = new ImGuiGl3Backend(host.GL);
        _pictures = new PictureRenderer(host);
        _scenes = scenes;
        _labels = scenes.Select(s => s.Label).ToArray();
    }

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

        if (host.IsHeadless)
        {
            host.Dispose();
            stdout.WriteLine("the window could not be opened; rendering the headless picture instead");
            return HeadlessDefault.Run(options with { Interactive = false }, stdout, stderr);
        }

        using (host)
        {
            stdout.WriteLine($"CartoonSim demo: {host.VideoDriver}, {host.GlRenderer}");
            using var app = new DemoApp(host, DemoScenes.All(options.Scene));
            return app.Loop(options, stdout, stderr);
        }
    }

    /// <inheritdoc />
    public void Dispose()
    {
        _pictures.Dispose();
        _ui.Dispose();
    }

    private int Loop(DefaultOptions options, TextWriter stdout, TextWriter stderr)
    {
        if (!Load(0, keepStyle: false, stderr))
        {
            return ExitCodes.BadScene;
        }

        var clock = Stopwatch.StartNew();
        double last = 0;
        for (long frame = 0; !_host.QuitRequested; frame++)
        {
            double now = clock.Elapsed.TotalSeconds;
            float frameDt = (float)Math.Clamp(now - last, 1e-4, 0.1);
            last = now;

            IReadOnlyList<SDL_Event> events = _host.PollEvents();
            _ui.ProcessEvents(events);
            HandleInput(events);
            Advance(frameDt);
            Draw(frameDt, stderr);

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

    private bool Load(int index, bool keepStyle, TextWriter stderr)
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
        }

        (List<SceneView> views, Bounds3 frame, Bounds3 motion) = _pictures.Prepare(defs, frames: 300, fps: 60);
        _views = views;
        _frame = frame;
        _sceneIndex = index;
        _perspective = !Framing.IsFlat(motion);
        _sceneBodyCounts.Clear();
        _sceneBodyCounts.AddRange(views.Select(v => v.Bodies.Count));
        _strobe.Clear();
        _accumulator = 0;
        _timingCount = 0;
        _zoom = 1f;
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

    private void Advance(float frameDt)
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
        for (int n = 0; _accumulator >= Dt && n < 8; n++)
        {
            double ms = 0;
            foreach (SceneView v in _views)
            {
                _stepWatch.Restart();
                v.World.Step(Dt);
                _stepWatch.Stop();
                ms += _stepWatch.Elapsed.TotalMilliseconds;
            }

            _lastStepMs = ms;
            _stepMs[_timingCount++ % TimingWindow] = ms;
            _accumulator -= Dt;
            if (_ghosts && ++_stepsSinceGhost >= _ghostEvery)
            {
                _stepsSinceGhost = 0;
                _strobe.Record(_views.SelectMany(v => v.Snapshot()).ToArray());
            }
        }

        _accumulator = Math.Min(_accumulator, Dt);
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
        Panel(stderr);
        _ui.Render();
    }

    private void Panel(TextWriter stderr)
    {
        ImGui.SetNextWindowPos(new Vector2(10, 10), ImGuiCond.FirstUseEver);
        ImGui.SetNextWindowSize(new Vector2(360, 0), ImGuiCond.FirstUseEver);
        ImGui.Begin("CartoonSim");
        int scene = _sceneIndex;
        if (ImGui.Combo("scene", ref scene, _labels, _labels.Length) && scene != _sceneIndex)
        {
            Load(scene, keepStyle: false, stderr);
        }

        int n = Math.Min(_timingCount, TimingWindow);
        double avg = n == 0 ? 0 : _stepMs.Take(n).Average();
        int bodies = _views.Sum(v => v.Bodies.Count);
        ImGui.Text($"world.Step: {_lastStepMs:F3} ms (avg {avg:F3} ms, last {n} steps)");
        ImGui.Text($"t = {_views[0].World.Time:F2} s, {bodies} bodies");
        ImGui.Checkbox("pause (space)", ref _paused);
        ImGui.SameLine();
        if (ImGui.Button("step (S)"))
        {
            _stepOnce = true;
            _paused = true;
        }

        ImGui.SliderFloat("slow motion", ref _timeScale, 0.05f, 1f, "%.2fx");

        ImGui.Separator();
        ImGui.TextDisabled("style of every body (live)");
        bool changed = false;
        changed |= ImGui.SliderFloat("gravity m/s^2", ref _gravity, 0f, 30f, "%.2f");
        changed |= ImGui.SliderFloat("r restitution", ref _r, 0f, 1f, "%.2f");
        changed |= ImGui.SliderFloat("s_max", ref _sMax, 1f, 4f, "%.2f");
        changed |= ImGui.SliderFloat("s_min", ref _sMin, 0.05f, 1f, "%.2f");
        changed |= ImGui.SliderFloat("k_str s/m", ref _kStr, 0f, 2f, "%.3f", ImGuiSliderFlags.Logarithmic);
        changed |= ImGui.SliderFloat("k_sq", ref _kSq, 0.1f, 5f, "%.2f", ImGuiSliderFlags.Logarithmic);
        changed |= ImGui.SliderFloat("rest speed m/s", ref _restSpeed, 0f, 10f, "%.2f");
        if (changed)
        {
            ApplyStyle();
        }

        if (ImGui.Button("restart with this style"))
        {
            Load(_sceneIndex, keepStyle: true, stderr);
        }

        ImGui.SameLine();
        if (ImGui.Button("reset scene"))
        {
            Load(_sceneIndex, keepStyle: false, stderr);
        }

        ImGui.Separator();
        ImGui.TextDisabled("view");
        if (ImGui.Checkbox("ghosts / strobe (G)", ref _ghosts))
        {
            _strobe.Clear();
        }

        ImGui.SliderInt("ghost every N steps", ref _ghostEvery, 1, 30);
        ImGui.Checkbox("perspective", ref _perspective);
        if (ImGui.Button("clear thrown bodies"))
        {
            ClearThrown();
        }

        ImGui.TextWrapped(_perspective
            ? "left click: throw a body along the mouse ray; right drag: orbit; wheel: zoom"
            : "left drag: throw a body (drag = velocity); wheel: zoom");
        if (_status.Length > 0)
        {
            ImGui.TextWrapped(_status);
        }

        ImGui.End();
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
