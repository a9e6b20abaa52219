using System;
using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

public class AlignmentTests
{
    private static readonly Vector3[] AxisDirections =
    {
        Vector3.UnitX, -Vector3.UnitX, Vector3.UnitY, -Vector3.UnitY, Vector3.UnitZ, -Vector3.UnitZ,
    };

    [TestCaseSource(nameof(AxisDirections))]
    public void Align_PutsPrincipalAxisOnVelocity_WhenVelocityIsAlongAWorldAxis(Vector3 direction)
    {
        // Start from a generic orientation so no special case of the identity can hide a broken basis.
        Quaternion q = Quaternion.Normalize(Quaternion.CreateFromYawPitchRoll(0.3f, 0.7f, -0.2f));
        float sign = 1f;
        Alignment.Align(ref q, ref sign, direction * 5f);
        Vector3 axis = Vector3.Transform(Vector3.UnitX, q) * sign;
        Assert.That(Vector3.Dot(axis, direction), Is.EqualTo(1f).Within(1e-5f));
        Assert.That(q.Length(), Is.EqualTo(1f).Within(1e-5f));
        Assert.That(float.IsFinite(q.X) && float.IsFinite(q.W), Is.True);
    }

    [Test]
    public void Align_FlipsForwardSign_WhenDirectionReverses()
    {
        Quaternion q = Quaternion.Identity;
        float sign = 1f;
        Alignment.Align(ref q, ref sign, new Vector3(0f, 3f, 0f));
        Vector3 before = Vector3.Transform(Vector3.UnitX, q);
        Alignment.Align(ref q, ref sign, new Vector3(0f, -3f, 0f));
        Vector3 after = Vector3.Transform(Vector3.UnitX, q);
        Assert.That(sign, Is.EqualTo(-1f));
        Assert.That(Vector3.Distance(before, after), Is.LessThan(1e-6f), "the body must not turn over");
    }

    [Test]
    public void Align_HoldsOrientation_WhenSpeedIsZero()
    {
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.4f);
        Quaternion before = q;
        float sign = 1f;
        Alignment.Align(ref q, ref sign, Vector3.Zero);
        Assert.That(q, Is.EqualTo(before));
    }

    [Test]
    public void Align_KeepsRoll_WhenTurningByMinimalRotation()
    {
        // Axis x toward +X, local y toward +Y; turning the velocity in the XZ plane must keep local y on +Y.
        Quaternion q = Quaternion.Identity;
        float sign = 1f;
        Alignment.Align(ref q, ref sign, new Vector3(1f, 0f, 1f));
        Vector3 y = Vector3.Transform(Vector3.UnitY, q);
        Assert.That(y.Y, Is.EqualTo(1f).Within(1e-5f));
    }
}
