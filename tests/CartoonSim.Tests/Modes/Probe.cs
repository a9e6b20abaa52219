using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Tests.Modes;

/// <summary>Measurements on a body's pose used by the scenario tests.</summary>
internal static class Probe
{
    /// <summary>Signed distance from the body to the plane through <paramref name="point"/> with outward <paramref name="normal"/>.</summary>
    public static float PlaneGap(CartoonWorld world, BodyId body, Vector3 normal, Vector3 point)
    {
        BodyPose pose = world.GetPose(body);
        Affine m = Affine.FromRotationScale(pose.Orientation, pose.Scale, pose.Center);
        Vector3 deepest = ShapeSupport.SupportWorld(world.GetShape(body), m, -normal);
        return Vector3.Dot(deepest - point, normal);
    }

    /// <summary>det of the deformation: volume (3D) or area (2D) relative to the rest shape.</summary>
    public static float Determinant(BodyPose pose)
    {
        Vector3 k = pose.Scale;
        return k.X * k.Y * k.Z;
    }
}
