using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Model;
using CartoonSim.Shapes;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;
using Jitter2.LinearMath;
using NUnit.Framework;
using JitterWorld = Jitter2.World;

namespace CartoonSim.Jitter2.Tests;

/// <summary>
/// Real Jitter2 2.13 worlds driving cartoon bodies through <see cref="JitterBinding"/>: a 20 m static floor box whose top
/// face is y = 0, bodies dropped on it, restitution 0.5, earth gravity in both worlds.
/// </summary>
public class JitterBindingTests
{
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    private sealed class Scene
    {
        public readonly JitterWorld Jitter = new() { Gravity = new JVector(0f, -9.81f, 0f) };
        public readonly CartoonWorld Cartoon = new(new WorldDef { Gravity = Gravity });
        public readonly JitterBinding Binding;
        public readonly RigidBody Floor;

        public Scene(bool mirrorFloor = true)
        {
            Binding = new JitterBinding(Jitter, Cartoon);
            Floor = Jitter.CreateRigidBody();
            Floor.AddShape(new BoxShape(20f, 1f, 20f));
            Floor.Position = new JVector(0f, -0.5f, 0f);
            Floor.MotionType = MotionType.Static;
            Floor.Restitution = 0.5f;
            if (mirrorFloor)
            {
                Binding.AddStaticColliders(Floor);
            }
        }

        public RigidBody Drop(RigidBodyShape shape, Vector3 position, Vector3 angularVelocity = default)
        {
            RigidBody body = Jitter.CreateRigidBody();
            body.AddShape(shape);
            body.Position = position.ToJitter();
            body.AngularVelocity = angularVelocity.ToJitter();
            body.Restitution = 0.5f;
            body.Damping = (0f, 0f); // Jitter2 damps by default; the impact speed is then the free-fall one
            return body;
        }
    }

    [Test]
    public void DroppedBall_SquashesWithThePapersStretchMid_ForItsImpactSpeed()
    {
        var scene = new Scene();
        RigidBody ball = scene.Drop(new SphereShape(0.5f), new Vector3(0f, 5.5f, 0f));
        BodyId id = scene.Binding.Bind(ball, CartoonStyle.Figure1);
        const float dt = 1f / 240f;
        float impactSpeed = float.NaN, deepest = float.PositiveInfinity;
        CollisionInterpolation collision = default;
        bool first = false;
        for (int k = 0; k < 600; k++)
        {
            scene.Binding.Step(dt);
            foreach (CartoonEvent e in scene.Cartoon.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    first = float.IsNaN(impactSpeed);
                    if (first)
                    {
                        impactSpeed = e.Speed;
                        Assert.That(scene.Cartoon.TryGetCollision(id, out collision), Is.True);
                    }
                }

                first &= e.Kind != CartoonEventKind.TakeOff;
            }

            if (first && scene.Cartoon.GetMode(id) == BodyMode.Collision)
            {
                deepest = MathF.Min(deepest, scene.Cartoon.GetPose(id).Stretch);
            }
        }

        // From 5 m (its bottom 5 m above the floor) the ball arrives at about sqrt(2 g 5) = 9.9 m/s.
        Assert.That(impactSpeed, Is.InRange(9.5f, 10.2f));
        float stretchIn = Stretch.FreeSpace(impactSpeed, CartoonStyle.Figure1);
        Assert.That(collision.StretchIn, Is.EqualTo(stretchIn).Within(1e-3f), "s_in is the stretch of the speed Jitter2 had");
        float stretchMid = 1f - (1f - 0.5f) * collision.StretchIn / 2f;
        Assert.That(collision.StretchMid, Is.EqualTo(stretchMid).Within(1e-6f));
        // At 240 Hz a step end falls within 1/480 s of t_mid: s is within (s_in - s_mid)(w_in/480)²/2 = 3e-4 of s_mid.
        Assert.That(deepest, Is.EqualTo(stretchMid).Within(5e-4f));
    }

    [TestCase("sphere")]
    [TestCase("box")]
    [TestCase("cylinder")]
    public void DrawnShape_NeverSinksBelowTheFloorJitterResolves(string kind)
    {
        var scene = new Scene();
        RigidBodyShape shape = kind switch
        {
            "sphere" => new SphereShape(0.4f),
            "box" => new BoxShape(0.8f, 0.5f, 0.6f),
            _ => new CylinderShape(1f, 0.3f),
        };
        RigidBody body = scene.Drop(shape, new Vector3(0.2f, 4f, -0.1f), new Vector3(3f, 1f, 4f));
        body.Friction = 0.4f;
        BodyId id = scene.Binding.Bind(body, CartoonStyle.Soft);
        ShapeDef rest = scene.Cartoon.GetShape(id);
        float lowest = float.PositiveInfinity, jitterLowest = float.PositiveInfinity;
        int impacts = 0;
        for (int k = 0; k < 600; k++)
        {
            scene.Binding.Step(1f / 60f);
            foreach (CartoonEvent e in scene.Cartoon.Events)
            {
                impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
            }

            lowest = MathF.Min(lowest, Drawn.Lowest(scene.Cartoon.GetPose(id), rest, Vector3.UnitY));
            for (int s = 1; s < 4; s++)
            {
                lowest = MathF.Min(lowest, Drawn.Lowest(scene.Cartoon.GetPose(id, scene.Cartoon.TimeAt(s / 4f)), rest, Vector3.UnitY));
            }

            // Where Jitter2 itself puts the rigid body (it lets bodies in by centimetres at an impact).
            jitterLowest = MathF.Min(jitterLowest, body.Position.Y - RigidReach(rest, body.Orientation.ToNumerics() * RestTurn(kind)));
        }

        Assert.That(impacts, Is.GreaterThanOrEqualTo(1));
        Assert.That(jitterLowest, Is.LessThan(-1e-3f), "Jitter2's own body went below the floor at some step (the case that needs the push)");
        Assert.That(lowest, Is.GreaterThanOrEqualTo(-1e-3f));
    }

    [Test]
    public void Stretch_FollowsJittersVelocity_InFreeFall()
    {
        var scene = new Scene();
        RigidBody ball = scene.Drop(new SphereShape(0.5f), new Vector3(0f, 30f, 0f));
        ball.Velocity = new JVector(4f, 2f, 0f);
        BodyId id = scene.Binding.Bind(ball, CartoonStyle.Figure1);
        for (int k = 0; k < 60; k++)
        {
            scene.Binding.Step(1f / 60f);
            Vector3 v = ball.Velocity.ToNumerics();
            BodyPose pose = scene.Cartoon.GetPose(id);
            Assert.That(pose.Stretch, Is.EqualTo(Stretch.FreeSpace(v.Length(), CartoonStyle.Figure1)).Within(1e-6f), $"step {k}");
            Assert.That(pose.Center, Is.EqualTo(ball.Position.ToNumerics()), $"step {k}");
            if (v.Length() > 1f)
            {
                Assert.That(MathF.Abs(Vector3.Dot(pose.PrincipalAxis, Vector3.Normalize(v))), Is.EqualTo(1f).Within(1e-4f), $"step {k}: axis along Jitter2's velocity");
            }
        }
    }

    [Test]
    public void Ball_ComesToRest_OnTheFloor_AsJitterSettlesIt()
    {
        var scene = new Scene();
        RigidBody ball = scene.Drop(new SphereShape(0.5f), new Vector3(0f, 1.5f, 0f));
        BodyId id = scene.Binding.Bind(ball, CartoonStyle.Figure1);
        var kinds = new List<CartoonEventKind>();
        for (int k = 0; k < 600; k++)
        {
            scene.Binding.Step(1f / 60f);
            foreach (CartoonEvent e in scene.Cartoon.Events)
            {
                kinds.Add(e.Kind);
            }
        }

        Assert.That(kinds, Does.Contain(CartoonEventKind.CameToRest));
        Assert.That(scene.Cartoon.GetMode(id), Is.EqualTo(BodyMode.Rest));
        BodyPose pose = scene.Cartoon.GetPose(id);
        Assert.That(pose.Stretch, Is.EqualTo(1f).Within(1e-4f));
        // Jitter2 rests the ball a few millimetres into the floor; the drawn ball sits on it.
        Assert.That(ball.Position.Y, Is.LessThan(0.5f));
        Assert.That(pose.Center.Y, Is.EqualTo(0.5f).Within(1e-4f));
    }

    [Test]
    public void Cylinder_IsDrawnAlongJittersAxis_AtRest()
    {
        var scene = new Scene();
        RigidBody cylinder = scene.Drop(new CylinderShape(1f, 0.25f), new Vector3(0f, 3f, 0f));
        cylinder.Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitX, 0.3f).ToJitter();
        BodyId id = scene.Binding.Bind(cylinder, CartoonStyle.Figure1);
        scene.Binding.Step(1f / 60f);

        // The rest shape's axis (local x) is drawn along the Jitter2 cylinder's axis (its local y), up to the stretch.
        Matrix4x4 m = scene.Cartoon.GetPose(id).Matrix;
        var drawnAxis = Vector3.Normalize(new Vector3(m.M11, m.M12, m.M13));
        Vector3 jitterAxis = Vector3.Transform(Vector3.UnitY, cylinder.Orientation.ToNumerics());
        Assert.That(MathF.Abs(Vector3.Dot(drawnAxis, jitterAxis)), Is.EqualTo(1f).Within(1e-3f));
    }

    [Test]
    public void Bind_RejectsABodyTwice_AndUnbindDestroysTheDrivenBody()
    {
        var scene = new Scene();
        RigidBody ball = scene.Drop(new SphereShape(0.5f), new Vector3(0f, 3f, 0f));
        BodyId id = scene.Binding.Bind(ball, CartoonStyle.Figure1);
        Assert.That(Assert.Throws<ArgumentException>(() => scene.Binding.Bind(ball, CartoonStyle.Figure1))!.ParamName, Is.EqualTo("body"));
        Assert.That(scene.Binding.TryGetBody(ball, out BodyId found), Is.True);
        Assert.That(found, Is.EqualTo(id));
        Assert.That(scene.Binding.Unbind(ball), Is.True);
        Assert.That(scene.Cartoon.IsValid(id), Is.False);
        Assert.That(scene.Binding.Unbind(ball), Is.False);
        scene.Binding.Step(1f / 60f); // stepping with nothing bound is fine, and Jitter2 no longer calls back into the binding
        Assert.That(scene.Binding.Count, Is.Zero);
    }

    [Test]
    public void RestShapeOf_RejectsShapesItCannotMap()
    {
        var world = new JitterWorld();
        RigidBody body = world.CreateRigidBody();
        body.AddShape(new CapsuleShape(0.3f, 1f));
        var e = Assert.Throws<ArgumentException>(() => JitterShapes.RestShapeOf(body, out _));
        Assert.That(e!.ParamName, Is.EqualTo("body"));
        Assert.That(e.Message, Does.Contain("CapsuleShape"));
        Assert.Throws<ArgumentException>(() => JitterShapes.CollidersOf(body), "a dynamic body is not mirrored");
    }

    [Test]
    public void SyncAndCartoonStep_AllocateNothing_WithBodiesInContact()
    {
        var scene = new Scene();
        var bodies = new List<RigidBody>();
        for (int i = 0; i < 20; i++)
        {
            RigidBody b = scene.Drop(i % 2 == 0 ? new SphereShape(0.3f) : new BoxShape(0.5f), new Vector3(i * 1.5f - 15f, 0.5f + i * 0.1f, 0f));
            scene.Binding.Bind(b, CartoonStyle.Figure1);
            bodies.Add(b);
        }

        for (int k = 0; k < 240; k++)
        {
            scene.Binding.Step(1f / 60f); // bodies land, bounce and settle: arbiters everywhere
        }

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < 300; k++)
        {
            scene.Binding.Sync();
            scene.Cartoon.Step(1f / 60f);
        }

        Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.EqualTo(0));
    }

    private static Quaternion RestTurn(string kind) => kind == "cylinder" ? JitterShapes.CylinderAxis : Quaternion.Identity;

    /// <summary>How far below its centre a rigid body of <paramref name="shape"/> at <paramref name="q"/> reaches.</summary>
    private static float RigidReach(in ShapeDef shape, Quaternion q)
    {
        Vector3 d = Vector3.Transform(-Vector3.UnitY, Quaternion.Conjugate(q));
        return shape.Kind switch
        {
            ShapeKind.Sphere => shape.Radius,
            ShapeKind.Box => MathF.Abs(d.X) * shape.HalfExtents.X + MathF.Abs(d.Y) * shape.HalfExtents.Y + MathF.Abs(d.Z) * shape.HalfExtents.Z,
            _ => MathF.Abs(d.X) * shape.HalfLength + shape.Radius * MathF.Sqrt(d.Y * d.Y + d.Z * d.Z),
        };
    }
}
