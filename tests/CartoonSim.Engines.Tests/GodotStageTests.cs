using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Godot;
using NUnit.Framework;

namespace CartoonSim.Engines.Tests;

/// <summary>
/// The world node's logic (<see cref="CartoonStage"/>) and the event-to-signal mapping, run without the engine: body
/// nodes are <see cref="RecordingNode"/>s, which implement the same interface the real nodes do.
/// </summary>
public class GodotStageTests
{
    private const float Tick = 1f / 60f;

    [TestCase(CartoonEventKind.Impact, CartoonSignal.Impact)]
    [TestCase(CartoonEventKind.MaxSquash, CartoonSignal.MaxSquash)]
    [TestCase(CartoonEventKind.TakeOff, CartoonSignal.TakeOff)]
    [TestCase(CartoonEventKind.CameToRest, CartoonSignal.Rest)]
    [TestCase(CartoonEventKind.WokeUp, CartoonSignal.Wake)]
    public void TryMap_GivesTheBodysSignal_ForEachSignalledEventKind(CartoonEventKind kind, CartoonSignal expected)
    {
        Assert.That(CartoonSignals.TryMap(kind, out CartoonSignal signal), Is.True);
        Assert.That(signal, Is.EqualTo(expected));
    }

    [Test]
    public void TryMap_ReturnsFalse_ForQueuedContacts()
    {
        Assert.That(CartoonSignals.TryMap(CartoonEventKind.ContactQueued, out _), Is.False);
        Assert.That(CartoonSignals.TryMap((CartoonEventKind)200, out _), Is.False);
    }

    [Test]
    public void Name_IsTheSignalDelegatesName_OnBothBodyNodes()
    {
        foreach (CartoonSignal signal in Enum.GetValues<CartoonSignal>())
        {
            string delegateName = CartoonSignals.Name(signal) + "EventHandler";
            foreach (Type node in new[] { typeof(CartoonBody3D), typeof(CartoonBody2D) })
            {
                Type? handler = node.GetNestedType(delegateName);
                Assert.That(handler, Is.Not.Null, $"{node.Name} has no [Signal] {delegateName}");
                Assert.That(handler!.IsSubclassOf(typeof(Delegate)), Is.True);
                Assert.That(handler.GetCustomAttributes(typeof(global::Godot.SignalAttribute), false), Is.Not.Empty, $"{node.Name}.{delegateName} is not a [Signal]");
            }
        }

        Assert.That(typeof(CartoonBody3D).GetNestedTypes(), Has.Exactly(Enum.GetValues<CartoonSignal>().Length).Matches<Type>(t => t!.Name.EndsWith("EventHandler", StringComparison.Ordinal)));
    }

    [Test]
    public void PhysicsTick_EmitsTheWorldsEventsAsSignalsInOrder_ForADroppedBall()
    {
        (CartoonWorld world, BodyId ball) = DroppedBall();
        (CartoonWorld reference, BodyId twin) = DroppedBall();
        var stage = new CartoonStage(world, Tick);
        var node = new RecordingNode();
        stage.Add(ball, node);

        var expected = new List<(CartoonSignal, double)>();
        for (int k = 0; k < 240; k++)
        {
            Assert.That(stage.PhysicsTick(Tick), Is.EqualTo(1), $"tick {k}");
            reference.Step(Tick);
            foreach (CartoonEvent e in reference.Events)
            {
                if (e.Body == twin && CartoonSignals.TryMap(e.Kind, out CartoonSignal s))
                {
                    expected.Add((s, e.Time));
                }
            }
        }

        Assert.That(node.Signals, Is.EqualTo(expected));
        Assert.That(node.Signals.ConvertAll(x => x.Signal), Is.SupersetOf(new[] { CartoonSignal.Impact, CartoonSignal.MaxSquash, CartoonSignal.TakeOff, CartoonSignal.Rest }));
        Assert.That(node.Signals[0].Signal, Is.EqualTo(CartoonSignal.Impact));
        Assert.That(node.Signals[^1].Signal, Is.EqualTo(CartoonSignal.Rest));
    }

    [Test]
    public void PhysicsTick_EmitsWake_WhenTheGamePushesARestingBodyBetweenTicks()
    {
        (CartoonWorld world, BodyId ball) = DroppedBall();
        var stage = new CartoonStage(world, Tick);
        var node = new RecordingNode();
        stage.Add(ball, node);
        for (int k = 0; k < 240; k++)
        {
            stage.PhysicsTick(Tick);
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        int before = node.Signals.Count;
        world.SetVelocity(ball, new Vector3(0f, 4f, 0f));
        stage.PhysicsTick(Tick);
        stage.PhysicsTick(Tick);

        Assert.That(node.Signals.GetRange(before, node.Signals.Count - before).ConvertAll(x => x.Signal), Is.EqualTo(new[] { CartoonSignal.Wake }));
    }

    [TestCase(0f)]
    [TestCase(0.3f)]
    [TestCase(1f)]
    public void Render_PosesEveryNodeAtThePhysicsFraction_WhenOneStepRunsPerTick(float fraction)
    {
        (CartoonWorld world, BodyId ball) = DroppedBall();
        BodyId other = world.CreateBody(new BodyDef { Position = new Vector3(3f, 2f, 0f), Velocity = new Vector3(1f, 5f, 0f) });
        var stage = new CartoonStage(world, Tick);
        var ballNode = new RecordingNode();
        var otherNode = new RecordingNode();
        stage.Add(ball, ballNode);
        stage.Add(other, otherNode);
        for (int k = 0; k < 10; k++)
        {
            stage.PhysicsTick(Tick);
        }

        double time = stage.Render(fraction);

        Assert.That(stage.RenderAlpha(fraction), Is.EqualTo(fraction).Within(1e-4f));
        Assert.That(time, Is.EqualTo(world.TimeAt(fraction)).Within(1e-6));
        Samples.AssertClose(ballNode.Pose.Matrix, world.GetPose(ball, time).Matrix, "ball");
        Samples.AssertClose(otherNode.Pose.Matrix, world.GetPose(other, time).Matrix, "other");
    }

    [Test]
    public void RenderAlpha_AddsTheLeftOverTime_WhenTicksAreShorterThanTheStep()
    {
        var world = new CartoonWorld();
        var stage = new CartoonStage(world, stepSeconds: 2f * Tick);

        Assert.That(stage.PhysicsTick(Tick), Is.Zero);
        Assert.That(stage.RenderAlpha(0f), Is.EqualTo(0.5f).Within(1e-4f));
        Assert.That(stage.RenderAlpha(1f), Is.EqualTo(1f).Within(1e-4f));
        Assert.That(stage.PhysicsTick(Tick), Is.EqualTo(1));
        Assert.That(stage.RenderAlpha(0.5f), Is.EqualTo(0.25f).Within(1e-4f));
    }

    [Test]
    public void Render_NeverGoesBackInTime_AcrossTicksAndFractions()
    {
        (CartoonWorld world, BodyId ball) = DroppedBall();
        var stage = new CartoonStage(world, stepSeconds: 1f / 90f);
        stage.Add(ball, new RecordingNode());
        double last = double.MinValue;
        for (int k = 0; k < 120; k++)
        {
            stage.PhysicsTick(Tick);
            foreach (float f in new[] { 0f, 0.25f, 0.5f, 0.99f })
            {
                double t = stage.Render(f);
                Assert.That(t, Is.GreaterThanOrEqualTo(last - 1e-9), $"tick {k}, fraction {f}");
                last = t;
            }
        }
    }

    [Test]
    public void Add_PosesTheNodeAtOnce_AndRejectsDuplicatesAndDeadBodies()
    {
        (CartoonWorld world, BodyId ball) = DroppedBall();
        var stage = new CartoonStage(world, Tick);
        var node = new RecordingNode();
        stage.Add(ball, node);

        Samples.AssertClose(node.Pose.Matrix, world.GetPose(ball).Matrix, "pose at Add");
        Assert.Throws<ArgumentException>(() => stage.Add(ball, new RecordingNode()));
        BodyId dead = world.CreateBody(new BodyDef());
        world.DestroyBody(dead);
        Assert.Throws<ArgumentException>(() => stage.Add(dead, new RecordingNode()));
        Assert.That(stage.Count, Is.EqualTo(1));
    }

    [Test]
    public void Render_LeavesNodesAlone_WhenTheirBodyWasRemovedOrDestroyed()
    {
        (CartoonWorld world, BodyId ball) = DroppedBall();
        BodyId other = world.CreateBody(new BodyDef { Position = new Vector3(3f, 2f, 0f) });
        var stage = new CartoonStage(world, Tick);
        var ballNode = new RecordingNode();
        var otherNode = new RecordingNode();
        stage.Add(ball, ballNode);
        stage.Add(other, otherNode);

        Assert.That(stage.Remove(other), Is.True);
        Assert.That(stage.Remove(other), Is.False);
        world.DestroyBody(ball);
        stage.PhysicsTick(Tick);
        stage.Render(0.5f);

        Assert.That(ballNode.Poses, Is.EqualTo(1), "destroyed: only the pose at Add");
        Assert.That(otherNode.Poses, Is.EqualTo(1), "removed: only the pose at Add");
        Assert.That(stage.Contains(ball), Is.True);
        Assert.That(stage.Contains(other), Is.False);
    }

    private static (CartoonWorld World, BodyId Ball) DroppedBall()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 1.5f, 0f), Style = CartoonStyle.Figure1.WithRestitution(0.3f) });
        return (world, ball);
    }

    private sealed class RecordingNode : ICartoonBodyNode
    {
        public List<(CartoonSignal Signal, double Time)> Signals { get; } = new();

        public BodyPose Pose { get; private set; }

        public int Poses { get; private set; }

        public void ApplyPose(in BodyPose pose)
        {
            Pose = pose;
            Poses++;
        }

        public void EmitCartoonSignal(CartoonSignal signal, in CartoonEvent e) => Signals.Add((signal, e.Time));
    }
}
