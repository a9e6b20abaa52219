using System.Numerics;
using CartoonSim.Demo.Commands;
using CartoonSim.Demo.Drawing;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary><c>render --camera top</c>: an orthographic view straight down on the XZ extent of the scene (the billiards table).</summary>
public sealed class TopCameraTests
{
    [Test]
    public void TopOrtho_PutsPlusXRightAndPlusZDown_AndFitsTheTable()
    {
        var table = new Bounds3(new Vector3(-1.3f, -0.1f, -0.7f), new Vector3(1.3f, 0.1f, 0.7f));

        Camera camera = PictureRenderer.CameraFor(table, table, 900f / 500f, CameraMode.Top);

        Assert.That(camera.Orthographic, Is.True);
        Vector2 centre = camera.WorldToPixel(Vector3.Zero, 900, 500).Pixel;
        Vector2 right = camera.WorldToPixel(new Vector3(1f, 0f, 0f), 900, 500).Pixel;
        Vector2 near = camera.WorldToPixel(new Vector3(0f, 0f, 1f), 900, 500).Pixel;
        Vector2 up = camera.WorldToPixel(new Vector3(0f, 1f, 0f), 900, 500).Pixel;
        Assert.That(centre.X, Is.EqualTo(450f).Within(0.01f));
        Assert.That(centre.Y, Is.EqualTo(250f).Within(0.01f));

        // 2.6 m of table length at the 900:500 aspect needs 2.6 / 1.8 = 1.444 m of height (more than the 1.4 m depth),
        // plus 4 % either side: 500 px for 1.56 m.
        float perMetre = 500f / (2.6f / 1.8f * 1.08f);
        Assert.That(right.X - centre.X, Is.EqualTo(perMetre).Within(0.01f));
        Assert.That(right.Y, Is.EqualTo(centre.Y).Within(0.01f));
        Assert.That(near.Y - centre.Y, Is.EqualTo(perMetre).Within(0.01f), "+z runs down the picture");
        Assert.That(near.X, Is.EqualTo(centre.X).Within(0.01f));
        Assert.That(Vector2.Distance(up, centre), Is.LessThan(0.01f), "height does not move a point seen from straight above");
    }

    [TestCase("top", CameraMode.Top)]
    [TestCase("perspective", CameraMode.Perspective)]
    [TestCase(null, CameraMode.Auto)]
    public void ParseCamera_ReadsTheMode_WhenNamed(string? text, CameraMode expected) =>
        Assert.That(RenderCommand.ParseCamera(text), Is.EqualTo(expected));

    [Test]
    public void ParseCamera_ListsEveryMode_WhenTheNameIsUnknown()
    {
        var ex = Assert.Throws<UsageException>(() => RenderCommand.ParseCamera("below"));

        Assert.That(ex!.Message, Is.EqualTo("option '--camera' must be auto, side, perspective or top; got 'below'."));
    }
}
