using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Jitter2;
using CartoonSim.Shapes;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;
using Jitter2.LinearMath;
using JitterWorld = Jitter2.World;

namespace CartoonSim.JitterDemo;

/// <summary>One Jitter2 body of the scene and the cartoon body it drives.</summary>
/// <param name="Body">The Jitter2 rigid body (the physics).</param>
/// <param name="Id">Its driven cartoon body (the drawn pose).</param>
/// <param name="Shape">The rest shape drawn.</param>
/// <param name="ShapeToBody">The rest shape's turn into the Jitter2 body's frame.</param>
/// <param name="Colour">Its colour.</param>
public sealed record SceneBody(RigidBody Body, BodyId Id, ShapeDef Shape, Quaternion ShapeToBody, Vector3 Colour);

/// <summary>A static box of the scene (stairs, floor, the bin's walls).</summary>
/// <param name="Center">Centre (m).</param>
/// <param name="HalfExtents">Half extents (m).</param>
public sealed record SceneBlock(Vector3 Center, Vector3 HalfExtents);

/// <summary>
/// Jitter2 spheres, boxes and cylinders tumbling down five stairs into a box, driven into a cartoon world through a
/// <see cref="JitterBinding"/>: Jitter2 keeps the physics (restitution 0.6, friction 0.25 on the bodies, 0.4 on the stone), CartoonSim the squash and
/// stretch. The stairs, floor and walls are static Jitter2 boxes mirrored as cartoon colliders. Same seed, same run.
/// </summary>
public sealed class StairsScene : IDisposable
{
    private static readonly Vector3[] s_colours =
    [
        new(0.92f, 0.12f, 0.10f), new(0.10f, 0.45f, 0.90f), new(0.98f, 0.70f, 0.05f),
        new(0.20f, 0.70f, 0.30f), new(0.60f, 0.25f, 0.75f), new(0.95f, 0.45f, 0.15f),
    ];

    private readonly List<SceneBody> _bodies = new();
    private readonly List<SceneBlock> _blocks = new();

    /// <summary>Builds the scene with <paramref name="count"/> bodies (sphere, box, cylinder in turn) from <paramref name="seed"/>.</summary>
    public StairsScene(int count = 3, int seed = 1, CartoonStyle? style = null)
        : this(count, seed, style, drop: false)
    {
    }

    /// <summary>
    /// Builds the stairs scene, or with <paramref name="drop"/> the drop test instead: one Jitter2 ball (0.5 m, restitution
    /// 0.6) thrown sideways at 2.6 m/s from 4 m over a plain floor, like the paper's Figure 1.
    /// </summary>
    public StairsScene(int count, int seed, CartoonStyle? style, bool drop)
    {
        if (count < 1 || count > 64)
        {
            throw new ArgumentOutOfRangeException(nameof(count), count, "count must be in [1, 64].");
        }

        var gravity = new Vector3(0f, -9.81f, 0f);
        Jitter = new JitterWorld { Gravity = gravity.ToJitter() };
        Cartoon = new CartoonWorld(new WorldDef { Gravity = gravity });
        Binding = new JitterBinding(Jitter, Cartoon);
        if (drop)
        {
            Block(new Vector3(6f, -0.25f, 0f), new Vector3(8f, 0.25f, 3f));
            RigidBody ball = Jitter.CreateRigidBody();
            ball.AddShape(new SphereShape(0.5f));
            ball.Position = new JVector(0.5f, 4.5f, 0f);
            ball.Velocity = new JVector(2.6f, 0f, 0f);
            ball.Restitution = 0.6f;
            ball.Friction = 0f;
            ball.Damping = (0f, 0f);
            BodyId ballId = Binding.Bind(ball, style ?? CartoonStyle.Figure1);
            _bodies.Add(new SceneBody(ball, ballId, JitterShapes.RestShapeOf(ball, out _), Quaternion.Identity, s_colours[0]));
            return;
        }

        // Five stairs down along +x (0.5 m high, 1.2 m deep), a floor, and a box at the bottom, open toward the viewer.
        for (int k = 0; k < 5; k++)
        {
            float top = 2.5f - 0.5f * k;
            Block(new Vector3(1.2f * k + 0.6f, top * 0.5f, 0f), new Vector3(0.6f, top * 0.5f, 3f));
        }

        Block(new Vector3(6f, -0.25f, 0f), new Vector3(6.5f, 0.25f, 6f));
        Block(new Vector3(11.25f, 0.6f, 0f), new Vector3(0.25f, 0.6f, 3f));
        Block(new Vector3(8.5f, 0.6f, -3.25f), new Vector3(3f, 0.6f, 0.25f));
        CartoonStyle bodyStyle = style ?? CartoonStyle.Soft.WithRates(0.1f, 1.5f);
        var random = new Random(seed);
        for (int i = 0; i < count; i++)
        {
            RigidBody body = Jitter.CreateRigidBody();
            body.AddShape((i % 3) switch
            {
                0 => new SphereShape(0.35f),
                1 => new BoxShape(0.6f, 0.45f, 0.5f),
                _ => new CylinderShape(0.7f, 0.25f),
            });
            body.Position = new JVector(0.5f + 0.2f * random.NextSingle(), 3.3f + 1.6f * i, -0.9f + 0.9f * (i % 3));
            body.Velocity = new JVector(2.4f + 0.4f * random.NextSingle(), 0f, 0f);
            body.AngularVelocity = new JVector(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, -3f - 2f * random.NextSingle());
            body.Restitution = 0.6f;
            body.Friction = 0.25f;
            body.Damping = (0.001f, 0.02f);
            BodyId id = Binding.Bind(body, bodyStyle);
            ShapeDef shape = JitterShapes.RestShapeOf(body, out Quaternion shapeToBody);
            _bodies.Add(new SceneBody(body, id, shape, shapeToBody, s_colours[i % s_colours.Length]));
        }
    }

    /// <summary>The Jitter2 world.</summary>
    public JitterWorld Jitter { get; }

    /// <summary>The cartoon world.</summary>
    public CartoonWorld Cartoon { get; }

    /// <summary>The binding between them.</summary>
    public JitterBinding Binding { get; }

    /// <summary>The moving bodies.</summary>
    public IReadOnlyList<SceneBody> Bodies => _bodies;

    /// <summary>The static boxes.</summary>
    public IReadOnlyList<SceneBlock> Blocks => _blocks;

    /// <summary>Steps Jitter2, then the cartoon world.</summary>
    public void Step(float dt) => Binding.Step(dt);

    /// <summary>The drawn transform of <paramref name="body"/>: the cartoon pose at <paramref name="time"/>, or Jitter2's rigid pose.</summary>
    public Matrix4x4 Transform(SceneBody body, double time, bool rigid)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (!rigid)
        {
            return Cartoon.GetPose(body.Id, time).Matrix;
        }

        Quaternion q = body.Body.Orientation.ToNumerics() * body.ShapeToBody;
        return Matrix4x4.CreateFromQuaternion(q) * Matrix4x4.CreateTranslation(body.Body.Position.ToNumerics());
    }

    /// <inheritdoc />
    public void Dispose() => Binding.Dispose();

    private void Block(Vector3 center, Vector3 halfExtents)
    {
        RigidBody block = Jitter.CreateRigidBody();
        block.AddShape(new BoxShape(2f * halfExtents.X, 2f * halfExtents.Y, 2f * halfExtents.Z));
        block.Position = center.ToJitter();
        block.MotionType = MotionType.Static;
        block.Restitution = 0.6f;
        block.Friction = 0.4f;
        Binding.AddStaticColliders(block);
        _blocks.Add(new SceneBlock(center, halfExtents));
    }
}
