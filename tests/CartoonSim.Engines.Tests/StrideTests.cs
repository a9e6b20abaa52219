using System;
using System.Numerics;
using CartoonSim.Stride;
using NUnit.Framework;
using StrideMatrix = Stride.Core.Mathematics.Matrix;
using StrideQuaternion = Stride.Core.Mathematics.Quaternion;
using StrideVector3 = Stride.Core.Mathematics.Vector3;

namespace CartoonSim.Engines.Tests;

public class StrideTests
{
    [Test]
    public void ToStrideMatrix_TransformsRestPointsLikeNumerics_WhenPoseIsStretchedOrSquashed()
    {
        Vector3[] points = Samples.RestPoints(21);
        foreach (BodyPose pose in Samples.StretchedPoses(31))
        {
            StrideMatrix m = pose.ToStrideMatrix();
            foreach (Vector3 p in points)
            {
                Vector3 actual = StrideVector3.TransformCoordinate(p.ToStride(), m).ToNumerics();
                Samples.AssertClose(actual, Vector3.Transform(p, pose.Matrix), $"stretch {pose.Stretch}");
            }
        }
    }

    [Test]
    public void ToStrideTrs_ComposesToThePoseMatrix_WhenStrideBuildsScaleRotationTranslation()
    {
        foreach (BodyPose pose in Samples.StretchedPoses(32))
        {
            pose.ToStrideTrs(out StrideVector3 position, out StrideQuaternion rotation, out StrideVector3 scale);
            StrideMatrix.Transformation(ref scale, ref rotation, ref position, out StrideMatrix trs);
            Samples.AssertClose(trs.ToNumerics(), pose.Matrix, $"stretch {pose.Stretch}");
        }
    }

    [Test]
    public void ToStride_RoundTripsQuaternionsExactly_ForRandomUnitQuaternions()
    {
        var random = new Random(22);
        for (int i = 0; i < 100; i++)
        {
            Quaternion q = Samples.RandomRotation(random);
            Assert.That(q.ToStride().ToNumerics(), Is.EqualTo(q));
        }
    }

    [Test]
    public void ToStride_RotatesVectorsLikeNumerics_ForRandomUnitQuaternions()
    {
        var random = new Random(23);
        for (int i = 0; i < 100; i++)
        {
            Quaternion q = Samples.RandomRotation(random);
            var v = new Vector3(Samples.Signed(random), Samples.Signed(random), Samples.Signed(random));
            Samples.AssertClose(StrideVector3.Transform(v.ToStride(), q.ToStride()).ToNumerics(), Vector3.Transform(v, q), "rotated vector");
        }
    }

    [Test]
    public void ToStride_RoundTripsVectorsAndMatricesExactly_ForRandomValues()
    {
        var random = new Random(24);
        for (int i = 0; i < 100; i++)
        {
            var v = new Vector3(Samples.Signed(random) * 1e4f, Samples.Signed(random), Samples.Signed(random) * 1e-4f);
            StrideVector3 s = v.ToStride();
            Assert.That((s.X, s.Y, s.Z), Is.EqualTo((v.X, v.Y, v.Z)));
            Assert.That(s.ToNumerics(), Is.EqualTo(v));
            var m = new Matrix4x4(
                Samples.Signed(random), Samples.Signed(random), Samples.Signed(random), Samples.Signed(random),
                Samples.Signed(random), Samples.Signed(random), Samples.Signed(random), Samples.Signed(random),
                Samples.Signed(random), Samples.Signed(random), Samples.Signed(random), Samples.Signed(random),
                Samples.Signed(random), Samples.Signed(random), Samples.Signed(random), Samples.Signed(random));
            Assert.That(m.ToStride().ToNumerics(), Is.EqualTo(m));
        }
    }

    [TestCase(0f)]
    [TestCase(0.3f)]
    [TestCase(1f)]
    public void Fill_WritesPoseAtAlpha_BetweenPreviousTimeAndTime(float alpha)
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 25);
        BodyId[] bodies = { other, ball };
        var matrices = new StrideMatrix[3];

        CartoonMatrices.Fill(world, bodies, alpha, matrices);

        double time = world.PreviousTime + alpha * (world.Time - world.PreviousTime);
        Samples.AssertClose(matrices[0].ToNumerics(), world.GetPose(other, time).Matrix, "other");
        Samples.AssertClose(matrices[1].ToNumerics(), world.GetPose(ball, time).Matrix, "ball");
        Assert.That(matrices[2], Is.EqualTo(default(StrideMatrix)), "past the bodies");
    }

    [Test]
    public void Fill_MovesTheMatrix_WhenAlphaGoesFromZeroToOne()
    {
        (CartoonWorld world, BodyId ball, _) = Samples.ThrownBalls(steps: 3);
        var start = new StrideMatrix[1];
        var end = new StrideMatrix[1];

        CartoonMatrices.Fill(world, new[] { ball }, 0f, start);
        CartoonMatrices.Fill(world, new[] { ball }, 1f, end);

        Samples.AssertClose(start[0].TranslationVector.ToNumerics(), world.GetPose(ball, world.PreviousTime).Center, "start");
        Samples.AssertClose(end[0].TranslationVector.ToNumerics(), world.GetPose(ball).Center, "end");
        Assert.That(StrideVector3.Distance(start[0].TranslationVector, end[0].TranslationVector), Is.GreaterThan(0.1f));
    }

    [Test]
    public void Fill_Throws_WhenDestinationIsShorterThanBodies()
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 1);
        Assert.Throws<ArgumentException>(() => CartoonMatrices.Fill(world, new[] { ball, other }, 0.5f, new StrideMatrix[1]));
    }

    [Test]
    public void Fill_LeavesEntryUnchanged_WhenBodyWasDestroyed()
    {
        (CartoonWorld world, BodyId ball, BodyId other) = Samples.ThrownBalls(steps: 1);
        world.DestroyBody(ball);
        var matrices = new[] { StrideMatrix.Identity, StrideMatrix.Identity };

        CartoonMatrices.Fill(world, new[] { ball, other }, 1f, matrices);

        Assert.That(matrices[0], Is.EqualTo(StrideMatrix.Identity));
        Samples.AssertClose(matrices[1].ToNumerics(), world.GetPose(other).Matrix, "other");
    }

    [Test]
    public void Advance_TakesWholeStepsAndKeepsTheFraction_WhenFedFrameTimes()
    {
        var world = new CartoonWorld();
        var stepper = new FixedStepper(world, 0.02f, maxStepsPerAdvance: 3);

        Assert.That(stepper.Advance(0.05), Is.EqualTo(2));
        Assert.That(stepper.Alpha, Is.EqualTo(0.5f).Within(1e-4f));
        Assert.That(stepper.Advance(10.0), Is.EqualTo(3));
        Assert.That(stepper.Accumulated, Is.LessThan(0.02));
        Assert.That(world.StepCount, Is.EqualTo(5));
    }

    [Test]
    public void Advance_TakesOneStepPerFrame_WhenFrameIsAHairShorterThanTheStep()
    {
        var world = new CartoonWorld();
        var stepper = new FixedStepper(world, 1f / 60f);
        for (int frame = 0; frame < 200; frame++)
        {
            Assert.That(stepper.Advance(0.0166666), Is.EqualTo(1), $"frame {frame}");
        }

        Assert.That(stepper.Alpha, Is.LessThan(0.01f));
    }
}
