using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Rendering;
using Silk.NET.OpenGL;

// Throwaway probe: renders a few pictures headless to prove the rendering layer. Usage:
//   dotnet run -- [--headless] [--size WxH] [--msaa N] <outdir>
string outDir = args.Length > 0 && !args[^1].StartsWith("--", StringComparison.Ordinal) ? args[^1] : "/tmp";
GlHostOptions opts = GlHostOptions.FromArgs(args, new GlHostOptions { Width = 800, Height = 500 });
using GlHost host = GlHost.Create(opts);
Console.WriteLine($"headless={host.IsHeadless} driver={host.VideoDriver} renderer={host.GlRenderer} version={host.GlVersion} target={host.Width}x{host.Height} samples={host.Target.Samples}");
GL gl = host.GL;
using ToonRenderer toon = new(gl);
using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(1f));
using Mesh ico = toon.CreateMesh(MeshFactory.IcoSphere(0.6f, 2));
using Mesh box = toon.CreateMesh(MeshFactory.Box(new Vector3(0.6f, 0.4f, 0.5f)));
using Mesh cyl = toon.CreateMesh(MeshFactory.Cylinder(0.35f, 0.8f));
using Mesh prism = toon.CreateMesh(MeshFactory.Cylinder(0.4f, 0.5f, 6, smooth: false));
Vector3[] tetV = [new(0.7f, 0, 0), new(-0.4f, 0.6f, 0), new(-0.4f, -0.3f, 0.55f), new(-0.4f, -0.3f, -0.55f)];
using Mesh hull = toon.CreateMesh(MeshFactory.ConvexHull(tetV, new[] { 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2 }));
Vector3 bg = new(0.78f, 0.86f, 0.95f);

// 1) Scene: floor, two walls, all mesh kinds; a squashed/stretched sphere whose local X points up.
host.BeginFrame();
Camera cam = Camera.Perspective(new Vector3(4.5f, 4f, 9f), new Vector3(0, 0.9f, 0), 40f);
toon.BeginFrame(cam, bg);
toon.DrawFloor(8f, new Vector3(0.85f, 0.8f, 0.7f));
toon.DrawWall(new Vector3(0, 3, -5), Vector3.UnitZ, 8f, 3f, new Vector3(0.75f, 0.8f, 0.9f));
toon.DrawWall(new Vector3(-6, 3, 0), Vector3.UnitX, 5f, 3f, new Vector3(0.8f, 0.75f, 0.85f));
toon.Draw(sphere, Matrix4x4.CreateTranslation(-2.5f, 1f, 0), new Vector3(0.9f, 0.15f, 0.1f));
Matrix4x4 stretched = Transforms.StretchPose(2f, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2), new Vector3(0, 2f, 0));
toon.Draw(sphere, stretched, new Vector3(0.2f, 0.55f, 0.95f));
toon.Draw(box, Matrix4x4.CreateRotationY(0.5f) * Matrix4x4.CreateTranslation(2.4f, 0.4f, 0.5f), new Vector3(0.95f, 0.75f, 0.1f));
toon.Draw(cyl, Matrix4x4.CreateRotationY(-0.4f) * Matrix4x4.CreateTranslation(2.2f, 0.35f, 2.3f), new Vector3(0.3f, 0.8f, 0.35f));
toon.Draw(prism, Matrix4x4.CreateTranslation(-1.6f, 0.4f, 2.6f), new Vector3(0.7f, 0.4f, 0.9f));
toon.Draw(hull, Matrix4x4.CreateRotationY(1f) * Matrix4x4.CreateTranslation(0.6f, 0.35f, 2.8f), new Vector3(1f, 0.5f, 0.6f));
toon.Draw(ico, Matrix4x4.CreateTranslation(-3.8f, 0.6f, 2.5f), new Vector3(0.2f, 0.8f, 0.8f));
toon.EndFrame();
host.Present();
Save("scene.png");
if (!host.IsHeadless && Array.IndexOf(args, "--hold") >= 0)
{
    // Windowed: keep presenting the scene for a few seconds so an external screenshot can be taken.
    System.Diagnostics.Stopwatch sw = System.Diagnostics.Stopwatch.StartNew();
    while (sw.Elapsed.TotalSeconds < 4 && !host.QuitRequested)
    {
        host.PollEvents();
        host.BeginFrame();
        toon.BeginFrame(cam, bg);
        toon.DrawFloor(8f, new Vector3(0.85f, 0.8f, 0.7f));
        toon.Draw(sphere, stretched, new Vector3(0.2f, 0.55f, 0.95f));
        toon.EndFrame();
        host.Present();
    }
}

// 1b) Close-up of flat-shaded meshes to inspect outline corners.
host.BeginFrame();
toon.BeginFrame(Camera.Perspective(new Vector3(2.2f, 2.0f, 3.2f), new Vector3(0, 0.2f, 0), 40f), bg);
toon.Draw(box, Matrix4x4.CreateRotationY(0.5f) * Matrix4x4.CreateTranslation(-0.5f, 0.4f, 0), new Vector3(0.95f, 0.75f, 0.1f));
toon.Draw(prism, Matrix4x4.CreateTranslation(0.9f, 0.4f, 0.2f), new Vector3(0.7f, 0.4f, 0.9f));
toon.EndFrame();
host.Present();
Save("closeup.png");

// 2) Strobe: a ball bouncing left to right, squashing on contact, stretching in flight.
foreach (StrobeFade fade in new[] { StrobeFade.Alpha, StrobeFade.Lighten })
{
    Strobe strobe = new(9) { Fade = fade, FadeColour = bg };
    const float r = 0.6f;
    for (int i = 0; i < 9; i++)
    {
        float t = i / 8f;
        float w = 2f * MathF.PI * 1.0f; // one full |sin| period per half of the run
        float h = 2.8f * MathF.Abs(MathF.Sin(w * t));
        Vector2 v = new(12f, 2.8f * w * MathF.Cos(w * t) * MathF.Sign(MathF.Sin(w * t) + 1e-4f));
        Matrix4x4 pose;
        if (h < 0.05f)
        {
            // Contact: squash along the vertical (local X turned to +Y).
            pose = Matrix4x4.CreateScale(r) * Transforms.StretchPose(0.6f, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2), new Vector3(-6f + (12f * t), r * 0.6f, 0));
        }
        else
        {
            float s = 1f + (0.025f * v.Length());
            Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.Atan2(v.Y, v.X));
            pose = Matrix4x4.CreateScale(r) * Transforms.StretchPose(s, q, new Vector3(-6f + (12f * t), r + h, 0));
        }

        strobe.Record(sphere, pose, new Vector3(0.9f, 0.2f, 0.15f));
    }

    host.BeginFrame();
    toon.BeginFrame(Camera.Perspective(new Vector3(0, 2.5f, 13f), new Vector3(0, 1.6f, 0), 45f), bg);
    toon.DrawFloor(10f, new Vector3(0.85f, 0.8f, 0.7f));
    strobe.Draw(toon);
    toon.EndFrame();
    host.Present();
    Save($"strobe_{fade.ToString().ToLowerInvariant()}.png");
}

// 3) ImGui over a scene: a window with a slider, dragged by synthetic SDL mouse events.
using (ImGuiGl3Backend ui = new(gl))
{
    float stretch = 1f;
    Vector2 sliderMin = default, sliderMax = default;
    for (int frame = 0; frame < 8; frame++)
    {
        List<SDL.SDL_Event> fake = new();
        if (frame >= 2)
        {
            float fx = frame switch { 2 or 3 => sliderMin.X + 5, _ => sliderMin.X + ((sliderMax.X - sliderMin.X) * 0.4f) };
            float fy = (sliderMin.Y + sliderMax.Y) * 0.5f;
            SDL.SDL_Event m = default;
            m.type = (uint)SDL.SDL_EventType.SDL_EVENT_MOUSE_MOTION;
            m.motion.x = fx;
            m.motion.y = fy;
            fake.Add(m);
            if (frame == 3 || frame == 6)
            {
                SDL.SDL_Event b = default;
                b.type = (uint)(frame == 3 ? SDL.SDL_EventType.SDL_EVENT_MOUSE_BUTTON_DOWN : SDL.SDL_EventType.SDL_EVENT_MOUSE_BUTTON_UP);
                b.button.button = 1;
                b.button.down = frame == 3;
                b.button.x = fx;
                b.button.y = fy;
                fake.Add(b);
            }
        }

        host.PollEvents();
        ui.ProcessEvents(fake);
        host.BeginFrame();
        toon.BeginFrame(Camera.Perspective(new Vector3(0, 2f, 7f), new Vector3(0, 1.2f, 0), 45f), bg);
        toon.DrawFloor(8f, new Vector3(0.85f, 0.8f, 0.7f));
        toon.Draw(sphere, Transforms.StretchPose(stretch, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2), new Vector3(0, stretch, 0)), new Vector3(0.9f, 0.2f, 0.15f));
        toon.EndFrame();
        ui.NewFrame(host, 1f / 60f);
        ImGuiNET.ImGui.SetNextWindowPos(new Vector2(20, 20));
        ImGuiNET.ImGui.SetNextWindowSize(new Vector2(320, 110));
        ImGuiNET.ImGui.Begin("Cartoon controls");
        ImGuiNET.ImGui.Text($"frame {frame}");
        ImGuiNET.ImGui.SliderFloat("stretch", ref stretch, 0.5f, 2.5f);
        sliderMin = ImGuiNET.ImGui.GetItemRectMin();
        sliderMax = ImGuiNET.ImGui.GetItemRectMax();
        ImGuiNET.ImGui.Button("Reset");
        ImGuiNET.ImGui.End();
        ui.Render();
        host.Present();
    }

    Console.WriteLine($"slider rect {sliderMin}..{sliderMax} stretch after drag = {stretch:F3}");
    Save("imgui.png");
}

void Save(string name)
{
    string p = System.IO.Path.Combine(outDir, name);
    host.SavePng(p);
    Console.WriteLine("wrote " + p);
}
