using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide that enters a crease keeps the body touching the crease surface when the crease segment's own pose is wider
/// toward it than the pose the body ran in with. Soak world 4AS6hyyt3MK1 (traced on d3de230; it fails the same at the
/// origin as 785 m out): a hull body (s_max 1.5, k_st 0.1) under gravity (-8.30, -11.46, -0.34), which presses it into
/// the floor and the left wall, left the wall at 0.97 m/s onto the floor and slid into the floor-wall crease: along the
/// crease line (z) it kept 0.70 m/s, so the crease segment's stretch, which follows the speed, started at 1.033 instead of
/// the 1.044 it had (by hand: s = (k s_max + 1)/(k + 1), k = k_st v = 0.0969 and 0.0704, gives 1.14535 / 1.0969 = 1.0442
/// and 1.1056 / 1.0704 = 1.0329), 0.79 mm wider toward the wall. The centre's move across the crease was measured from that widened
/// pose, so it held the body 0.79 mm in the wall to the end of the slide, and it rested there from t = 4.918 s
/// (NoPenetration from the next check, t = 5.597 s). Since a slide leaving a surface is no longer put into the crease with
/// it (CreaseLeaveTests) the hull does not take that path: its floor slide goes on away from the wall at 0.39 m/s, comes
/// back, and after slow collisions on the wall and the floor rests in the crease at t = 10.31 s, so the run goes on 3 s
/// past the soak world's end; the crease start it was built for is kept by the rule alone (model.md, "Decision (creases)").
/// </summary>
public class CreaseSlideStartTests
{
    // The soak world at the origin cut down to its colliders and the one body (its bodies pass through each other): a
    // closed 10.7 m box of box walls (inner faces at +-5.3615177), two diamond hulls and a turned box.
    private static readonly float[] Steps = BuildSteps();

    [Test]
    public void HullBody_RestsTouchingTheWall_WhenItsCreaseSlideStartsSlowerThanItRanIn()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(-8.302323f, -11.458208f, -0.33508322f) });
        Vector3 wallHalf = new(0.18147297f, 5.724464f, 5.724464f);
        const float at = 5.5429907f;
        ColliderId left = world.AddCollider(ColliderDef.Box(new Vector3(-at, 0f, 0f), wallHalf, Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(at, 0f, 0f), wallHalf, Quaternion.Identity));
        ColliderId floor = world.AddCollider(ColliderDef.Box(new Vector3(0f, -at, 0f), new Vector3(wallHalf.Y, wallHalf.X, wallHalf.Z), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, at, 0f), new Vector3(wallHalf.Y, wallHalf.X, wallHalf.Z), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 0f, -at), new Vector3(wallHalf.Y, wallHalf.Z, wallHalf.X), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 0f, at), new Vector3(wallHalf.Y, wallHalf.Z, wallHalf.X), Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.4636989f, 0.73323673f, 0.60019994f), new Vector3(0f, 3.39479E-40f, 0f), new Quaternion(-0.7290755f, 0.49496776f, -0f, 0.47271124f)));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.8604408f, 0.35325733f, 0.29431975f), new Vector3(1.0723037f, -0.03538602f, 0.7358947f), new Quaternion(-0.42426622f, 0.8781012f, 2.627499E-22f, 0.22121562f)));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -2.1419263E-17f, 1.9047498f), new Vector3(0.33842075f, 0.33999872f, 1.0002798f), new Quaternion(0.64976394f, -0f, -0f, 0.76013607f)));
        // The soak world's body: a thin hull (0.04 x 0.44 x 0.55 m), restitution 0.5, s_max 1.5, s_min 0.7, k_st 0.1,
        // k_sq 1, rest speed 0.5, friction 0.5, thrown at 3 m/s.
        var style = new CartoonStyle(0.5f, 1.5f, 0.7f, 0.1f, 1f, 0.5f).WithFriction(0.5f);
        Vector3[] points =
        [
            new(0f, 0f, 0.27586207f), new(0.020833334f, 0f, 0f), new(0f, 0.22222222f, 0f), new(0f, 0f, -0.27586207f),
            new(-0.020833334f, 0f, 0f), new(0f, -0.22222222f, 0f), new(0.008459031f, -0.07280527f, -0.090548776f),
        ];
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(points),
            Position = new Vector3(-1.3337221E-09f, 0f, -1.7873258E-27f),
            Velocity = new Vector3(-2.9471266f, -0.5607527f, 0f),
            Orientation = new Quaternion(-0f, -0f, 3.02E-16f, 1f),
            Style = style,
        });

        float deepest = 0f;
        foreach (float dt in Steps)
        {
            world.Step(dt);
            deepest = MathF.Min(deepest, world.SignedDistance(body, left, out _));
        }

        float wall = world.SignedDistance(body, left, out _);
        float onFloor = world.SignedDistance(body, floor, out _);
        TestContext.Out.WriteLine($"{world.GetMode(body)} at {world.GetPose(body).Center} at t = {world.Time}: {wall} m from the wall (deepest {deepest}), {onFloor} m from the floor");
        // Before the crease start fix: at rest 0.79 mm in the wall (-7.93e-4 m) from the 5.43 s step on.
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4f), "deepest in the left wall after any step");
        Assert.That(wall, Is.LessThan(1e-3f), "at rest in the crease, touching the wall");
        Assert.That(onFloor, Is.InRange(-1e-4f, 1e-3f), "on the floor");
    }

    private static float[] BuildSteps()
    {
        // 39 steps of 1/240 s, the 5.43 s hitch, two more, a 3.07 s hitch and ten more (the soak world, to t = 8.72 s),
        // then 180 of 1/60 s (to 11.72 s).
        var steps = new float[53 + 180];
        Array.Fill(steps, 0.004166667f, 0, 53);
        Array.Fill(steps, 1f / 60f, 53, 180);
        steps[39] = 5.434077f;
        steps[42] = 3.0714285f;
        return steps;
    }

    /// <summary>The generated hulls: a double pyramid of half extents <paramref name="a"/>, <paramref name="b"/>, <paramref name="c"/> with a point in the middle of one face.</summary>
    private static Vector3[] Diamond(float a, float b, float c) =>
        [new(a, 0f, 0f), new(-a, 0f, 0f), new(0f, b, 0f), new(0f, -b, 0f), new(0f, 0f, c), new(0f, 0f, -c), new(a / 2f, b / 2f, c / 2f)];
}
