using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A crease slide that starts with the body inside its crease surface moves it out to touch that surface. Soak world
/// aXsrzE1aioA2 (84 km out; the same at the origin, cut down to its colliders and this body): a hull body (s_max 2, k_st 0.1) under gravity (10.47, 13.90, 7.62),
/// which presses it into the right wall, the ceiling and the far wall of a closed 11 m box of half-spaces, squashes on the
/// far wall (z) with the right wall and the ceiling queued, and takes off at t = 4.9340 s straight off it. The take-off
/// speed planned at impact, 1.0286 m/s, is cut by the energy correction to 0.8083 m/s (the pending pushes raised the
/// centre), so the free flight's first pose has the stretch of the cut speed, not the collision's: by hand,
/// s = (k s_max + 1)/(k + 1) with k = k_st v = 0.10286 and 0.08083 gives 1.20572 / 1.10286 = 1.0933 and 1.16166 / 1.08083
/// = 1.0748, so the hull, its axis along z, is 1.7 % wider across it at once: 2.9 mm into the right wall and 1.5 mm into
/// the ceiling. Met at zero speed, the right wall starts a slide that stands the body on it (the lowest point on the
/// surface) and the ceiling, met at the same instant, makes that a crease slide; but the crease slide's move across the
/// crease was counted from the pose it had, 1.527 mm inside the ceiling, and held that depth until the slide stopped at
/// t = 4.9836 s and in the rest after it (NoPenetration from t = 8.846 s).
/// </summary>
public class CutTakeOffCreaseTests
{
    [Test]
    public void HullBody_RestsTouchingTheCeiling_WhenItsCutTakeOffWidensItIntoTheCeilingBesideItsSlide()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(10.472485f, 13.903894f, 7.6163526f) });
        const float at = 5.5405407f;
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(1f, 0f, 0f), new Vector3(-at, 0f, 0f)));
        ColliderId right = world.AddCollider(ColliderDef.HalfSpace(new Vector3(-1f, 0f, 0f), new Vector3(at, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, 1f, 0f), new Vector3(0f, -at, 0f)));
        ColliderId ceiling = world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, -1f, 0f), new Vector3(0f, at, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -at)));
        ColliderId far = world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, 0f, -1f), new Vector3(0f, 0f, at)));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.89446723f, 0.43116567f, 0.6289263f), new Vector3(0.662456f, -1.4275267f, 0.19180387f), new Quaternion(-0.018734211f, 0f, 0.004336623f, 0.9998151f)));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.4104104f, 0.16812639f, 0.516476f), new Vector3(0f, -1.5390391f, 0f), new Quaternion(-0.07285207f, 0f, 0f, 0.99734277f)));
        world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.57998365f, 0.86807305f, 0.6385708f), new Quaternion(-0.69780964f, 0f, -0.61988735f, 0.35888922f)));
        for (int k = 0; k < 3; k++)
        {
            world.Step(1f / 60f);
        }

        // The soak world's body (created at step 3; the world's other bodies pass through it): a 0.20 x 0.38 x 0.73 m
        // hull, restitution 0.5, s_max 2, s_min 0.5, k_st 0.1, k_sq 1, rest speed 0.5, friction 0.5.
        Vector3[] points =
        [
            new(0f, 0f, 0.36363637f), new(0.09819622f, 0f, 0f), new(0f, 0.19192566f, 0f), new(0f, 0f, -0.36363637f),
            new(-0.09819622f, 0f, 0f), new(0f, -0.19192566f, 0f), new(-0.04493224f, 0.087128244f, 0.12493333f),
        ];
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(points),
            Position = new Vector3(0f, 0f, -2.0951324f),
            Velocity = new Vector3(0f, 0.25f, 0f),
            Orientation = Quaternion.Identity,
            Style = new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 1f, 0.5f).WithFriction(0.5f),
        });

        // The soak world's steps from there: 45 of 1/60 s, the 8.05 s hitch (the take-off, the slide and the rest are in
        // it) and eight more.
        float deepest = 0f;
        for (int k = 3; k < 57; k++)
        {
            world.Step(k == 48 ? 8.045584f : 1f / 60f);
            deepest = MathF.Min(deepest, world.SignedDistance(body, ceiling, out _));
        }

        float inCeiling = world.SignedDistance(body, ceiling, out _);
        float onWall = world.SignedDistance(body, right, out _);
        float offFar = world.SignedDistance(body, far, out _);
        TestContext.Out.WriteLine($"{world.GetMode(body)} at {world.GetPose(body).Center} at t = {world.Time}: {inCeiling} m from the ceiling (deepest {deepest}), {onWall} m from the right wall, {offFar} m from the far wall");
        // Before the fix: at rest on the right wall 1.535 mm in the ceiling (-1.5351e-3 m; 1.527 mm 84 km out) from the long step on.
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
        Assert.That(world.SupportOf(body), Is.EqualTo(right), "at rest on the right wall");
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4f), "deepest in the ceiling after any step");
        Assert.That(inCeiling, Is.LessThan(1e-3f), "touching the ceiling");
        Assert.That(onWall, Is.InRange(-1e-4f, 1e-3f), "on the right wall");
    }

    /// <summary>The generated hulls: a double pyramid of half extents <paramref name="a"/>, <paramref name="b"/>, <paramref name="c"/> with a point in the middle of one face.</summary>
    private static Vector3[] Diamond(float a, float b, float c) =>
        [new(a, 0f, 0f), new(-a, 0f, 0f), new(0f, b, 0f), new(0f, -b, 0f), new(0f, 0f, c), new(0f, 0f, -c), new(a / 2f, b / 2f, c / 2f)];
}
