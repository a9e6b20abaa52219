using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Godot;
using NUnit.Framework;
using GodotBasis = Godot.Basis;
using GodotQuaternion = Godot.Quaternion;
using GodotTransform3D = Godot.Transform3D;
using GodotVector3 = Godot.Vector3;

namespace CartoonSim.Engines.Tests;

/// <summary>
/// Godot's math structs (Vector3, Quaternion, Basis, Transform3D) are plain managed code and run here; Node3D needs
/// the engine's native runtime, so <see cref="CartoonNodes"/> is covered through its generic base with a fake target.
/// </summary>
public class GodotTests
{
    [Test]
    public void ToGodotTransform_TransformsRestPointsLikeNumerics_WhenPoseIsStretchedOrSquashed()
    {
        Vector3[] points = Samples.RestPoints(41);
        foreach (BodyPose pose in Samples.StretchedPoses(51))
        {
            GodotTransform3D t = pose.ToGodotTransform();
            foreach (Vector3 p in points)
            {
                Vector3 actual = (t * p.ToGodot()).ToNumerics();
                Samples.AssertClose(actual, Vector3.Transform(p, pose.Matrix), $"stretch {pose.Stretch}");
            }
        }
    }

    [Test]
    public void ToGodotTransform_TransformsRestPointsLikeNumerics_ForADrivenBodyTurnedByItsHost()
    {
        // A driven box whose host turns it while it flies: the pose has a shape rotation besides the stretch frame.
        var world = new CartoonWorld();
        BodyId box = world.CreateDrivenBody(new DrivenBodyDef { Shape = Shapes.ShapeDef.Box(new Vector3(0.5f, 0.3f, 0.2f)) });
        var random = new Random(7);
        Vector3[] points = Samples.RestPoints(43);
        for (int k = 0; k < 6; k++)
        {
            var turn = Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(random.NextSingle(), 1f, random.NextSingle())), random.NextSingle() * 3f);
            world.Drive(box, new Vector3(k, 2f, 0f), new Vector3(8f * random.NextSingle() - 4f, 6f, 3f), turn);
            world.Step(1f / 60f);
            BodyPose pose = world.GetPose(box);
            Assert.That(pose.ShapeRotation.IsIdentity, Is.False);
            GodotTransform3D t = pose.ToGodotTransform();
            foreach (Vector3 p in points)
            {
                Samples.AssertClose((t * p.ToGodot()).ToNumerics(), Vector3.Transform(p, pose.Matrix), $"step {k}");
            }
        }
    }

    [Test]
    public void ToGodotTransform_HasBasisColumnsAlongTheScaledAxes_WhenPoseIsStretched()
    {
        foreach (BodyPose pose in Samples.StretchedPoses(52))
        {
            GodotBasis basis = pose.ToGodotTransform().Basis;
            Samples.AssertClose(basis.Column0.ToNumerics(), pose.PrincipalAxis * pose.Scale.X, "column 0");
            Samples.AssertClose(basis.Column1.ToNumerics(), Vector3.Transform(Vector3.UnitY, pose.Orientation) * pose.Scale.Y, "column 1");
            Samples.AssertClose(basis.Column2.ToNumerics(), Vector3.Transform(Vector3.UnitZ, pose.Orientation) * pose.Scale.Z, "column 2");
            Samples.AssertClose(pose.ToGodotTransform().Origin.ToNumerics(), pose.Center, "origin");
        }
    }

    [Test]
    public void ToGodot_MatchesThePoseTransform_WhenConvertingThePoseMatrix()
    {
        foreach (BodyPose pose in Samples.StretchedPoses(53))
        {
            Matrix4x4 m = pose.Matrix;
            Samples.AssertClose(m.ToGodot().ToNumerics(), pose.Matrix, "matrix -> transform -> matrix");
            Samples.AssertClose(pose.ToGodotTransform().ToNumerics(), pose.Matrix, "pose transform");
        }
    }

    [Test]
    public void ToGodot_RoundTripsQuaternionsExactly_ForRandomUnitQuaternions()
    {
        var random = new Random(42);
        for (int i = 0; i < 100; i++)
        {
            Quaternion q = Samples.RandomRotation(random);
            GodotQuaternion g = q.ToGodot();
            Assert.That((g.X, g.Y, g.Z, g.W), Is.EqualTo((q.X, q.Y, q.Z, q.W)));
            Assert.That(g.ToNumerics(), Is.EqualTo(q));
        }
    }

    [Test]
    public void ToGodot_RotatesVectorsLikeNumerics_ForRandomUnitQuaternions()
    {
        var random = new Random(43);
        for (int i = 0; i < 100; i++)
        {
            Quaternion q = Samples.RandomRotation(random);
            var v = new Vector3(Samples.Signed(random), Samples.Signed(random), Samples.Signed(random));
            Samples.AssertClose((q.ToGodot() * v.ToGodot()).ToNumerics(), Vector3.Transform(v, q), "quaternion * vector");
            Samples.AssertClose((new GodotBasis(q.ToGodot()) * v.ToGodot()).ToNumerics(), Vector3.Transform(v, q), "basis * vector");
        }
    }

    [Test]
    public void ToGodot_RoundTripsVectorsExactly_ForRandomVectors()
    {
        var random = new Random(44);
        for (int i = 0; i < 100; i++)
        {
            var v = new Vector3(Samples.Signed(random) * 1e4f, Samples.Signed(random), Samples.Signed(random) * 1e-4f);
            GodotVector3 g = v.ToGodot();
            Assert.That((g.X, g.Y, g.Z), Is.EqualTo((v.X, v.Y, v.Z)));
            Assert.That(g.ToNumerics(), Is.EqualTo(v));
        }
    }

    [TestCase(0f)]
    [TestCase(0.4f)]
    [TestCase(1f)]
    public void Apply_WritesPoseAtAlphaIntoTargets_BetweenPreviousTimeAndTime(float alpha)
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 30);
        var binding = new CartoonBinding<FakeNode>(world, static (node, t) => node.Transform = t);
        var ballNode = new FakeNode();
        var otherNode = new FakeNode();
        binding.Add(ball, ballNode);
        binding.Add(other, otherNode);

        binding.Apply(alpha);

        double time = world.PreviousTime + alpha * (world.Time - world.PreviousTime);
        Samples.AssertClose(ballNode.Transform.ToNumerics(), world.GetPose(ball, time).Matrix, "ball");
        Samples.AssertClose(otherNode.Transform.ToNumerics(), world.GetPose(other, time).Matrix, "other");
        Samples.AssertClose(CartoonTransforms.TransformAt(world, ball, alpha).ToNumerics(), world.GetPose(ball, time).Matrix, "TransformAt");
        Assert.That(binding.Transforms[1], Is.EqualTo(otherNode.Transform));
        Assert.That(ballNode.Writes, Is.EqualTo(1));
    }

    [Test]
    public void Apply_MovesTheTarget_WhenAlphaGoesFromZeroToOne()
    {
        (CartoonWorld world, BodyId ball, _) = Samples.ThrownBalls(steps: 3);
        var binding = new CartoonBinding<FakeNode>(world, static (node, t) => node.Transform = t);
        var node = new FakeNode();
        binding.Add(ball, node);

        binding.Apply(0f);
        GodotVector3 start = node.Transform.Origin;
        binding.Apply(1f);
        GodotVector3 end = node.Transform.Origin;

        Samples.AssertClose(start.ToNumerics(), world.GetPose(ball, world.PreviousTime).Center, "start");
        Samples.AssertClose(end.ToNumerics(), world.GetPose(ball).Center, "end");
        Assert.That(start.DistanceTo(end), Is.GreaterThan(0.1f));
    }

    [Test]
    public void Remove_StopsWritingTheBodysTargets_WhenBodyIsRemoved()
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 2);
        var binding = new CartoonBinding<FakeNode>(world, static (node, t) => node.Transform = t);
        var ballNode = new FakeNode();
        var shadowNode = new FakeNode();
        var otherNode = new FakeNode();
        binding.Add(ball, ballNode);
        binding.Add(other, otherNode);
        binding.Add(ball, shadowNode);

        Assert.That(binding.Remove(ball), Is.EqualTo(2));
        binding.Apply(1f);

        Assert.That(binding.Count, Is.EqualTo(1));
        Assert.That(ballNode.Writes + shadowNode.Writes, Is.Zero);
        Samples.AssertClose(otherNode.Transform.ToNumerics(), world.GetPose(other).Matrix, "other");
    }

    [Test]
    public void Apply_SkipsTarget_WhenBodyWasDestroyed()
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 2);
        var binding = new CartoonBinding<FakeNode>(world, static (node, t) => node.Transform = t);
        var ballNode = new FakeNode();
        binding.Add(ball, ballNode);
        binding.Add(other, new FakeNode());

        world.DestroyBody(ball);
        binding.Apply(0.5f);

        Assert.That(ballNode.Writes, Is.Zero);
    }

    [Test]
    public void FillAt_WritesTransformsAtTime_ForEachBody()
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 12);
        var transforms = new List<GodotTransform3D> { default, default }.ToArray();
        double time = world.TimeAt(0.7f);

        CartoonTransforms.FillAt(world, new[] { ball, other }, time, transforms);

        Assert.That(time, Is.EqualTo(world.PreviousTime + 0.7f * (world.Time - world.PreviousTime)).Within(1e-9));
        Samples.AssertClose(transforms[0].ToNumerics(), world.GetPose(ball, time).Matrix, "ball");
        Samples.AssertClose(transforms[1].ToNumerics(), world.GetPose(other, time).Matrix, "other");
    }

    private sealed class FakeNode
    {
        private GodotTransform3D _transform;

        public int Writes { get; private set; }

        public GodotTransform3D Transform
        {
            get => _transform;
            set
            {
                _transform = value;
                Writes++;
            }
        }
    }
}
