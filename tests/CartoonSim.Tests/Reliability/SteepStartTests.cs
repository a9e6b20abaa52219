using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>duugWRrmy3D1</c>: a body created on a steep path near its apex (speed across gravity 0.39 m/s, 0.14 m/s
/// up) was stored with its axis along its velocity, but its free flight leans it almost upright from its first instant
/// (docs/model.md, steep paths): the push out of colliders saw the first pose, the search the second, and the body
/// collided 3.7 cm inside a hull. The push now clears the pose the body flies in.
/// </summary>
public class SteepStartTests
{
    // Gravity 10 m/s² down, velocity (0.39, 0.14): the steep window is W = sqrt(0.39 · 10 / 2π) = 0.78784 m/s, and
    // 0.14 m/s is under W / 4, so the axis leans onto down · along + across · (0.14 / W)² = (0.39 · 0.031577, 0.14)
    // = (0.012315, 0.14): atan2(0.14, 0.012315) = 84.973° from +x at once (the velocity itself is at 19.747°).

    private static readonly Vector3 Gravity = new(0f, -10f, 0f);
    private static readonly Vector3 Velocity = new(0.39f, 0.14f, 0f);

    private static double AxisDegrees(CartoonWorld world, BodyId body)
    {
        Vector3 axis = Vector3.Transform(Vector3.UnitX, world.GetPose(body).Orientation);
        double degrees = Math.Atan2(axis.Y, axis.X) * 180.0 / Math.PI;
        // The axis is a line: report it in [0, 180).
        return degrees < 0.0 ? degrees + 180.0 : degrees;
    }

    [Test]
    public void FreeFlight_LeansOntoTheFullWindow_WhenItsSteepPathStartsNearTheApex()
    {
        // The rule the push must follow (no colliders): 0.1 ms after creation the speed up is 0.139 m/s, and the lean
        // (0.39 · (0.139 / W)², 0.139) = (0.012140, 0.139) is at 85.0088° from +x.
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity, Deformation = DeformationMode.Planar });
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.3f, 0.05f, 0.05f)),
            Velocity = Velocity,
            Style = CartoonStyle.Figure1,
        });

        world.Step(1e-4f);

        Assert.That(AxisDegrees(world, body), Is.EqualTo(85.0088).Within(0.005));
    }

    [Test]
    public void CreatedBody_IsPushedOutInThePoseItFlies_WhenItsSteepStartLeansIntoTheFloor()
    {
        // A 0.6 x 0.1 m box at the origin, floor at y = -0.2. Along its velocity (19.747°) its half height is
        // 0.3 sin + 0.05 cos = 0.14842 m: clear. Leaning at 84.973° it is 0.3 sin + 0.05 cos = 0.30322 m: 0.103 m into the
        // floor, so the push out must raise the centre to at least -0.2 + 0.30322 = 0.10322 m.
        var scene = new Scene(new WorldDef { Gravity = Gravity, Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -0.2f, 0f)));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.3f, 0.05f, 0.05f)),
            Velocity = Velocity,
            Style = CartoonStyle.Figure1,
        });

        double lowest = double.PositiveInfinity;
        double firstCenter = double.NaN;
        for (int k = 0; k < 100; k++)
        {
            scene.World.Step(1e-3f);
            if (k == 0)
            {
                firstCenter = scene.World.GetPose(body).Center.Y;
            }

            lowest = Math.Min(lowest, scene.MinGap(body));
        }

        // After 1 ms the centre has risen 0.14e-3 - 5e-6 m more (if it flies), or stays touching.
        Assert.That(firstCenter, Is.GreaterThan(0.10322 - 1e-4), "the centre after the first step");
        Assert.That(lowest, Is.GreaterThan(-1e-4), "the deepest penetration of the floor over 0.1 s");
    }
}
