using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Rendering;
using ImGuiNET;
using NUnit.Framework;
using SDL;

namespace CartoonSim.Rendering.Tests;

[NonParallelizable]
public sealed class ImGuiTests
{
    [Test]
    public void WindowWithSliderRendersHeadlessAndSdlMouseDragsIt()
    {
        (Image first, Image last, float value, Vector2 min, Vector2 max) = GlThread.Run(h =>
        {
            using ImGuiGl3Backend ui = new(h.GL);
            float v = 0f;
            Vector2 smin = default, smax = default;
            Image? firstImg = null, lastImg = null;
            for (int frame = 0; frame < 6; frame++)
            {
                List<SDL_Event> evs = new();
                if (frame >= 2)
                {
                    float fx = frame < 4 ? smin.X + 4 : smin.X + ((smax.X - smin.X) * 0.5f);
                    float fy = (smin.Y + smax.Y) / 2;
                    SDL_Event m = default;
                    m.type = (uint)SDL_EventType.SDL_EVENT_MOUSE_MOTION;
                    m.motion.x = fx;
                    m.motion.y = fy;
                    evs.Add(m);
                    if (frame is 3 or 5)
                    {
                        SDL_Event b = default;
                        b.type = (uint)(frame == 3 ? SDL_EventType.SDL_EVENT_MOUSE_BUTTON_DOWN : SDL_EventType.SDL_EVENT_MOUSE_BUTTON_UP);
                        b.button.button = 1;
                        b.button.down = frame == 3;
                        b.button.x = fx;
                        b.button.y = fy;
                        evs.Add(b);
                    }
                }

                ui.ProcessEvents(evs);
                h.BeginFrame();
                h.GL.ClearColor(0.9f, 0.9f, 0.9f, 1f);
                h.GL.Clear(Silk.NET.OpenGL.ClearBufferMask.ColorBufferBit);
                ui.NewFrame(h, 1f / 60f);
                ImGui.SetNextWindowPos(new Vector2(10, 10));
                ImGui.SetNextWindowSize(new Vector2(220, 80));
                ImGui.Begin("Test");
                ImGui.SliderFloat("value", ref v, 0f, 10f);
                smin = ImGui.GetItemRectMin();
                smax = ImGui.GetItemRectMax();
                ImGui.End();
                ui.Render();
                if (frame == 0)
                {
                    firstImg = h.Capture();
                }

                lastImg = h.Capture();
            }

            return (firstImg!, lastImg!, v, smin, smax);
        });
        GlThread.Save(first, "imgui_first_frame");
        GlThread.Save(last, "imgui_after_drag");

        // The window body (dark style) covers its rect; outside it the clear colour remains.
        Assert.That(last[200, 70].R, Is.LessThan(60), "window background");
        Assert.That(last[240, 200], Is.EqualTo(((byte)230, (byte)230, (byte)230, (byte)255)), "outside the window");
        // Text glyphs (font atlas works): bright pixels inside the title bar.
        int bright = 0;
        for (int y = 10; y < 28; y++)
        {
            for (int x = 10; x < 120; x++)
            {
                bright += last[x, y].R > 200 && last[x, y].G > 200 ? 1 : 0;
            }
        }

        Assert.That(bright, Is.GreaterThan(20), "title text");
        // Slider dragged to about the middle of its frame (frame is narrower than the item rect, which includes the label).
        TestContext.Out.WriteLine($"slider item {min}..{max}, value {value}");
        Assert.That(value, Is.GreaterThan(3f).And.LessThan(10f));
    }

    [Test]
    public unsafe void SdlKeyboardTextAndWheelEventsReachImGui()
    {
        (bool aDown, bool shift, bool ctrl, int chars, ushort firstChar, float wheel) = GlThread.Run(h =>
        {
            using ImGuiGl3Backend ui = new(h.GL);
            SDL_Event k = default;
            k.type = (uint)SDL_EventType.SDL_EVENT_KEY_DOWN;
            k.key.key = SDL_Keycode.SDLK_A;
            k.key.mod = SDL_Keymod.SDL_KMOD_LSHIFT;
            k.key.down = true;
            ui.ProcessEvent(k);
            byte* utf8 = stackalloc byte[] { (byte)'x', (byte)'y', 0 };
            SDL_Event t = default;
            t.type = (uint)SDL_EventType.SDL_EVENT_TEXT_INPUT;
            t.text.text = utf8;
            ui.ProcessEvent(t);
            SDL_Event w = default;
            w.type = (uint)SDL_EventType.SDL_EVENT_MOUSE_WHEEL;
            w.wheel.y = 2f;
            ui.ProcessEvent(w);
            ui.NewFrame(h, 1f / 60f);
            ImGuiIOPtr io = ImGui.GetIO();
            var result = (ImGui.IsKeyDown(ImGuiKey.A), io.KeyShift, io.KeyCtrl, io.InputQueueCharacters.Size, io.InputQueueCharacters.Size > 0 ? io.InputQueueCharacters[0] : (ushort)0, io.MouseWheel);
            ui.Render();
            return result;
        });
        Assert.That(aDown, Is.True);
        Assert.That(shift, Is.True);
        Assert.That(ctrl, Is.False);
        Assert.That(chars, Is.EqualTo(2));
        Assert.That(firstChar, Is.EqualTo((ushort)'x'));
        Assert.That(wheel, Is.EqualTo(2f));
    }
}
