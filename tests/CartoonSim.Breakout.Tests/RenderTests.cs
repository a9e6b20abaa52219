using System;
using System.IO;
using System.Numerics;
using CartoonSim.Breakout.Game;
using CartoonSim.Breakout.View;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

/// <summary>Real pixels from the headless GL path: an autoplay run's frames change and its blocks disappear.</summary>
[NonParallelizable]
public sealed class RenderTests
{
    [Test]
    public void AutoplayFramesChangeAndBlocksDisappear()
    {
        (Image early, Image late, int blocksEarly, int blocksLate) = GlWorker.Run(host =>
        {
            var game = new BreakoutGame();
            using var session = new RenderSession(host, game, autoplay: true);
            for (int f = 0; f < 30; f++)
            {
                session.Step();
            }

            Image first = session.Render();
            int before = game.Blocks.Count;
            while (session.Frame < 1500)
            {
                session.Step();
            }

            return (first, session.Render(), before, game.Blocks.Count);
        });
        GlWorker.Save(early, "autoplay_frame_0030");
        GlWorker.Save(late, "autoplay_frame_1500");

        Assert.That(blocksLate, Is.LessThan(blocksEarly - 5), "the game itself broke blocks");
        double changed = ChangedFraction(early, late);
        Assert.That(changed, Is.GreaterThan(0.005), "first and last frame differ");

        int pixelsEarly = BlockPixels(early), pixelsLate = BlockPixels(late);
        TestContext.Out.WriteLine($"blocks {blocksEarly} -> {blocksLate}, block pixels {pixelsEarly} -> {pixelsLate}, changed {changed:P2}");
        Assert.That(pixelsEarly, Is.GreaterThan(blocksEarly * 100), "each block covers a few hundred pixels at 320x400");
        Assert.That(pixelsLate, Is.LessThan(pixelsEarly));
        // Block-coloured area follows the standing block count (pops and the ball may cover a little).
        Assert.That(pixelsLate / (double)pixelsEarly, Is.EqualTo(blocksLate / (double)blocksEarly).Within(0.12));
    }

    [Test]
    public void ServeFrameShowsBallPaddleAndHud()
    {
        Image img = GlWorker.Run(host =>
        {
            using var session = new RenderSession(host, new BreakoutGame(), autoplay: false);
            session.Step();
            return session.Render();
        });
        GlWorker.Save(img, "serve_frame");

        // Ball and paddle at the bottom centre: bright, nearly white pixels around their projected positions.
        Camera cam = BreakoutView.Camera;
        (Vector2 ball, _) = cam.WorldToPixel(new Vector3(0f, Field.PaddleTop + Field.BallRadius, 0f), img.Width, img.Height);
        (Vector2 paddle, _) = cam.WorldToPixel(new Vector3(0.5f, Field.PaddleY, 0f), img.Width, img.Height);
        Assert.That(Brightness(img[(int)ball.X, (int)ball.Y]), Is.GreaterThan(170), "ball");
        Assert.That(Brightness(img[(int)paddle.X, (int)paddle.Y]), Is.GreaterThan(170), "paddle");

        // The HUD bar covers the top rows with text on a dark strip.
        int bright = 0;
        for (int y = 0; y < 20; y++)
        {
            for (int x = 0; x < img.Width; x++)
            {
                bright += Brightness(img[x, y]) > 150 ? 1 : 0;
            }
        }

        Assert.That(bright, Is.GreaterThan(40), "HUD text");
        Assert.That(BlockPixels(img), Is.GreaterThan(40 * 100), "all 40 blocks");
    }

    [Test]
    public void RenderCommandWritesFramesAndAStrobe()
    {
        string dir = Path.Combine(GlWorker.OutputDir, "render-command");
        if (Directory.Exists(dir))
        {
            Directory.Delete(dir, true);
        }

        using var log = new StringWriter();
        BreakoutOptions frames = BreakoutOptions.Parse(["render", "--autoplay", "--frames", "25", "--every", "10", "--out", dir]);
        BreakoutOptions strobe = BreakoutOptions.Parse(["render", "--autoplay", "--strobe", "--frames", "200", "--out", dir]);
        Image strobeImage = GlWorker.Run(host =>
        {
            Assert.That(Program.RenderHeadless(host, new BreakoutGame(), frames, log), Is.Zero);
            Assert.That(Program.RenderHeadless(host, new BreakoutGame(), strobe, log), Is.Zero);
            return StbImageSharp.ImageResult.FromMemory(File.ReadAllBytes(Path.Combine(dir, "strobe.png")), StbImageSharp.ColorComponents.RedGreenBlueAlpha) is { } r
                ? new Image(r.Width, r.Height, r.Data)
                : throw new InvalidOperationException("unreadable strobe.png");
        });
        TestContext.Out.WriteLine(log.ToString());

        Assert.That(Directory.GetFiles(dir, "frame_*.png"), Has.Length.EqualTo(4), "frames 0, 10, 20 and the last (24)");
        Assert.That(File.Exists(Path.Combine(dir, "frame_00024.png")), Is.True);
        Assert.That(strobeImage.Width, Is.EqualTo(GlWorker.Width));

        // Ghosts: many separate ball-bright components (white ball, translucent copies) below the blocks.
        int ballPixels = 0;
        for (int y = strobeImage.Height / 3; y < strobeImage.Height * 9 / 10; y++)
        {
            for (int x = 0; x < strobeImage.Width; x++)
            {
                var p = strobeImage[x, y];
                ballPixels += p.R > 60 && Math.Abs(p.R - p.G) < 12 && Math.Abs(p.G - p.B) < 12 ? 1 : 0;
            }
        }

        Assert.That(ballPixels, Is.GreaterThan(6 * 60), "several ball ghosts, not one ball");
    }

    [TestCase(true)]
    [TestCase(false)]
    public void WinAndLoseScreensShowTheirMessage(bool win)
    {
        var game = win ? Play.SmallLevel("....#.....") : new BreakoutGame(new BreakoutSettings { Lives = 1 });
        Image before = GlWorker.Run(host =>
        {
            using var session = new RenderSession(host, game, autoplay: false, hud: true);
            return session.Render();
        });
        if (win)
        {
            Play.Autoplay(game, 7200, g => g.State == GameState.Won);
        }
        else
        {
            Play.Launch(game);
            Play.Run(game, g => BreakoutInput.TrackX(Play.PredictedX(g) > 0f ? -5f : 5f), 1800, g => g.State == GameState.Lost);
        }

        Assert.That(game.State, Is.EqualTo(win ? GameState.Won : GameState.Lost));
        Image after = GlWorker.Run(host =>
        {
            using var session = new RenderSession(host, game, autoplay: false, hud: true);
            return session.Render();
        });
        GlWorker.Save(after, win ? "won_screen" : "lost_screen");

        // The message panel sits around 56% of the height; the serve panel was there too, with other text.
        int y0 = (int)(0.50f * after.Height), y1 = (int)(0.62f * after.Height);
        int differing = 0, brightText = 0;
        for (int y = y0; y < y1; y++)
        {
            for (int x = 0; x < after.Width; x++)
            {
                var a = after[x, y];
                var b = before[x, y];
                differing += Math.Abs(a.R - b.R) + Math.Abs(a.G - b.G) + Math.Abs(a.B - b.B) > 60 ? 1 : 0;
                brightText += Brightness(a) > 180 ? 1 : 0;
            }
        }

        Assert.That(brightText, Is.GreaterThan(100), "message text");
        Assert.That(differing, Is.GreaterThan(100), "a different message than the serve prompt");
        Assert.That(BlockPixels(after), win ? Is.LessThan(100) : Is.GreaterThan(30 * 100), win ? "no blocks left" : "blocks still standing");
    }

    [Test]
    public void LostBallBanner_ReplacesTheLevelBanner_InTheMessagePanel()
    {
        var game = new BreakoutGame();
        Image levelStart = GlWorker.Run(host =>
        {
            using var session = new RenderSession(host, game, autoplay: false, hud: true);
            return session.Render();
        });
        Play.Launch(game);
        Play.Run(game, g => BreakoutInput.TrackX(Play.PredictedX(g) > 0f ? -5f : 5f), 1800, g => g.Lives < 3);
        Assert.That(game.ServingAfterLostBall, Is.True);
        Image lost = GlWorker.Run(host =>
        {
            using var session = new RenderSession(host, game, autoplay: false, hud: true);
            return session.Render();
        });
        GlWorker.Save(levelStart, "banner_level_start");
        GlWorker.Save(lost, "banner_ball_lost");

        // Text rows of the message panel (around 56% of the height): two lines now, one at the level's start.
        int startRows = TextRows(levelStart), lostRows = TextRows(lost);
        TestContext.Out.WriteLine($"text rows: level start {startRows}, ball lost {lostRows}");
        Assert.That(startRows, Is.GreaterThan(5), "the level banner is there");
        Assert.That(lostRows, Is.GreaterThan(startRows * 3 / 2), "a second line (SPACE or click to launch) under BALL LOST");
    }

    /// <summary>Rows of the message band (40%..72% of the height) holding bright text pixels.</summary>
    private static int TextRows(Image img)
    {
        int rows = 0;
        for (int y = (int)(0.40f * img.Height); y < (int)(0.72f * img.Height); y++)
        {
            int bright = 0;
            for (int x = 0; x < img.Width; x++)
            {
                bright += Brightness(img[x, y]) > 200 ? 1 : 0;
            }

            rows += bright >= 3 ? 1 : 0;
        }

        return rows;
    }

    /// <summary>Pixels whose colour is a shade (0.45..1.1) of one of the block row colours.</summary>
    internal static int BlockPixels(Image img)
    {
        int n = 0;
        for (int y = 0; y < img.Height; y++)
        {
            for (int x = 0; x < img.Width; x++)
            {
                var p = img[x, y];
                var c = new Vector3(p.R, p.G, p.B) / 255f;
                foreach (Vector3 row in BreakoutView.RowColours)
                {
                    float s = Vector3.Dot(c, row) / Vector3.Dot(row, row);
                    if (s is > 0.45f and < 1.1f && Vector3.Distance(c, s * row) < 0.06f)
                    {
                        n++;
                        break;
                    }
                }
            }
        }

        return n;
    }

    private static int Brightness((byte R, byte G, byte B, byte A) p) => (p.R + p.G + p.B) / 3;

    private static double ChangedFraction(Image a, Image b)
    {
        int changed = 0;
        for (int i = 0; i < a.Rgba.Length; i += 4)
        {
            int d = Math.Abs(a.Rgba[i] - b.Rgba[i]) + Math.Abs(a.Rgba[i + 1] - b.Rgba[i + 1]) + Math.Abs(a.Rgba[i + 2] - b.Rgba[i + 2]);
            changed += d > 30 ? 1 : 0;
        }

        return changed / (double)(a.Width * a.Height);
    }
}
