using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// The scene of the crowd and ball-pit regressions where a resting body is freed by two hits that graze the floor: a
/// stretchy ball (r = 0.15 m) at rest on the floor, and two balls created 1 cm into it from above its level (centre
/// lines tilted asin(0.05) = 2.9 degrees up, the second also turned 31 degrees round), moving at 8 m/s along x.
/// </summary>
internal static class GrazedRestingBall
{
    /// <summary>Builds the scene with an event budget of <paramref name="maxEventsPerBodyPerStep"/> a body a step, before its step: the floor and the resting ball.</summary>
    public static CartoonWorld Build(int maxEventsPerBodyPerStep, out ColliderId floor, out BodyId rest)
    {
        const float r = 0.15f;
        const float sin = 0.05f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true, EventCapacity = 4096, MaxEventsPerBodyPerStep = maxEventsPerBodyPerStep });
        floor = w.AddCollider(ColliderDef.Floor());
        rest = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r, 0f), Style = CartoonStyle.Figure1 });
        for (int step = 0; step < 60 && w.GetMode(rest) != BodyMode.Rest; step++)
        {
            w.Step(1f / 60f);
        }

        Assert.That(w.GetMode(rest), Is.EqualTo(BodyMode.Rest), "the ball rests on the floor before the others are placed");
        float d = 2f * r - 0.01f;
        float cos = MathF.Sqrt(1f - sin * sin);
        Vector3 c = w.GetPose(rest).Center;
        var velocity = new Vector3(8f, 0f, 0f);
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = c + new Vector3(-d * cos, d * sin, 0f), Velocity = velocity, Style = CartoonStyle.Figure1 });
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = c + d * Vector3.Normalize(new Vector3(-cos, sin, 0.6f)), Velocity = velocity, Style = CartoonStyle.Figure1 });
        return w;
    }
}
