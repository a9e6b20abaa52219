using System;
using System.Collections.Generic;

namespace CartoonSim.Godot;

/// <summary>
/// What a world node does, without the node: steps a <see cref="CartoonWorld"/> at a fixed rate from Godot's physics
/// tick, routes each step's events to the body nodes as signals, and poses the body nodes at the render instant.
/// <see cref="CartoonWorld3D"/> and <see cref="CartoonWorld2D"/> are thin shells over it; it runs without the engine.
/// </summary>
public sealed class CartoonStage
{
    private readonly Dictionary<BodyId, ICartoonBodyNode> _nodes = new();
    private readonly List<BodyId> _order = new();
    private double _lastTick;
    private long _routedStep = -1;
    private int _routedCount;

    /// <summary>Creates a stage stepping <paramref name="world"/> every <paramref name="stepSeconds"/> (usually Godot's physics tick, 1 / physics_ticks_per_second).</summary>
    /// <exception cref="ArgumentOutOfRangeException">The step or the step cap is out of range (see <see cref="FixedStepper"/>).</exception>
    public CartoonStage(CartoonWorld world, float stepSeconds, int maxStepsPerTick = 8)
    {
        Stepper = new FixedStepper(world, stepSeconds, maxStepsPerTick);
        Stepper.Stepped += RouteEvents;
        _lastTick = stepSeconds;
    }

    /// <summary>The world being stepped.</summary>
    public CartoonWorld World => Stepper.World;

    /// <summary>The fixed-step accumulator fed by <see cref="PhysicsTick"/>.</summary>
    public FixedStepper Stepper { get; }

    /// <summary>Number of body nodes.</summary>
    public int Count => _order.Count;

    /// <summary>Drives <paramref name="node"/> from <paramref name="body"/>; the node is posed at once at the body's current pose.</summary>
    /// <exception cref="ArgumentException"><paramref name="body"/> is not a live body of <see cref="World"/>, or already has a node.</exception>
    public void Add(BodyId body, ICartoonBodyNode node)
    {
        ArgumentNullException.ThrowIfNull(node);
        if (!World.IsValid(body))
        {
            throw new ArgumentException($"{body} is not a live body of this world.", nameof(body));
        }

        if (!_nodes.TryAdd(body, node))
        {
            throw new ArgumentException($"{body} already has a node.", nameof(body));
        }

        _order.Add(body);
        node.ApplyPose(World.GetPose(body));
    }

    /// <summary>Stops driving the node of <paramref name="body"/> (the body stays in the world).</summary>
    /// <returns>False if the body had no node.</returns>
    public bool Remove(BodyId body)
    {
        if (!_nodes.Remove(body))
        {
            return false;
        }

        _order.Remove(body);
        return true;
    }

    /// <summary>True when <paramref name="body"/> has a node.</summary>
    public bool Contains(BodyId body) => _nodes.ContainsKey(body);

    /// <summary>
    /// Call from <c>_PhysicsProcess(delta)</c>: first emits the events the game's own calls made since the last step
    /// (a wake by <see cref="CartoonWorld.SetVelocity"/>), then takes every whole step <paramref name="delta"/> completes
    /// and emits each step's events as signals on the body nodes, in time order per body.
    /// </summary>
    /// <returns>The number of world steps taken.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="delta"/> is negative or not finite.</exception>
    public int PhysicsTick(double delta)
    {
        RouteEvents(World);
        int steps = Stepper.Advance(delta);
        _lastTick = delta;
        return steps;
    }

    /// <summary>
    /// The fraction of the last world step to render at, given Godot's <c>Engine.GetPhysicsInterpolationFraction()</c>:
    /// the stepper's left-over time plus that fraction of the last physics tick, over one step, clamped to [0, 1]. With
    /// one world step per tick this is the physics fraction itself.
    /// </summary>
    public float RenderAlpha(float physicsFraction)
    {
        double f = Math.Clamp((double)physicsFraction, 0.0, 1.0);
        return (float)Math.Clamp((Stepper.Accumulated + (f * _lastTick)) / Stepper.StepSeconds, 0.0, 1.0);
    }

    /// <summary>
    /// Call from <c>_Process</c> with <c>(float)Engine.GetPhysicsInterpolationFraction()</c>: poses every node at
    /// <c>World.TimeAt(RenderAlpha(physicsFraction))</c>. Nodes of bodies destroyed in the world keep their last pose.
    /// </summary>
    /// <returns>The world time rendered.</returns>
    public double Render(float physicsFraction)
    {
        double time = World.TimeAt(RenderAlpha(physicsFraction));
        foreach (BodyId body in _order)
        {
            if (World.IsValid(body))
            {
                _nodes[body].ApplyPose(World.GetPose(body, time));
            }
        }

        return time;
    }

    /// <summary>Emits the events in <see cref="CartoonWorld.Events"/> not emitted yet (all of them after a new step).</summary>
    private void RouteEvents(CartoonWorld world)
    {
        ReadOnlySpan<CartoonEvent> events = world.Events;
        int from = world.StepCount == _routedStep ? _routedCount : 0;
        _routedStep = world.StepCount;
        _routedCount = events.Length;
        for (int i = from; i < events.Length; i++)
        {
            ref readonly CartoonEvent e = ref events[i];
            if (CartoonSignals.TryMap(e.Kind, out CartoonSignal signal) && _nodes.TryGetValue(e.Body, out ICartoonBodyNode? node))
            {
                node.EmitCartoonSignal(signal, e);
            }
        }
    }
}
