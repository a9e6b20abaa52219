using System;
using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

public class StretchTests
{
    [Test]
    public void FreeSpace_IsOne_WhenAtRest() =>
        Assert.That(Stretch.FreeSpace(0f, 2f, 0.1f), Is.EqualTo(1f));

    [Test]
    public void FreeSpace_MatchesFigure1_AtImpactSpeed()
    {
        // Dropped 10 m under 9.81 m/s^2: |v| = sqrt(2 * 9.81 * 10) = 14.0071 m/s.
        // s = (0.1 * 14.0071 * 2 + 1) / (0.1 * 14.0071 + 1) = 3.80143 / 2.40071 = 1.58346.
        float speed = MathF.Sqrt(2f * 9.81f * 10f);
        Assert.That(Stretch.FreeSpace(speed, CartoonStyle.Figure1), Is.EqualTo(1.58346f).Within(1e-4f));
    }

    [Test]
    public void FreeSpace_TendsToMaxStretch_WhenSpeedGrows()
    {
        // k v = 1e5: (1e5 * 2 + 1) / (1e5 + 1) = 1.99999.
        Assert.That(Stretch.FreeSpace(1e6f, 2f, 0.1f), Is.EqualTo(1.99999f).Within(1e-5f));
        Assert.That(Stretch.FreeSpace(1e6f, 2f, 0.1f), Is.LessThan(2f));
    }

    [Test]
    public void FreeSpace_IsOne_WhenStretchRateIsZero() =>
        Assert.That(Stretch.FreeSpace(50f, 2f, 0f), Is.EqualTo(1f));

    [Test]
    public void FreeSpace_IsMidway_WhenSpeedTimesRateIsOne()
    {
        // k v = 1: (2 + 1) / 2 = 1.5.
        Assert.That(Stretch.FreeSpace(10f, 2f, 0.1f), Is.EqualTo(1.5f).Within(1e-6f));
    }

    [TestCase(0.2f)]
    [TestCase(0.5f)]
    [TestCase(1f)]
    [TestCase(1.583f)]
    [TestCase(2f)]
    [TestCase(7.5f)]
    public void Scale_PreservesVolume_InThreeDimensions(float s)
    {
        Vector3 k = Stretch.Scale(s, DeformationMode.Volume);
        Assert.That(k.X * k.Y * k.Z, Is.EqualTo(1f).Within(1e-5f));
        Assert.That(k.X, Is.EqualTo(s));
        Assert.That(k.Y, Is.EqualTo(k.Z));
    }

    [TestCase(0.2f)]
    [TestCase(0.5f)]
    [TestCase(1.583f)]
    [TestCase(7.5f)]
    public void Scale_PreservesArea_WhenPlanar(float s)
    {
        Vector3 k = Stretch.Scale(s, DeformationMode.Planar);
        Assert.That(k.X * k.Y, Is.EqualTo(1f).Within(1e-5f));
        Assert.That(k.Z, Is.EqualTo(1f));
    }

    [Test]
    public void Scale_GivesHalfRootLateral_ForStretchFour()
    {
        // diag(4, 1/sqrt 4, 1/sqrt 4) = diag(4, 0.5, 0.5).
        Assert.That(Stretch.Scale(4f, DeformationMode.Volume), Is.EqualTo(new Vector3(4f, 0.5f, 0.5f)));
    }
}
