using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

public class StiffSoftAndDegenerateTests
{
    private static (float MinS, float MaxS, double ContactTime, float MinGap) Drop(CartoonStyle style, float seconds = 6f)
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId body = world.CreateBody(new BodyDef { Shape = ShapeDef.Cylinder(0.4f, 0.6f), Position = new Vector3(0f, 10.6f, 0f), Style = style });
        float minS = float.MaxValue, maxS = 0f, minGap = float.MaxValue;
        double contact = -1, firstImpact = -1;
        for (int k = 0; k < seconds * 600; k++)
        {
            world.Step(1f / 600f);
            BodyPose pose = world.GetPose(body);
            minS = MathF.Min(minS, pose.Stretch);
            maxS = MathF.Max(maxS, pose.Stretch);
            minGap = MathF.Min(minGap, Probe.PlaneGap(world, body, Vector3.UnitY, Vector3.Zero));
            Assert.That(Probe.Determinant(pose), Is.EqualTo(1f).Within(1e-5f));
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && firstImpact < 0) firstImpact = e.Time;
                if ((e.Kind == CartoonEventKind.TakeOff || e.Kind == CartoonEventKind.CameToRest) && contact < 0) contact = e.Time - firstImpact;
            }
        }

        return (minS, maxS, contact, minGap);
    }

    [Test]
    public void Figure2_StiffCylinder_StaysWithinItsLimits()
    {
        var r = Drop(CartoonStyle.Stiff);
        Assert.That(r.MinS, Is.GreaterThanOrEqualTo(0.7f - 1e-5f));
        Assert.That(r.MaxS, Is.LessThanOrEqualTo(1.5f));
        Assert.That(r.MinGap, Is.GreaterThan(-1e-4f));
    }

    [Test]
    public void Figure3_SoftCylinder_SquashesDeeper_AndLastsLonger_ThanStiff()
    {
        var stiff = Drop(CartoonStyle.Stiff);
        var soft = Drop(CartoonStyle.Soft);
        Assert.That(soft.MinS, Is.GreaterThanOrEqualTo(0.2f - 1e-5f));
        Assert.That(soft.MaxS, Is.LessThanOrEqualTo(2.0f));
        Assert.That(soft.MinS, Is.LessThan(stiff.MinS - 0.2f));
        Assert.That(soft.ContactTime, Is.GreaterThan(stiff.ContactTime));
        Assert.That(soft.MinGap, Is.GreaterThan(-1e-4f));
    }

    [Test]
    public void Interpolation_HasNoSquash_WhenMinSquashIsOne()
    {
        var style = new CartoonStyle(0.5f, 1f, 1f, 0f, 1f, 0.5f);
        CollisionInterpolation c = CollisionInterpolation.Compute(new Vector3(0f, -10f, 0f), Vector3.UnitY, 1f, 1f, style, toRest: false);
        Assert.That(c.StretchMid, Is.EqualTo(1f));
        Assert.That(c.TimeOut, Is.EqualTo(0f), "nothing to interpolate: an instant bounce");
        Assert.That(c.StretchAt(0.01f), Is.EqualTo(1f));
        Assert.That(float.IsFinite(c.OmegaIn) && float.IsFinite(c.OmegaOut), Is.True);
        Assert.That(c.VelocityOut, Is.EqualTo(new Vector3(0f, 5f, 0f)));
    }

    [Test]
    public void Interpolation_UsesIncomingRate_WhenOutgoingSpeedIsZero()
    {
        // Rest: v_out = 0, s_out = 1; t_stretch = pi l (1 - s_mid) / (2 k_sq |v_in|).
        CollisionInterpolation c = CollisionInterpolation.Compute(new Vector3(0f, -2f, 0f), Vector3.UnitY, 1.1f, 1f, CartoonStyle.Figure1, toRest: true);
        float sMid = 1f - 0.5f * 1.1f / 2f;
        Assert.That(c.VelocityOut, Is.EqualTo(Vector3.Zero));
        Assert.That(c.StretchOut, Is.EqualTo(1f));
        Assert.That(c.TimeOut - c.TimeMid, Is.EqualTo(MathF.PI * (1f - sMid) / (2f * 2f)).Within(1e-6f));
        Assert.That(c.StretchAt(c.TimeOut), Is.EqualTo(1f));
    }

    [Test]
    public void Interpolation_IsContinuous_AtBothEnds_AndAtMidpoint()
    {
        CollisionInterpolation c = CollisionInterpolation.Compute(new Vector3(3f, -12f, 0f), Vector3.UnitY, 1.5f, 1f, CartoonStyle.Figure1, toRest: false);
        Assert.That(c.StretchAt(0f), Is.EqualTo(1.5f));
        Assert.That(c.StretchAt(c.TimeMid), Is.EqualTo(c.StretchMid).Within(1e-5f));
        Assert.That(c.StretchAt(c.TimeMid + 1e-5f), Is.EqualTo(c.StretchMid).Within(1e-4f));
        Assert.That(c.StretchAt(c.TimeOut - 1e-6f), Is.EqualTo(c.StretchOut).Within(1e-4f));
        // s_out = s(|v_out|) with v_out = (3, 6, 0): |v| = 6.7082, s = (1.34164 + 1) / (0.67082 + 1) = 1.40148.
        Assert.That(c.StretchOut, Is.EqualTo(1.40148f).Within(1e-4f));
    }

    [Test]
    public void Interpolation_ClampsDuration_WhenImpactSpeedIsTiny()
    {
        CollisionInterpolation c = CollisionInterpolation.Compute(new Vector3(0f, -1e-6f, 0f), Vector3.UnitY, 1f, 1f, CartoonStyle.Figure1, toRest: true);
        Assert.That(c.TimeMid, Is.LessThanOrEqualTo(CartoonStyle.Figure1.MaxPhaseDuration));
        Assert.That(float.IsFinite(c.TimeOut), Is.True);
    }

    [Test]
    public void GrazingHit_DoesNotBlowUp_AndKeepsBodyAboveFloor()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 0.5001f, 0f), Velocity = new Vector3(20f, -0.01f, 0f), Style = CartoonStyle.Figure1.WithRestitution(0f).WithRestSpeed(0f) });
        for (int k = 0; k < 240; k++)
        {
            world.Step(1f / 120f);
            BodyPose pose = world.GetPose(ball);
            Assert.That(float.IsFinite(pose.Center.X) && float.IsFinite(pose.Stretch), Is.True);
            Assert.That(Probe.PlaneGap(world, ball, Vector3.UnitY, Vector3.Zero), Is.GreaterThan(-1e-4f));
        }
    }

    [Test]
    public void ZeroRestitution_BringsBodyToRest_WithoutEndlessImpacts()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 3f, 0f), Style = CartoonStyle.Figure1.WithRestitution(0f) });
        int impacts = 0;
        for (int k = 0; k < 240; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events) impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        Assert.That(impacts, Is.EqualTo(1), "with r = 0 the first impact already rests");
        BodyPose pose = world.GetPose(ball);
        Assert.That(float.IsFinite(pose.Orientation.X) && float.IsFinite(pose.Center.Y), Is.True);
        Assert.That(MathF.Abs(pose.PrincipalAxis.Y), Is.EqualTo(1f).Within(1e-4f), "a vertical drop does not turn, even with nothing left to bounce");
    }
}
