using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A pair contact whose bodies its push leaves clear of the contact skin (docs/model.md, "Decision (a pair contact left
/// apart)"): no more than the push floor is added to outrun a pose that turns at once.
/// </summary>
public sealed class PairContactApartTests
{
    private const float Dt = 1f / 60f;

    [TestCase(-0.15f)]
    [TestCase(-0.24f)]
    public void PairContact_GivesNoLaunch_WhenTheFreedPoseTurnsClearOfABodyAtRest(float offset)
    {
        // A 0.41 x 0.51 m box lying (its axis along x) created 3.5 cm into the top of a 0.53 m box at rest on the floor,
        // offset back along x, drifting at (-0.0063, 0.0024) m/s (StackProperties seed 0000c3-Xy0Zt at 0.542 s). The
        // pair contact gives it the push floor (0.05 m/s up); its free pose turns onto that velocity at once, upright,
        // 0.41 m tall instead of 0.51, and stands clear of the box below. Bound by hand: the contact gives at most
        // 1.01 x 0.05 + 1e-4 = 0.0506 m/s, each of the four passes on a pair left clear at most 0.05 m/s more, and it
        // pushes the box out of the 3.51 cm overlap, so its centre rises at most 0.0351 + 0.2506² / (2 x 9.81) =
        // 0.0383 m. Before,
        // the turn read as 5.9 m/s of closing and the opening pass threw it up at 5.9 m/s (a 1.9 m rise).
        Quaternion upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        const float H0 = 0.26622173f;
        const float H1 = 0.25497448f;
        BodyId lower = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(H0, 0.3193252f, 0.3193252f)), Position = new Vector3(0f, H0 + 1e-5f, 0f), Style = CartoonStyle.Figure1, Orientation = upright });
        for (int k = 0; k < 30; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(lower), Is.EqualTo(BodyMode.Rest), "the lower box rests on the floor");
        float top = w.GetPose(lower).Center.Y + H0;
        BodyId upper = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.20604794f, H1, H1)), Position = new Vector3(offset, top + H1 - 0.01f, 0f), Velocity = new Vector3(-0.0063f, 0.0024f, 0f), Style = CartoonStyle.Figure1 });
        float start = w.GetPose(upper).Center.Y;
        Assert.That(w.SignedDistance(lower, upper), Is.EqualTo(-0.0351f).Within(1e-3f), "created 3.5 cm in");

        float highest = start;
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
            highest = MathF.Max(highest, w.GetPose(upper).Center.Y);
        }

        Assert.That(highest - start, Is.LessThan(0.0383f), "rise of the upper box's centre");
        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), "the upper box after 2 s");
        Assert.That(w.SignedDistance(upper, lower), Is.InRange(-1e-4f, 2e-3f), "the upper box on the lower one");
    }

    [TestCase(-0.15f)]
    [TestCase(-0.24f)]
    public void PairContact_StandsTheFreedBoxUpright_WhenItsPushLeavesThePairClear(float offset)
    {
        // The box of the test above: pushed up at the push floor, its free pose turns upright at once and stands 1.5 and
        // 2.6 cm clear of the box below, so the opening passes add at most the push floor (no more than the pair left
        // apart is given: "Decision (a pair contact left apart)"). Its axis is not held there as where the passes
        // would outrun a free turn ("Decision (a free turn not outrun)"): held, it kept the part of its start turn it
        // had reached, 19.7 degrees off upright, and rested so, on one edge, its centre 7.4 cm higher than upright. By hand, it
        // falls back upright and rests on its 0.51 x 0.51 m face: its axis (local x, 0.41 m) vertical and its centre
        // 0.20604794 m above the lower box's top, within the contact skin (1e-5 m) and the 2e-3 m the test above allows.
        Quaternion upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        const float H0 = 0.26622173f;
        const float H1 = 0.25497448f;
        const float Half = 0.20604794f;
        BodyId lower = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(H0, 0.3193252f, 0.3193252f)), Position = new Vector3(0f, H0 + 1e-5f, 0f), Style = CartoonStyle.Figure1, Orientation = upright });
        for (int k = 0; k < 30; k++)
        {
            w.Step(Dt);
        }

        float top = w.GetPose(lower).Center.Y + H0;
        BodyId upper = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(Half, H1, H1)), Position = new Vector3(offset, top + H1 - 0.01f, 0f), Velocity = new Vector3(-0.0063f, 0.0024f, 0f), Style = CartoonStyle.Figure1 });
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        BodyPose pose = w.GetPose(upper);
        Vector3 axis = Vector3.Transform(Vector3.UnitX, pose.Orientation);
        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), "the upper box after 2 s");
        Assert.That(MathF.Abs(axis.Y), Is.GreaterThan(MathF.Cos(1e-3f)), $"its axis {axis} upright");
        Assert.That(pose.Center.Y - top, Is.InRange(Half, Half + 2e-3f), "its centre above the lower box's top");
    }
}
