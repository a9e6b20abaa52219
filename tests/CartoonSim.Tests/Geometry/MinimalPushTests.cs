using System;
using System.Numerics;
using CartoonSim.Geometry;
using NUnit.Framework;

namespace CartoonSim.Tests.Geometry;

public class MinimalPushTests
{
    // Soak world 1YYFb8hT2FS2 (planar): a small box squashing on a diamond hull's top face (the primary, normal
    // (0.254, 0.967)) under a second diamond's lower face (queued, normal (-0.458, -0.889)), 12.5 degrees apart, was 5.9 cm
    // in the queued plane. The shortest push out of it that does not enter the primary runs along the primary, by the
    // depth over the sine between the plane and the primary's tangent t = (0.96719, -0.25405): n·t = -0.44275 + 0.22587 =
    // -0.21688, so 0.059042 / 0.21688 = 0.27223 m along -t: (-0.26330, 0.06916). Its two terms (1.26 m each) left a·δ
    // 1.5e-7 off the primary's constraint, beyond the depths' slack (6e-8): the solve reported no push at all.
    [Test]
    public void Solve_FindsThePushAlongThePrimary_WhenTheQueuedPlaneNearlyFacesIt()
    {
        Vector3[] normals = [new(-0.45777f, -0.8890707f, 0f), new(0.25405467f, 0.96718985f, 0f)];
        float[] depths = [0.059042398f, 0f];

        bool solved = MinimalPush.Solve(normals, depths, Vector3.UnitZ, Vector3.Zero, out Vector3 push);

        Assert.That(solved, Is.True);
        Assert.That(push.X, Is.EqualTo(-0.26330f).Within(2e-5f));
        Assert.That(push.Y, Is.EqualTo(0.06916f).Within(2e-5f));
        Assert.That(push.Z, Is.EqualTo(0f));
        Assert.That(Vector3.Dot(normals[0], push), Is.GreaterThanOrEqualTo(depths[0] - 1e-6f));
        Assert.That(Vector3.Dot(normals[1], push), Is.GreaterThanOrEqualTo(-1e-6f));
    }

    // One plane alone: the push is the depth along its normal (0.1 m along (0.6, 0.8)).
    [Test]
    public void Solve_PushesAlongTheNormal_ForOnePlane()
    {
        Vector3[] normals = [new(0.6f, 0.8f, 0f)];
        float[] depths = [0.1f];

        Assert.That(MinimalPush.Solve(normals, depths, Vector3.Zero, Vector3.Zero, out Vector3 push), Is.True);
        Assert.That(push.X, Is.EqualTo(0.06f).Within(1e-7f));
        Assert.That(push.Y, Is.EqualTo(0.08f).Within(1e-7f));
    }

    // Two planes facing each other head-on, each penetrated: no translation serves both.
    [Test]
    public void Solve_ReportsNoPush_WhenFacingPlanesAreBothPenetrated()
    {
        Vector3[] normals = [Vector3.UnitX, -Vector3.UnitX];
        float[] depths = [0.01f, 0.01f];

        Assert.That(MinimalPush.Solve(normals, depths, Vector3.UnitZ, Vector3.Zero, out _), Is.False);
    }

    // Soak world fAQGTXm-dm62 (volume, 87 km out): a body colliding on a floor hull's 18-degree slope (the primary, normal
    // (0.3102, 0.9507, 0)), 9.0 cm in the floor's plane and 3.4 cm clear of the plane of a 25-degree slope beside it. The
    // push may only run in the primary's plane: both other normals lie in z = 0 too, so their parts off the primary are
    // both along t = (0.9507, -0.3102, 0): the floor's -0.3102 t (needs 0.0899 / 0.3102 = 0.290 m along -t), the slope's
    // 0.1257 t (allows 0.0339 / 0.1257 = 0.270 m): no push serves both. The pair's determinant is 0 but for round-off
    // (over the old cut of 1e-9 of g11 g22): its huge multipliers cancelled to round-off, (-0.359375, 0.015625, 0), and
    // the check's slack, grown with those terms, let it through: the body was set 7.4 cm into the floor.
    [Test]
    public void Solve_ReportsNoPush_WhenTwoPlanesLockedOntoOneLineConflict()
    {
        Vector3[] normals = [new(0.42725265f, 0.9041323f, 0f), new(0f, 1f, 0f)];
        float[] depths = [-0.03390543f, 0.08992125f];

        bool solved = MinimalPush.Solve(normals, depths, new Vector3(0.3101904f, 0.9506745f, 0f), Vector3.Zero, out Vector3 push);

        Assert.That(solved, Is.False, $"push {push}");
    }
}
