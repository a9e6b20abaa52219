using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>The paper's Figure 1: a 0.5 m ball dropped from 10 m onto a floor with r 0.5, s_max 2, s_min 0.5, k_str 0.1, k_sq 1.</summary>
public class Figure1Tests
{
    private const float Radius = 0.5f;
    private const float Height = 10f;

    private static (CartoonWorld World, BodyId Ball, ColliderId Floor) Scene()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId floor = world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(Radius),
            Position = new Vector3(0f, Height + Radius, 0f),
            Style = CartoonStyle.Figure1,
        });
        return (world, ball, floor);
    }

    private static float LowestPoint(BodyPose pose)
    {
        // Lowest point of the ellipsoid: c.y - sqrt(sum_i (r * scale_i * (R e_i).y)^2).
        Vector3 scale = pose.Scale * Radius;
        Vector3 ax = Vector3.Transform(Vector3.UnitX, pose.Orientation) * scale.X;
        Vector3 ay = Vector3.Transform(Vector3.UnitY, pose.Orientation) * scale.Y;
        Vector3 az = Vector3.Transform(Vector3.UnitZ, pose.Orientation) * scale.Z;
        return pose.Center.Y - MathF.Sqrt(ax.Y * ax.Y + ay.Y * ay.Y + az.Y * az.Y);
    }

    [Test]
    public void TryGetCollision_GivesDefault_AfterTheCollisionEnds()
    {
        var (world, ball, _) = Scene();
        while (world.GetMode(ball) != BodyMode.Collision)
        {
            world.Step(1f / 60f);
        }

        Assert.That(world.TryGetCollision(ball, out CollisionInterpolation during), Is.True);
        Assert.That(during.TimeMid, Is.GreaterThan(0f));
        while (world.GetMode(ball) == BodyMode.Collision)
        {
            world.Step(1f / 60f);
        }

        // The ended collision's record is not state any more (a snapshot does not keep it): nothing is reported from it.
        Assert.That(world.TryGetCollision(ball, out CollisionInterpolation after), Is.False);
        Assert.That(after, Is.EqualTo(default(CollisionInterpolation)));
    }

    [Test]
    public void Impact_HasFreeFallSpeed_AndStretch()
    {
        var (world, ball, _) = Scene();
        CartoonEvent? impact = null;
        for (int k = 0; k < 120 && impact is null; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impact = e;
                }
            }
        }

        Assert.That(impact, Is.Not.Null);
        // The stretched ball touches when 10.5 - g t^2 / 2 = 0.5 s(g t): solved by hand (bisection) t = 1.40699 s,
        // |v| = g t = 13.8026 m/s (free fall of 9.71 m: the stretch reaches down 0.29 m further than the round ball).
        Assert.That(impact!.Value.Time, Is.EqualTo(1.40699).Within(1e-4));
        Assert.That(impact.Value.Speed, Is.EqualTo(13.8026f).Within(2e-3f));
        Assert.That(impact.Value.Speed, Is.EqualTo(9.81f * (float)impact.Value.Time).Within(1e-3f), "impact speed is free-fall speed");
        Assert.That(impact.Value.Normal, Is.EqualTo(Vector3.UnitY));
        Assert.That(world.TryGetCollision(ball, out CollisionInterpolation c), Is.True);
        // s_in = s(13.8026) = 3.76052 / 2.38026 = 1.57988; s_mid = 1 - (1 - 0.5) * 1.57988 / 2 = 0.605031.
        Assert.That(c.StretchIn, Is.EqualTo(1.57988f).Within(2e-4f));
        Assert.That(c.StretchMid, Is.EqualTo(0.605031f).Within(2e-4f));
        // w_in = |v| / (l (s_in - s_mid)) with l = 1: 13.8026 / 0.974847 = 14.1587; t_mid = pi / (2 w_in) = 0.110942 s.
        Assert.That(c.TimeMid, Is.EqualTo(0.110942f).Within(1e-4f));
    }

    [Test]
    public void TakeOff_KeepsRestitutionTimesImpactSpeed_AndApexFallsByRSquared()
    {
        var (world, ball, _) = Scene();
        var impacts = new List<float>();
        var takeoffs = new List<float>();
        var apexes = new List<float>();
        float lastVy = 0f;
        for (int k = 0; k < 240 * 8; k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact) impacts.Add(e.Speed);
                if (e.Kind == CartoonEventKind.TakeOff) takeoffs.Add(e.Speed);
            }

            BodyMotion m = world.GetMotion(ball);
            if (world.GetMode(ball) == BodyMode.FreeSpace && lastVy > 0f && m.Velocity.Y <= 0f)
            {
                apexes.Add(m.Center.Y - Radius);
            }

            lastVy = world.GetMode(ball) == BodyMode.FreeSpace ? m.Velocity.Y : 0f;
        }

        Assert.That(takeoffs, Has.Count.GreaterThanOrEqualTo(3));
        for (int k = 0; k < 3; k++)
        {
            Assert.That(takeoffs[k], Is.EqualTo(0.5f * impacts[k]).Within(impacts[k] * 1e-3f));
        }

        // First apex: the take-off speed 7.00357 m/s lifts the centre by v^2 / 2g = 2.5 m = r^2 * 10 m (above its take-off height).
        Assert.That(apexes, Has.Count.GreaterThanOrEqualTo(2));
        Assert.That(apexes[1] / apexes[0], Is.EqualTo(0.25f).Within(0.03f));
    }

    [Test]
    public void Bounce_NeverPenetratesFloor_NorRotates_AndStretchIsContinuous()
    {
        var (world, ball, _) = Scene();
        float previousStretch = world.GetPose(ball).Stretch;
        float maxJump = 0f;
        float lowest = float.MaxValue;
        for (int k = 0; k < 600 * 6; k++)
        {
            world.Step(1f / 600f);
            BodyPose pose = world.GetPose(ball);
            lowest = MathF.Min(lowest, LowestPoint(pose));
            Assert.That(MathF.Abs(pose.PrincipalAxis.Y), Is.EqualTo(1f).Within(1e-4f), "a vertical bounce does not rotate");
            Assert.That(pose.Scale.X * pose.Scale.Y * pose.Scale.Z, Is.EqualTo(1f).Within(1e-5f));
            maxJump = MathF.Max(maxJump, MathF.Abs(pose.Stretch - previousStretch));
            previousStretch = pose.Stretch;
        }

        Assert.That(lowest, Is.GreaterThan(-1e-4f));
        // At 600 Hz the fastest change (squash start, ds/dt = k_sq |v| / l = 14 /s) moves s by 0.023 per step: no jump.
        Assert.That(maxJump, Is.LessThan(0.03f));
    }

    [Test]
    public void Ball_ComesToRest_AfterFiniteBounces()
    {
        var (world, ball, _) = Scene();
        int impacts = 0;
        bool rested = false;
        for (int k = 0; k < 60 * 20 && !rested; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
                rested |= e.Kind == CartoonEventKind.CameToRest;
            }
        }

        Assert.That(rested, Is.True);
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        Assert.That(impacts, Is.InRange(3, 30));
        BodyPose pose = world.GetPose(ball);
        Assert.That(pose.Stretch, Is.EqualTo(1f).Within(1e-4f));
        Assert.That(pose.Center.Y, Is.EqualTo(Radius).Within(1e-4f));

        // It holds still, and is not re-squashed frame after frame.
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
            Assert.That(world.Events.Length, Is.EqualTo(0));
        }

        Assert.That(world.GetPose(ball).Center.Y, Is.EqualTo(Radius).Within(1e-4f));
    }

    [Test]
    public void RestingBall_Wakes_WhenGameSetsVelocity()
    {
        var (world, ball, _) = Scene();
        for (int k = 0; k < 60 * 20 && world.GetMode(ball) != BodyMode.Rest; k++)
        {
            world.Step(1f / 60f);
        }

        world.SetVelocity(ball, new Vector3(0f, 5f, 0f));
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        world.Step(0.1f);
        // The wake raised between steps is delivered first in the next step's events, exactly once.
        CartoonEvent[] events = world.Events.ToArray();
        Assert.That(Array.FindAll(events, e => e.Kind == CartoonEventKind.WokeUp), Has.Length.EqualTo(1));
        Assert.That(events[0].Kind, Is.EqualTo(CartoonEventKind.WokeUp));
        Assert.That(world.GetMotion(ball).Center.Y, Is.GreaterThan(Radius + 0.4f));
        world.Step(0.1f);
        Assert.That(Array.FindAll(world.Events.ToArray(), e => e.Kind == CartoonEventKind.WokeUp), Is.Empty);
    }

    [Test]
    public void Collision_FarPointSpeed_IsContinuous_WhenSquashRateIsOne()
    {
        // Paper §3.4: w_in is chosen so the far point's speed l ds/dt equals |v_in| when the collision takes over.
        var (world, ball, _) = Scene();
        while (world.GetMode(ball) != BodyMode.Collision)
        {
            world.Step(1f / 1000f);
        }

        Assert.That(world.TryGetCollision(ball, out CollisionInterpolation c), Is.True);
        float l = 2f * Radius;
        float dsdt = -(c.StretchIn - c.StretchMid) * c.OmegaIn;
        Assert.That(-l * dsdt, Is.EqualTo(13.8026f).Within(0.01f));
        // And at take-off: l ds/dt = |v_out| = r |v_in|.
        float dsdtOut = (c.StretchOut - c.StretchMid) * c.OmegaOut;
        Assert.That(l * dsdtOut, Is.EqualTo(c.VelocityOut.Length()).Within(1e-3f));
    }
}
