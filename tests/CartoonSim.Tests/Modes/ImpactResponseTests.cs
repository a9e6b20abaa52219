using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

public class ImpactResponseTests
{
    private sealed class Steer : IImpactResponse
    {
        public Vector3 Out;
        public int Calls;
        public Action<CartoonWorld>? Inside;

        public void OnImpact(CartoonWorld world, in CartoonEvent impact, int worker, ref Vector3 velocityOut)
        {
            Calls++;
            Inside?.Invoke(world);
            velocityOut = Out;
        }
    }

    private static (CartoonWorld, BodyId) Drop()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        return (world, world.CreateBody(new BodyDef { Position = new Vector3(0f, 3f, 0f), Style = CartoonStyle.Figure1 }));
    }

    [Test]
    public void ImpactResponse_SetsOutgoingVelocity_AndTurnsTheBodyOntoIt()
    {
        var (world, ball) = Drop();
        var steer = new Steer { Out = new Vector3(3f, 4f, 0f) };
        world.ImpactResponse = steer;
        Assert.That(world.TryGetCollision(ball, out _), Is.False);
        while (world.GetMode(ball) != BodyMode.Collision)
        {
            world.Step(1f / 120f);
        }

        Assert.That(world.TryGetCollision(ball, out var c), Is.True);
        Assert.That(c.VelocityOut, Is.EqualTo(new Vector3(3f, 4f, 0f)));
        while (world.GetMode(ball) == BodyMode.Collision)
        {
            world.Step(1f / 120f);
        }

        BodyDeformation d = world.GetDeformation(ball);
        Vector3 v = world.GetMotion(ball).Velocity;
        Assert.That(v.X, Is.EqualTo(3f).Within(1e-4f));
        Assert.That(Vector3.Dot(d.PrincipalAxis * d.ForwardSign, Vector3.Normalize(v)), Is.GreaterThan(0.999f));
        Assert.That(steer.Calls, Is.EqualTo(1));
    }

    [Test]
    public void ImpactResponse_IsIgnored_WhenVelocityWouldEnterTheSurface()
    {
        var (world, ball) = Drop();
        world.ImpactResponse = new Steer { Out = new Vector3(1f, -2f, 0f) };
        while (world.GetMode(ball) != BodyMode.Collision)
        {
            world.Step(1f / 120f);
        }

        world.TryGetCollision(ball, out var c);
        Assert.That(c.VelocityOut.Y, Is.GreaterThan(0f), "the default v_t - r v_n is kept");
        Assert.That(c.VelocityOut.X, Is.EqualTo(0f));
    }

    [Test]
    public void ChangingTheWorldFromTheResponse_Throws_AfterACompleteStep()
    {
        var (world, ball) = Drop();
        world.ImpactResponse = new Steer { Out = new Vector3(0f, 3f, 0f), Inside = w => w.CreateBody(new BodyDef()) };
        AggregateException? error = null;
        double before = 0;
        for (int k = 0; k < 240 && error is null; k++)
        {
            before = world.Time;
            try
            {
                world.Step(1f / 60f);
            }
            catch (AggregateException e)
            {
                error = e;
            }
        }

        Assert.That(error, Is.Not.Null);
        Assert.That(error!.InnerExceptions, Has.Count.EqualTo(1));
        Assert.That(error.InnerException, Is.TypeOf<InvalidOperationException>().With.Message.Contains("CreateBody"));
        Assert.That(world.Time, Is.EqualTo(before + 1f / 60f).Within(1e-9), "the step completed");
        Assert.That(world.BodyCount, Is.EqualTo(1));
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Collision));
    }
}
