using System;
using System.Collections.Generic;
using System.Diagnostics;
using CartoonSim.Breakout.Game;
using CartoonSim.Breakout.View;
using CartoonSim.Rendering;
using SDL;

namespace CartoonSim.Breakout;

/// <summary>The interactive loop: SDL events to <see cref="BreakoutInput"/>, game update, draw, present.</summary>
internal static class WindowedPlay
{
    public static int Run(GlHost host, BreakoutGame game, BreakoutOptions options)
    {
        using var view = new BreakoutView(host.GL, hud: true, fontScale: Math.Clamp(host.Height / 500f, 1f, 2.5f));
        Autopilot? pilot = options.Autoplay ? new Autopilot(options.Seed) : null;
        HashSet<SDL_Keycode> held = new();
        float mouseX = 0f;
        bool useMouse = false;
        int frames = options.FrameCount;
        var clock = Stopwatch.StartNew();
        double last = 0;
        for (int frame = 0; !host.QuitRequested && (frames == 0 || frame < frames); frame++)
        {
            bool launch = false, pause = false, restart = false, rewind = false;
            IReadOnlyList<SDL_Event> events = host.PollEvents();
            view.Hud?.ProcessEvents(events);
            foreach (SDL_Event e in events)
            {
                switch (e.Type)
                {
                    case SDL_EventType.SDL_EVENT_KEY_DOWN:
                        held.Add(e.key.key);
                        if (e.key.repeat)
                        {
                            break;
                        }

                        switch (e.key.key)
                        {
                            case SDL_Keycode.SDLK_SPACE: launch = true; break;
                            case SDL_Keycode.SDLK_P or SDL_Keycode.SDLK_ESCAPE: pause = true; break;
                            case SDL_Keycode.SDLK_R: restart = true; break;
                            case SDL_Keycode.SDLK_BACKSPACE: rewind = true; break;
                            case SDL_Keycode.SDLK_RETURN or SDL_Keycode.SDLK_KP_ENTER:
                                restart = game.State is GameState.Won or GameState.Lost;
                                launch = !restart;
                                break;
                        }

                        break;
                    case SDL_EventType.SDL_EVENT_KEY_UP:
                        held.Remove(e.key.key);
                        break;
                    case SDL_EventType.SDL_EVENT_MOUSE_MOTION:
                        mouseX = e.motion.x;
                        useMouse = true;
                        break;
                    case SDL_EventType.SDL_EVENT_MOUSE_BUTTON_DOWN:
                        restart = game.State is GameState.Won or GameState.Lost;
                        launch = !restart;
                        break;
                }
            }

            float axis = (held.Contains(SDL_Keycode.SDLK_RIGHT) || held.Contains(SDL_Keycode.SDLK_D) ? 1f : 0f)
                - (held.Contains(SDL_Keycode.SDLK_LEFT) || held.Contains(SDL_Keycode.SDLK_A) ? 1f : 0f);
            if (axis != 0f)
            {
                useMouse = false;
            }

            (int w, int h) = host.WindowSize;
            BreakoutInput input = pilot?.Decide(game) ?? new BreakoutInput
            {
                PaddleTargetX = useMouse ? BreakoutView.WorldX(mouseX, w, h) : null,
                MoveAxis = axis,
                LaunchPressed = launch,
            };
            input = input with { PausePressed = pause, RestartPressed = input.RestartPressed || restart, RewindPressed = rewind };

            double now = clock.Elapsed.TotalSeconds;
            float dt = (float)Math.Min(now - last, 0.05);
            last = now;
            game.Update(dt, input);

            host.BeginFrame();
            view.Draw(host, game, dt);
            host.Present();
        }

        return 0;
    }
}
