using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class StackingTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    private static CartoonWorld Stack(ShapeDef[] shapes, float[] heights, out BodyId[] bodies)
    {
        var w = new CartoonWorld(new WorldDef());
        w.AddCollider(ColliderDef.Floor());
        bodies = new BodyId[shapes.Length];
        float y = 0f;
        for (int k = 0; k < shapes.Length; k++)
        {
            // Each body starts 1 mm above the one below it, undeformed.
            // The principal axis (local x) stands vertical, as a falling body holds it.
            bodies[k] = w.CreateBody(new BodyDef { Shape = shapes[k], Position = new Vector3(0f, y + 0.5f * heights[k] + 1e-3f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
            y += heights[k] + 1e-3f;
        }

        return w;
    }

    private static void AssertHoldsStill(CartoonWorld w, BodyId[] bodies, float[] heights)
    {
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        var settled = new Vector3[bodies.Length];
        for (int b = 0; b < bodies.Length; b++)
        {
            settled[b] = w.GetPose(bodies[b]).Center;
            Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} after 2 s");
        }

        for (int k = 0; k < 480; k++)
        {
            w.Step(Dt);
        }

        float bottom = 0f;
        for (int b = 0; b < bodies.Length; b++)
        {
            Vector3 p = w.GetPose(bodies[b]).Center;
            Assert.That(Vector3.Distance(p, settled[b]), Is.LessThan(1e-4f), $"body {b} moved between 2 s and 10 s");
            Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} after 10 s");
            // No sinking: each body stands on the one below (to the contact skin), not in it.
            Assert.That(p.Y - 0.5f * heights[b], Is.EqualTo(bottom).Within(1e-4f + 2e-3f), $"body {b}'s bottom");
            Assert.That(p.Y - 0.5f * heights[b], Is.GreaterThan(bottom - 1e-4f), $"body {b} sinks");
            bottom = p.Y + 0.5f * heights[b];
        }
    }

    [Test]
    [Explicit("Open defect (docs/reliability.md): a body landing on another body with almost no speed plays a full squash with gravity off and floats; stacks do not settle")]
    public void ThreeBoxes_HoldStill_WhenStackedOnAFloor()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        float[] heights = { 0.5f, 0.5f, 0.5f };
        CartoonWorld w = Stack(new[] { box, box, box }, heights, out BodyId[] bodies);
        AssertHoldsStill(w, bodies, heights);
    }

    [Test]
    [Explicit("Open defect (docs/reliability.md): a body landing on another body with almost no speed plays a full squash with gravity off and floats; stacks do not settle")]
    public void SphereOnBox_HoldsStill_WhenStackedOnAFloor()
    {
        float[] heights = { 0.5f, 0.6f };
        CartoonWorld w = Stack(new[] { ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f)), ShapeDef.Sphere(0.3f) }, heights, out BodyId[] bodies);
        AssertHoldsStill(w, bodies, heights);
    }

    [Test]
    [Explicit("Open defect (docs/reliability.md): a body landing on another body with almost no speed plays a full squash with gravity off and floats; stacks do not settle")]
    public void TopBody_Falls_WhenTheBodyUnderItIsRemoved()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        CartoonWorld w = Stack(new[] { box, box }, new[] { 0.5f, 0.5f }, out BodyId[] bodies);
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest));
        float resting = w.GetPose(bodies[1]).Center.Y;
        Assert.That(resting, Is.GreaterThan(0.7f));
        w.DestroyBody(bodies[0]);
        for (int k = 0; k < 180; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetPose(bodies[1]).Center.Y, Is.EqualTo(0.25f).Within(1e-3f));
    }
}
