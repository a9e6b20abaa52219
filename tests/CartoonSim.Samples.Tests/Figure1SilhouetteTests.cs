using System;
using System.Numerics;
using CartoonSim.Demo.Drawing;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>
/// Figure 1 rendered side-on with an orthographic camera: the ball's red silhouette has the aspect ratio the core's
/// stretch implies, (1/sqrt s)/s for a sphere whose principal axis is vertical, squashed at maximum squash and
/// stretched just before impact.
/// </summary>
[NonParallelizable]
public sealed class Figure1SilhouetteTests
{
    private const int Size = 400;
    private const float ViewHeight = 3f; // world metres shown vertically: 133 px per metre

    [Test]
    public void AtMaxSquash_BallIsWiderThanTall_ByTheCoresRatio()
    {
        (Image image, float stretch, Vector3 axis) = Render(stopAtImpact: false);
        GlThread.Save(image, "figure1_max_squash");
        var box = Pixels.BoundingBox(image, Pixels.IsBallRed) ?? throw new AssertionException("no red ball pixels");
        int width = box.MaxX - box.MinX + 1, height = box.MaxY - box.MinY + 1;
        double ppu = Size / ViewHeight;
        double expectedWidth = 2 * 0.5 / Math.Sqrt(stretch) * ppu, expectedHeight = 2 * 0.5 * stretch * ppu;
        double ratio = 1 / Math.Sqrt(stretch) / stretch;
        TestContext.Out.WriteLine($"s = {stretch:F4}, axis {axis}; silhouette {width} x {height} px, expected {expectedWidth:F1} x {expectedHeight:F1} (ratio {ratio:F3}, measured {width / (double)height:F3})");

        Assert.That(stretch, Is.LessThan(0.8f), "the core reports a real squash at MaxSquash");
        Assert.That(MathF.Abs(axis.Y), Is.GreaterThan(0.999f), "principal axis vertical");
        Assert.That(width, Is.GreaterThan(height), "wider than tall");
        Assert.That(width, Is.EqualTo(height * ratio).Within(3.0), "width = height x (1/sqrt s)/s within 3 px");
        Assert.That(width, Is.EqualTo(expectedWidth).Within(3.0));
        Assert.That(height, Is.EqualTo(expectedHeight).Within(3.0));
    }

    [Test]
    public void JustBeforeImpact_BallIsTallerThanWide_ByTheCoresRatio()
    {
        (Image image, float stretch, Vector3 axis) = Render(stopAtImpact: true);
        GlThread.Save(image, "figure1_before_impact");
        var box = Pixels.BoundingBox(image, Pixels.IsBallRed) ?? throw new AssertionException("no red ball pixels");
        int width = box.MaxX - box.MinX + 1, height = box.MaxY - box.MinY + 1;
        double ratio = 1 / Math.Sqrt(stretch) / stretch;
        TestContext.Out.WriteLine($"s = {stretch:F4}, axis {axis}; silhouette {width} x {height} px (ratio {ratio:F3}, measured {width / (double)height:F3})");

        Assert.That(stretch, Is.GreaterThan(1.3f), "stretched by the fall");
        Assert.That(MathF.Abs(axis.Y), Is.GreaterThan(0.999f), "principal axis vertical");
        Assert.That(height, Is.GreaterThan(width), "taller than wide");
        Assert.That(width, Is.EqualTo(height * ratio).Within(3.0), "width = height x (1/sqrt s)/s within 3 px");
    }

    /// <summary>
    /// Steps the shipped Figure 1 scene at 60 Hz until the MaxSquash event (drawing the pose at the event's exact time)
    /// or, with <paramref name="stopAtImpact"/>, until the step holding the impact (drawing the frame before it).
    /// </summary>
    private static (Image Image, float Stretch, Vector3 Axis) Render(bool stopAtImpact) => GlThread.Run(pictures =>
    {
        var view = new SceneView(pictures.Meshes, FigureRecipes.Load("figure1.json", SceneLibrary.Figure1).CreateWorld());
        CartoonWorld world = view.World;
        BodyId ball = view.Bodies[0];
        double? time = null;
        for (int frame = 0; frame < 600 && time is null; frame++)
        {
            world.Step(1f / 60f);
            foreach (ref readonly CartoonEvent e in world.Events)
            {
                if (stopAtImpact && e.Kind == CartoonEventKind.Impact)
                {
                    time = world.PreviousTime; // the last frame drawn before the impact
                }
                else if (!stopAtImpact && e.Kind == CartoonEventKind.MaxSquash)
                {
                    time = e.Time;
                }
            }
        }

        Assert.That(time, Is.Not.Null, "the event happened within 10 s");
        BodyPose pose = world.GetPose(ball, time!.Value);
        view.LayoutHalfSpaces(new Bounds3(new Vector3(-2, 0, -1), new Vector3(2, 2, 1)), 0.5f);
        Camera camera = Camera.Ortho(new Vector3(0, pose.Center.Y, 30), new Vector3(0, pose.Center.Y, 0), ViewHeight);
        camera.Far = 100f;
        Image image = pictures.RenderFrame([view], camera, Size, Size, time);
        return (image, pose.Stretch, pose.PrincipalAxis);
    });
}
