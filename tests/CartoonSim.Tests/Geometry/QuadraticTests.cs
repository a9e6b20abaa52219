using CartoonSim.Geometry;
using NUnit.Framework;

namespace CartoonSim.Tests.Geometry;

public class QuadraticTests
{
    [Test]
    public void FirstPositiveRoot_IsTheSmallerRoot_WhenBothArePositive()
    {
        // u² - 3u + 2 = (u - 1)(u - 2).
        Assert.That(Quadratic.FirstPositiveRoot(1.0, -3.0, 2.0), Is.EqualTo(1.0).Within(1e-15));
    }

    [Test]
    public void FirstPositiveRoot_KeepsTheLinearRoot_WhenTheSquareTermIsTiny()
    {
        // A centre 5 m from a plane approaching at 7 m/s under a gravity of 3e-37 along the normal: 5/7 s, not "never"
        // (the textbook formula (-b - sqrt(disc)) / 2a gives 0 / tiny there).
        Assert.That(Quadratic.FirstPositiveRoot(-1.5e-37, -7.0, 5.0), Is.EqualTo(5.0 / 7.0).Within(1e-15));
        Assert.That(Quadratic.FirstPositiveRoot(1.5e-37, -7.0, 5.0), Is.EqualTo(5.0 / 7.0).Within(1e-15));
    }

    [Test]
    public void FirstPositiveRoot_IsInfinite_WhenNoRootIsPositive()
    {
        // u² + 3u + 2 = (u + 1)(u + 2); u² + 1 has no real root; 2u + 4 = 0 at u = -2.
        Assert.That(Quadratic.FirstPositiveRoot(1.0, 3.0, 2.0), Is.EqualTo(double.PositiveInfinity));
        Assert.That(Quadratic.FirstPositiveRoot(1.0, 0.0, 1.0), Is.EqualTo(double.PositiveInfinity));
        Assert.That(Quadratic.FirstPositiveRoot(0.0, 2.0, 4.0), Is.EqualTo(double.PositiveInfinity));
    }

    [Test]
    public void FirstPositiveRoot_IsTheLinearRoot_WhenTheSquareTermIsZero()
    {
        Assert.That(Quadratic.FirstPositiveRoot(0.0, -2.0, 4.0), Is.EqualTo(2.0));
    }
}
