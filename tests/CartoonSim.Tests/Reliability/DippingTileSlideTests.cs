using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide along a floor tile whose top dips under the floor at a shallow angle (a hull lying on a half-space floor, its
/// top crossing the floor's plane at x = 0): the body crosses onto the floor there, neither sinking into it nor stopping.
/// </summary>
public class DippingTileSlideTests
{
    // Soak world 9ZAUilcGBVH1, cut down: planar, a flat cylinder (r 0.273 m, half length 0.046 m, frictionless) slides at
    // about 1.08 m/s down the top of a hull whose top falls 1.0665 mm a metre and runs under the floor past x = 0. The
    // slide's search skipped the floor as the plane's own half (a float cosine within 1e-6 of 1 takes any tilt under
    // 1.4 mrad for none), so the body slid on along the hull into the floor, 1.06e-4 m deeper for every 10 cm.
    [TestCase(1.0665e-3f)]
    [TestCase(0.7e-3f)]
    public void Slide_KeepsOutOfTheFloor_WhenItsTileDipsUnderIt(float slope)
    {
        var scene = DippingTile(slope, out BodyId body);
        double worst = scene.StepAndWatch(body, 1f / 60f, 90);

        Vector3 x = scene.World.GetPose(body).Matrix.Translation;
        TestContext.Out.WriteLine($"x = {x.X:F3} m after 1.5 s, {scene.World.GetMode(body)}, smallest gap {worst:E3} m");
        Assert.That(x.X, Is.GreaterThan(0.4f), "it slid past the joint at x = 0 (1.08 m/s for 0.6 s from x = -0.1 at 0.9 s)");
        // Within the contact tolerance: before the fix, 0.65 mm into the floor at 1.5 s (its front 0.61 m past the joint).
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-5), "it never sinks into the floor or the tile");
    }

    // Where the slide meets the floor at the joint, at 1.2-2.2 mm/s along its normal (1.08 m/s times the tilt), that is a
    // grazing touch (under 3 % of the speed along the floor) carrying the body across the line of two faces within 1.7
    // degrees of one plane onto the floor: it slides on there. Taken for a crease (both faces pressed by gravity, the planar crease line along z, no speed along
    // it), it stopped dead at the joint, its 1.08 m/s across the line lost.
    [TestCase(1.0665e-3f)]
    [TestCase(2e-3f)]
    public void Slide_CrossesOntoTheFloorAtItsSpeed_WhenItsTileDipsUnderIt(float slope)
    {
        var scene = DippingTile(slope, out BodyId body);
        // At 0.9 s it slides on the tile 0.1 m before the joint (after its landing's squash, from 0.35 s).
        for (int k = 0; k < 54; k++)
        {
            scene.World.Step(1f / 60f);
        }

        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Slide), "sliding on the tile before the joint");
        Assert.That(scene.World.GetPose(body).Matrix.Translation.X, Is.LessThan(-0.05f), "before the joint");
        float before = scene.World.GetMotion(body).Velocity.Length();
        for (int k = 54; k < 90; k++)
        {
            scene.World.Step(1f / 60f);
        }

        float after = scene.World.GetMotion(body).Velocity.Length();
        TestContext.Out.WriteLine($"speed {before:F5} m/s before the joint, {after:F5} m/s at 1.5 s, {scene.World.GetMode(body)}");
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Slide), "still sliding, on the floor");
        // Frictionless, on the level floor after the joint: it gains only what the tile's last 0.1 m drops (at most
        // 0.2 mm: g 0.2 mm / 1.08 m/s = 1.8e-3 m/s), and loses its speed along the floor's normal (2.2e-3 m/s at most,
        // 2e-6 m/s of its speed).
        Assert.That(after, Is.EqualTo(before).Within(2e-3f), "it keeps its speed across the joint");
    }

    private static Scene DippingTile(float slope, out BodyId body)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        // The tile's top runs from x = -1.5 (1.5 slope above the floor) to x = 0.5 (0.5 slope under it); its bottom is
        // 0.1 m down in the floor.
        Vector3[] points =
        {
            new(-1.5f, 1.5f * slope, -0.5f), new(-1.5f, 1.5f * slope, 0.5f), new(0.5f, -0.5f * slope, -0.5f), new(0.5f, -0.5f * slope, 0.5f),
            new(-1.5f, -0.1f, -0.5f), new(-1.5f, -0.1f, 0.5f), new(0.5f, -0.1f, -0.5f), new(0.5f, -0.1f, 0.5f),
        };
        scene.Add(ColliderDef.ConvexHull(points, Vector3.Zero, Quaternion.Identity));
        // The soak body's style: restitution 0, stretch to 3, squash to 0.49, frictionless.
        var style = new CartoonStyle(0f, 3f, 0.49f, 0.46f, 15.4f, 0f).WithFriction(0f);
        body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.273f, 0.046f),
            Style = style,
            Position = new Vector3(-0.9f, (0.9f * slope) + 0.2735f, 0f),
            Velocity = new Vector3(1.13f, 0f, 0f),
        });
        return scene;
    }
}
