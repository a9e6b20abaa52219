using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Breakout.Game;
using CartoonSim.Rendering;
using ImGuiNET;

namespace CartoonSim.Breakout.View;

/// <summary>
/// Draws a <see cref="BreakoutGame"/>: cel-shaded boxes for walls, blocks and paddle, the balls with their
/// squash and stretch (<see cref="BodyPose.Matrix"/>), capsules as pills, an optional strobe of ball ghosts, and
/// a HUD (score, lives, level, messages) through ImGui. Orthographic camera looking down -Z at the field.
/// </summary>
public sealed class BreakoutView : IDisposable
{
    public static readonly Vector3 Background = new(0.09f, 0.10f, 0.18f);
    public static readonly Vector3 BackdropColour = new(0.17f, 0.19f, 0.31f);
    public static readonly Vector3 WallColour = new(0.50f, 0.55f, 0.68f);
    public static readonly Vector3 PaddleColour = new(0.80f, 0.86f, 0.95f);
    public static readonly Vector3 BallColour = new(1.00f, 1.00f, 1.00f);
    public static readonly Vector3 CapsuleColour = new(1.00f, 0.35f, 0.85f);

    /// <summary>Block colour by row (top row first), repeating.</summary>
    public static readonly Vector3[] RowColours =
    [
        new(0.95f, 0.22f, 0.22f),
        new(1.00f, 0.55f, 0.12f),
        new(0.98f, 0.84f, 0.16f),
        new(0.28f, 0.82f, 0.32f),
        new(0.22f, 0.55f, 1.00f),
        new(0.62f, 0.38f, 0.98f),
    ];

    /// <summary>World height the camera shows (m), from just below the lose line to above the top wall.</summary>
    public const float ViewHeight = 20f;

    /// <summary>World y at the centre of the view.</summary>
    public const float ViewCenterY = 8.9f;

    private readonly ToonRenderer _toon;
    private readonly ImGuiGl3Backend? _ui;
    private readonly Mesh _ball, _block, _paddle, _sideWall, _topWall, _capsuleBody, _capsuleEnd;
    private readonly List<StrobePose> _strobeScratch = new();
    private bool _hudWarm;

    public BreakoutView(Silk.NET.OpenGL.GL gl, bool hud = true, float fontScale = 1.6f)
    {
        _toon = new ToonRenderer(gl) { OutlineWidthPixels = 2f, LightDirection = new Vector3(0.35f, 0.55f, 1f) };
        _ui = hud ? new ImGuiGl3Backend(gl, fontScale) : null;
        _ball = _toon.CreateMesh(MeshFactory.UvSphere(Field.BallRadius, 40, 20));
        _block = _toon.CreateMesh(MeshFactory.Box(Field.BlockHalfExtents));
        _paddle = _toon.CreateMesh(MeshFactory.Box(Field.PaddleHalfExtents));
        float wallHalfHeight = 0.5f * (Field.Top - Field.LostY + 2f);
        _sideWall = _toon.CreateMesh(MeshFactory.Box(new Vector3(0.5f * Field.WallThickness, wallHalfHeight, 0.5f)));
        _topWall = _toon.CreateMesh(MeshFactory.Box(new Vector3(Field.HalfWidth + Field.WallThickness, 0.5f * Field.WallThickness, 0.5f)));
        _capsuleBody = _toon.CreateMesh(MeshFactory.Cylinder(Field.CapsuleRadius, Field.CapsuleHalfLength, 24));
        _capsuleEnd = _toon.CreateMesh(MeshFactory.UvSphere(Field.CapsuleRadius, 24, 12));
    }

    /// <summary>Feeds window events to the HUD (so ImGui sees the mouse).</summary>
    public ImGuiGl3Backend? Hud => _ui;

    public static Camera Camera { get; } = Camera.Ortho(new Vector3(0f, ViewCenterY, 40f), new Vector3(0f, ViewCenterY, 0f), ViewHeight);

    /// <summary>World x under a window x (window units), for mouse control.</summary>
    public static float WorldX(float windowX, int windowWidth, int windowHeight)
    {
        float viewWidth = ViewHeight * windowWidth / (float)Math.Max(1, windowHeight);
        return ((windowX / Math.Max(1, windowWidth)) - 0.5f) * viewWidth;
    }

    /// <summary>Records the balls' and the paddle's current poses as one strobe snapshot.</summary>
    public void Record(Strobe strobe, BreakoutGame game)
    {
        ArgumentNullException.ThrowIfNull(strobe);
        ArgumentNullException.ThrowIfNull(game);
        _strobeScratch.Clear();
        foreach (BodyId ball in game.Balls)
        {
            _strobeScratch.Add(new StrobePose(_ball, game.World.GetPose(ball).Matrix, BallColour));
        }

        _strobeScratch.Add(new StrobePose(_paddle, Matrix4x4.CreateTranslation(game.PaddlePosition), PaddleColour));
        strobe.Record(_strobeScratch);
    }

    /// <summary>Draws one frame into the host's render target (bind it first with <see cref="GlHost.BeginFrame"/>).</summary>
    public void Draw(GlHost host, BreakoutGame game, float dt, Strobe? strobe = null)
    {
        ArgumentNullException.ThrowIfNull(host);
        ArgumentNullException.ThrowIfNull(game);
        _toon.BeginFrame(Camera, Background);
        DrawField(game, drawPaddle: strobe is null);
        strobe?.Draw(_toon);
        DrawBalls(game, strobe is not null);
        _toon.EndFrame();
        if (_ui is not null)
        {
            if (!_hudWarm)
            {
                // ImGui lays out new windows on their first frame without drawing them: run that frame dry.
                _hudWarm = true;
                _ui.NewFrame(host, dt);
                DrawHud(game);
                ImGui.EndFrame();
            }

            _ui.NewFrame(host, dt);
            DrawHud(game);
            _ui.Render();
        }
    }

    public void Dispose()
    {
        foreach (Mesh m in (ReadOnlySpan<Mesh>)[_ball, _block, _paddle, _sideWall, _topWall, _capsuleBody, _capsuleEnd])
        {
            m.Dispose();
        }

        _ui?.Dispose();
        _toon.Dispose();
    }

    public static Vector3 RowColour(int row) => RowColours[row % RowColours.Length];

    private void DrawField(BreakoutGame game, bool drawPaddle)
    {
        float bottom = Field.LostY - 1f;
        _toon.DrawWall(new Vector3(0f, 0.5f * (Field.Top + bottom), -0.6f), Vector3.UnitZ, Field.HalfWidth, 0.5f * (Field.Top - bottom), BackdropColour, 1.15f);
        float wallX = Field.HalfWidth + (0.5f * Field.WallThickness);
        float wallY = 0.5f * (Field.Top + Field.LostY);
        _toon.Draw(_sideWall, Matrix4x4.CreateTranslation(-wallX, wallY, 0f), WallColour, new DrawStyle { Highlight = false });
        _toon.Draw(_sideWall, Matrix4x4.CreateTranslation(wallX, wallY, 0f), WallColour, new DrawStyle { Highlight = false });
        _toon.Draw(_topWall, Matrix4x4.CreateTranslation(0f, Field.Top + (0.5f * Field.WallThickness), 0f), WallColour, new DrawStyle { Highlight = false });

        foreach (Block b in game.Blocks)
        {
            var style = b.DropsCapsule
                ? new DrawStyle { OutlineColour = Vector3.One, OutlineWidthPixels = 3f, Highlight = false }
                : new DrawStyle { Highlight = false };
            _toon.Draw(_block, Matrix4x4.CreateTranslation(b.Center), RowColour(b.Row), style);
        }

        foreach (BlockPop p in game.Pops)
        {
            // A broken block puffs up and fades out.
            float t = p.Age / BreakoutGame.PopDuration;
            Matrix4x4 m = Matrix4x4.CreateScale(1f + (0.6f * t), 1f + (1.2f * t), 1f) * Matrix4x4.CreateTranslation(p.Center + new Vector3(0f, 0f, 0.3f));
            _toon.Draw(_block, m, Vector3.Lerp(RowColour(p.Row), Vector3.One, 0.6f), new DrawStyle { Alpha = 0.7f * (1f - t), Outline = false, Highlight = false });
        }

        if (drawPaddle)
        {
            _toon.Draw(_paddle, Matrix4x4.CreateTranslation(game.PaddlePosition), PaddleColour);
        }

        foreach (Capsule c in game.Capsules)
        {
            _toon.Draw(_capsuleBody, Matrix4x4.CreateTranslation(c.Position), CapsuleColour);
            _toon.Draw(_capsuleEnd, Matrix4x4.CreateTranslation(c.Position - new Vector3(Field.CapsuleHalfLength, 0f, 0f)), CapsuleColour);
            _toon.Draw(_capsuleEnd, Matrix4x4.CreateTranslation(c.Position + new Vector3(Field.CapsuleHalfLength, 0f, 0f)), CapsuleColour);
        }
    }

    private void DrawBalls(BreakoutGame game, bool strobing)
    {
        if (strobing)
        {
            return; // the strobe's newest snapshot holds the current poses
        }

        foreach (BodyId ball in game.Balls)
        {
            _toon.Draw(_ball, game.World.GetPose(ball).Matrix, BallColour);
        }

        if (game.State == GameState.Serving)
        {
            _toon.Draw(_ball, Matrix4x4.CreateTranslation(game.ServeBallPosition), BallColour);
        }
    }

    /// <summary>One line of the message panel, centred in a text column <paramref name="width"/> wide starting at <paramref name="left"/>.</summary>
    private static void CenteredText(string line, float left, float width)
    {
        ImGui.SetCursorPosX(left + (0.5f * MathF.Max(0f, width - ImGui.CalcTextSize(line).X)));
        ImGui.Text(line);
    }

    private static void DrawHud(BreakoutGame game)
    {
        ImGuiIOPtr io = ImGui.GetIO();
        Vector2 size = io.DisplaySize;
        ImGuiWindowFlags flags = ImGuiWindowFlags.NoDecoration | ImGuiWindowFlags.NoInputs | ImGuiWindowFlags.NoMove
            | ImGuiWindowFlags.NoSavedSettings | ImGuiWindowFlags.NoFocusOnAppearing | ImGuiWindowFlags.NoNav;

        ImGui.SetNextWindowPos(new Vector2(0f, 0f));
        ImGui.SetNextWindowSize(new Vector2(size.X, 0f));
        ImGui.SetNextWindowBgAlpha(0.55f);
        ImGui.Begin("##hud", flags);
        ImGui.TextColored(new Vector4(1f, 0.9f, 0.4f, 1f), $"SCORE {game.Score,6}");
        ImGui.SameLine(size.X * 0.36f);
        ImGui.TextColored(new Vector4(1f, 0.5f, 0.8f, 1f), "LIVES " + new string('o', Math.Max(0, game.Lives)));
        ImGui.SameLine(size.X * 0.62f);
        ImGui.Text($"LEVEL {game.LevelIndex + 1}/{game.Settings.Levels.Count}");
        ImGui.End();

        string? message = game.Message;
        if (message is null)
        {
            return;
        }

        Vector2 text = ImGui.CalcTextSize(message);
        Vector2 pad = new(18f, 12f);
        ImGui.SetNextWindowPos(new Vector2(0.5f * size.X, 0.56f * size.Y), ImGuiCond.Always, new Vector2(0.5f, 0.5f));
        ImGui.SetNextWindowSize(text + (2f * pad) + new Vector2(0f, game.State is GameState.Won or GameState.Lost ? text.Y * 1.4f : 0f));
        ImGui.SetNextWindowBgAlpha(0.8f);
        ImGui.PushStyleVar(ImGuiStyleVar.WindowPadding, pad);
        ImGui.Begin("##message", flags);
        foreach (string line in message.Split('\n'))
        {
            CenteredText(line, pad.X, text.X);
        }

        if (game.State is GameState.Won or GameState.Lost)
        {
            CenteredText($"final score {game.Score}", pad.X, text.X);
        }

        ImGui.End();
        ImGui.PopStyleVar();
    }
}
