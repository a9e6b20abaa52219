using System;
using System.Numerics;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests.BodyBodyScenes;

/// <summary>The overlap measure the scene tests use, against depths worked out by hand.</summary>
[TestFixture]
public sealed class OverlapDepthTests
{
    private static Matrix4x4 At(Vector3 center, Quaternion orientation, float stretch = 1f) =>
        Matrix4x4.CreateScale(Model.Stretch.Scale(stretch, DeformationMode.Volume)) * Matrix4x4.CreateFromQuaternion(orientation) * Matrix4x4.CreateTranslation(center);

    [TestCase(0.9f, 0.1)]
    [TestCase(1.2f, -0.2)]
    public void Spheres_OverlapByTheSumOfRadiiLessTheirDistance_WhenOnALine(float distance, double expected)
    {
        ShapeDef ball = ShapeDef.Sphere(0.5f);

        double depth = OverlapDepth.Of(At(Vector3.Zero, Quaternion.Identity), ball, At(new Vector3(0f, 0f, distance), Quaternion.Identity), ball);

        Assert.That(depth, Is.EqualTo(expected).Within(1e-6));
    }

    [Test]
    public void BoxAndSphere_OverlapByTheSphereReachingPastTheFace_WhenTheBoxIsTurned()
    {
        // A unit cube turned 45 degrees about z reaches sqrt(0.5) = 0.7071 along x; a 0.5 m ball centred at x = 1.1
        // reaches back to 0.6, so they overlap by 0.1071 along x (the corner is the deepest point).
        ShapeDef cube = ShapeDef.Box(new Vector3(0.5f));
        Quaternion turned = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 4f);

        double depth = OverlapDepth.Of(At(Vector3.Zero, turned), cube, At(new Vector3(1.1f, 0f, 0f), Quaternion.Identity), ShapeDef.Sphere(0.5f));

        Assert.That(depth, Is.EqualTo(MathF.Sqrt(0.5f) - 0.6).Within(1e-5));
    }

    [Test]
    public void SquashedSphere_ReachesLessAlongItsAxis_WhenTheScaleIsBelowOne()
    {
        // Stretch 0.5 along x (volume kept): the ball reaches 0.25 along x, so two of them 0.45 apart overlap by 0.05.
        ShapeDef ball = ShapeDef.Sphere(0.5f);
        Matrix4x4 a = At(Vector3.Zero, Quaternion.Identity, 0.5f);
        Matrix4x4 b = At(new Vector3(0.45f, 0f, 0f), Quaternion.Identity, 0.5f);

        Assert.That(OverlapDepth.Of(a, ball, b, ball), Is.EqualTo(0.05).Within(1e-6));
    }

    [Test]
    public void Cylinders_OverlapEndToEnd_ByTheirHalfLengthsLessTheDistance()
    {
        ShapeDef rod = ShapeDef.Cylinder(0.1f, 0.5f);

        double depth = OverlapDepth.Of(At(Vector3.Zero, Quaternion.Identity), rod, At(new Vector3(0.97f, 0.05f, 0f), Quaternion.Identity), rod);

        Assert.That(depth, Is.EqualTo(0.03).Within(1e-5));
    }
}
