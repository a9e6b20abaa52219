using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Modes;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class CollidersTests
{
    private static readonly CartoonStyle Bouncy = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);

    [Test]
    public void ClosedBox_KeepsBodyInside_For100000FramesOfRandomThrows()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        const float Half = 2f;
        const float Wall = 0.05f;
        // Six thin box walls (5 cm) around a 4 m cube: the hard case for tunnelling, unlike half-spaces.
        for (int axis = 0; axis < 3; axis++)
        {
            for (int side = -1; side <= 1; side += 2)
            {
                Vector3 center = Vector3.Zero;
                center[axis] = side * (Half + Wall);
                Vector3 half = new(Half + 2f * Wall);
                half[axis] = Wall;
                world.AddCollider(ColliderDef.Box(center, half));
            }
        }

        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Style = Bouncy });
        var random = new Random(12345);
        float limit = Half + 1e-3f;
        for (int frame = 0; frame < 100_000; frame++)
        {
            if (frame % 97 == 0 && world.GetMode(ball) != BodyMode.Collision)
            {
                world.SetVelocity(ball, new Vector3(random.NextSingle() * 2f - 1f, random.NextSingle() * 2f - 1f, random.NextSingle() * 2f - 1f) * 60f);
            }

            world.Step(1f / 60f);
            Vector3 c = world.GetPose(ball).Center;
            if (MathF.Abs(c.X) > limit || MathF.Abs(c.Y) > limit || MathF.Abs(c.Z) > limit)
            {
                Assert.Fail($"left the box at frame {frame}: {c}");
            }
        }

        Assert.That(world.StepCount, Is.EqualTo(100_000));
    }

    [Test]
    public void KinematicPaddle_AddsItsVelocity_ToTheBounce()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        ColliderDef def = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(2f, 0.25f, 2f));
        def.IsKinematic = true;
        ColliderId paddle = world.AddCollider(def);
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 2f, 0f), Velocity = new Vector3(0f, -2f, 0f), Style = Bouncy });
        Vector3 paddlePos = new(0f, -0.25f, 0f);
        float vOut = float.NaN;
        for (int k = 0; k < 240 && float.IsNaN(vOut); k++)
        {
            paddlePos += new Vector3(0f, 3f / 240f, 0f);
            world.MoveKinematic(paddle, paddlePos);
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    // Relative approach speed: 2 + 3 = 5 m/s.
                    Assert.That(e.Speed, Is.EqualTo(5f).Within(1e-3f));
                    Assert.That(e.Collider, Is.EqualTo(paddle));
                }

                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    vOut = world.GetMotion(ball).Velocity.Y;
                }
            }
        }

        // v_out = v_paddle + r * relative speed = 3 + 5 = 8 m/s.
        Assert.That(vOut, Is.EqualTo(8f).Within(1e-3f));
    }

    [Test]
    public void RemovingHitCollider_WhileReadingEvents_IsSafe_AndBodyFinishesItsCollision()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        ColliderId block = world.AddCollider(ColliderDef.Box(new Vector3(3f, 0f, 0f), new Vector3(0.5f, 0.25f, 0.5f)));
        ColliderId far = world.AddCollider(ColliderDef.Box(new Vector3(-6f, 0f, 0f), new Vector3(0.5f, 3f, 3f)));
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Velocity = new Vector3(10f, 0f, 0f), Style = Bouncy });
        bool removed = false;
        int farImpacts = 0;
        for (int k = 0; k < 240; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Collider == block)
                {
                    world.RemoveCollider(e.Collider);
                    removed = true;
                }

                farImpacts += e.Kind == CartoonEventKind.Impact && e.Collider == far ? 1 : 0;
            }
        }

        Assert.That(removed, Is.True);
        Assert.That(world.IsValid(block), Is.False);
        Assert.That(world.ColliderCount, Is.EqualTo(1));
        Assert.That(farImpacts, Is.GreaterThanOrEqualTo(1), "after its collision with the removed block the ball flew back and hit the far wall");
        Assert.That(() => world.RemoveCollider(block), Throws.ArgumentException.With.Message.Contains("stale"));
    }

    [Test]
    public void AddingColliderDuringFlight_IsHitInTheSameWay()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        BodyId ball = world.CreateBody(new BodyDef { Velocity = new Vector3(5f, 0f, 0f), Style = Bouncy });
        world.Step(0.5f);
        world.AddCollider(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0f, -1f, -1f), new Vector3(0f, 1f, -1f), new Vector3(0f, -1f, 1f), new Vector3(0f, 1f, 1f), new Vector3(0.5f, 0f, 0f),
        }, new Vector3(5f, 0f, 0f), Quaternion.Identity));
        bool hit = false;
        for (int k = 0; k < 60 && !hit; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events) hit |= e.Kind == CartoonEventKind.Impact;
        }

        Assert.That(hit, Is.True);
        Assert.That(world.GetPose(ball).Center.X, Is.LessThan(5f - 0.49f));
    }

    [Test]
    public void MovingPaddle_WakesRestingBody_AndHitsIt()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 0.6f, 0f), Style = CartoonStyle.Figure1 });
        for (int k = 0; k < 600 && world.GetMode(ball) != BodyMode.Rest; k++)
        {
            world.Step(1f / 60f);
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        ColliderDef def = ColliderDef.Box(new Vector3(-3f, 0.5f, 0f), new Vector3(0.25f, 0.5f, 1f));
        def.IsKinematic = true;
        ColliderId pusher = world.AddCollider(def);
        var position = new Vector3(-3f, 0.5f, 0f);
        bool woke = false, hit = false;
        for (int k = 0; k < 120 && !hit; k++)
        {
            position.X += 4f / 60f;
            world.MoveKinematic(pusher, position);
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                woke |= e.Kind == CartoonEventKind.WokeUp && e.Collider == pusher;
                hit |= e.Kind == CartoonEventKind.Impact && e.Collider == pusher;
            }
        }

        Assert.That(woke && hit, Is.True);
        while (world.GetMode(ball) == BodyMode.Collision)
        {
            position.X += 4f / 60f;
            world.MoveKinematic(pusher, position);
            world.Step(1f / 60f);
        }

        // Pushed at 4 m/s by a face with normal +x: v_out = 4 + r * 4 = 6 m/s along x.
        Assert.That(world.GetMotion(ball).Velocity.X, Is.EqualTo(6f).Within(0.05f));
    }

    [Test]
    public void MoveKinematic_Throws_ForStaticCollider()
    {
        var world = new CartoonWorld();
        ColliderId wall = world.AddCollider(ColliderDef.Box(Vector3.Zero, Vector3.One));
        Assert.That(() => world.MoveKinematic(wall, Vector3.One), Throws.ArgumentException.With.Property("ParamName").EqualTo("collider"));
        Assert.That(world.GetColliderPosition(wall), Is.EqualTo(Vector3.Zero));
    }
}
