using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

[TestFixture]
public sealed class PlaneDistanceTests
{
    [Test]
    public void Signed_IsEllipsoidHeightAboveFloor_WhenStretchedSphereIsTilted()
    {
        // Semi-axes (r s, r/√s, r/√s), principal axis at angle θ from the normal: extent r sqrt(s² cos²θ + sin²θ / s).
        float r = 0.5f, s = 1.8f, theta = 0.6f;
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2 - theta); // x axis turned toward +y
        var body = new MappedShape(ShapeDef.Sphere(r), Affine.FromRotationScale(q, new Vector3(s, 1 / MathF.Sqrt(s), 1 / MathF.Sqrt(s)), new Vector3(0.3f, 2f, -1f)));
        var floor = new HalfSpace(Vector3.UnitY, 0.25f);
        float extent = r * MathF.Sqrt(s * s * MathF.Cos(theta) * MathF.Cos(theta) + MathF.Sin(theta) * MathF.Sin(theta) / s);

        float d = PlaneDistance.Signed(body, floor, out Vector3 p);
        DistanceResult result = PlaneDistance.Distance(body, floor);

        Assert.That(d, Is.EqualTo(2f - extent - 0.25f).Within(1e-5f));
        Assert.That(p.Y, Is.EqualTo(2f - extent).Within(1e-5f));
        Assert.That(result.Distance, Is.EqualTo(d).Within(0f));
        Assert.That(result.PointB.Y, Is.EqualTo(0.25f).Within(1e-6f));
        Assert.That(result.Overlap, Is.False);
    }

    [Test]
    public void Signed_IsNegativeDepth_WhenBoxPenetratesTiltedPlane()
    {
        Vector3 n = Vector3.Normalize(new Vector3(1, 1, 0));
        var body = new MappedShape(ShapeDef.Box(new Vector3(1, 1, 1)), Affine.Identity);
        var plane = new HalfSpace(n, -1f); // corner (-1,-1,z) is at n·x = -√2

        float d = PlaneDistance.Signed(body, plane, out _);

        Assert.That(d, Is.EqualTo(1f - MathF.Sqrt(2f)).Within(1e-6f));
        Assert.That(PlaneDistance.Distance(body, plane).Overlap, Is.True);
    }
}
