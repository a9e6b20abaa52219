using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body at rest in a floor-wall corner when the game turns gravity along the floor, into the wall: the floor no longer
/// holds anything up, the wall holds it all. The crease rule keeps a rest its support cannot hold while a partner makes a
/// crease with it; with the support pressed by nothing the body must be let go and settle on the wall, its new support.
/// Soak world 2cbKykzc2nF1: a hull body rested on the floor of a closed box with gravity set to (9.81, 0, 0), on and on.
/// </summary>
public class GravityTurnRestTests
{
    // Floor y = 0 (normal +y), wall x = 0.3 (normal -x). A ball of radius 0.1 m set down in the corner 0.05 mm from the
    // wall (within the crease's reach of 0.1 mm) rests on the floor at (0.19995, 0.1). Gravity then turns to (9.81, 0, 0):
    // the floor's press is -g.n = 0, the wall's 9.81; the ball moves 0.05 mm onto the wall and rests there at x = 0.2.
    [TestCase(DeformationMode.Volume)]
    [TestCase(DeformationMode.Planar)]
    public void Ball_RestsOnTheWall_WhenGravityTurnsAlongTheFloorIntoIt(DeformationMode deformation)
    {
        const float r = 0.1f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = deformation });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.3f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.3f - r - 5e-5f, r + 1e-3f, 0f) });
        scene.StepAndWatch(ball, 1f / 60f, 120);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "at rest in the corner first");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "on the floor");

        scene.World.Gravity = new Vector3(9.81f, 0f, 0f);
        double deepest = scene.StepAndWatch(ball, 1f / 60f, 120, _ =>
        {
            if (scene.World.GetMode(ball) == BodyMode.Rest)
            {
                // Every rest is on a support gravity presses the body onto: never the floor now.
                Assert.That(scene.World.SupportOf(ball), Is.Not.EqualTo(floor), "resting on the floor with gravity along it");
            }
        });

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "settled again");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(wall), "on the wall");
        Vector3 c = scene.World.GetPose(ball).Center;
        Assert.That(c.X, Is.EqualTo(0.2f).Within(1e-4f), "touching the wall");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }

    // A hull floor whose top face rises toward +x by `rise` over its 2 m: 2e-5 m (1e-5 rad: a hull face's normal is level
    // only to float precision, and soak world bRNzUP7v84I1's was 6e-8 rad off the same way) or 2 cm (0.01 rad). A ball
    // (r 0.1 m) set down on it rests at y = 1.2 * rise / 2 + r sqrt(1 + (rise / 2)^2) near x = 0.2; a wall (normal -x) is
    // then added 0.05 mm from it (within the crease's reach of 0.1 mm). With gravity turned to (9.81, 0, 0) the floor is
    // pressed by 9.81 sin(tilt) (1e-5 or 1e-2 of the weight), but across the crease's line -g = a n_floor + b n_wall has
    // a = p_floor - c p_wall = g sin - sin g = 0: the wall, level now, takes up all of it, and the crease must not keep the
    // rest on the floor. In the step the gravity turns the ball wakes, moves 0.05 mm onto the wall and rests there,
    // touching it, its height kept (the floor rises 5e-5 * rise / 2 under that move, 5e-7 m at most).
    [TestCase(DeformationMode.Volume, 2e-5f, 0.100012f)]
    [TestCase(DeformationMode.Planar, 2e-5f, 0.100012f)]
    [TestCase(DeformationMode.Volume, 0.02f, 0.112005f)]
    [TestCase(DeformationMode.Planar, 0.02f, 0.112005f)]
    public void Ball_LeavesTheHullFloorAndRestsOnTheWall_WhenGravityTurnsAlongTheFloorTiltedTowardIt(DeformationMode deformation, float rise, float height)
    {
        const float r = 0.1f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = deformation });
        Vector3[] slab =
        [
            new(-1f, -0.2f, -1f), new(1f, -0.2f, -1f), new(-1f, -0.2f, 1f), new(1f, -0.2f, 1f),
            new(-1f, 0f, -1f), new(1f, rise, -1f), new(-1f, 0f, 1f), new(1f, rise, 1f),
        ];
        ColliderId floor = scene.Add(ColliderDef.ConvexHull(slab, Vector3.Zero, Quaternion.Identity));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.2f, height + 1e-5f, 0f) });
        scene.StepAndWatch(ball, 1f / 60f, 120);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "at rest on the floor first");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "on the floor hull");
        Vector3 rested = scene.World.GetPose(ball).Center;
        Assert.That(rested.Y, Is.EqualTo(height).Within(1e-5f), "on the floor's top face");
        float wallX = rested.X + r + 5e-5f;
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(wallX, 0f, 0f)));
        scene.StepAndWatch(ball, 1f / 60f, 10);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "still at rest beside the wall");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "still on the floor");

        scene.World.Gravity = new Vector3(9.81f, 0f, 0f);
        scene.World.Step(1f / 60f);
        Assert.That(scene.Count(ball, CartoonEventKind.WokeUp), Is.EqualTo(1), "let go in the step the gravity turned");
        Assert.That(scene.World.GetMode(ball) != BodyMode.Rest || scene.World.SupportOf(ball) != floor, Is.True, "not resting on the floor after it");
        double deepest = scene.StepAndWatch(ball, 1f / 60f, 120, _ =>
        {
            if (scene.World.GetMode(ball) == BodyMode.Rest)
            {
                Assert.That(scene.World.SupportOf(ball), Is.Not.EqualTo(floor), "resting on the floor with the wall taking up all the weight");
            }
        });

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "settled again");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(wall), "on the wall");
        Vector3 c = scene.World.GetPose(ball).Center;
        Assert.That(c.X, Is.EqualTo(wallX - r).Within(2e-5f), "touching the wall");
        Assert.That(c.Y, Is.EqualTo(height).Within(1e-5f), "at the height it rested at");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }

    // Floor y = 0 (normal +y); a frictionless rigid ball (r 0.1 m, restitution 0) rests on it at (0.19995, 0.1) and a wall
    // (normal -x) is added 1 um from it (within the crease's reach of 0.1 mm). Gravity turns to (9.81, -1e-6, 1e-28): the
    // floor is pressed by 1e-7 of the weight, under the share (1e-4) a crease needs of its support, so the rest is let go;
    // the ball meets the floor again at no speed (its collision, pressed by 1e-6 m/s^2, lasts 1.59 s) and slides into the
    // wall at once. Across the crease's line (z) the wall takes up all the weight; along it gravity is 1e-28, more than
    // friction's 0 but its square is 0 in float, so the slide along the line never starts: the ball must rest on the wall,
    // the surface pressed hardest, where it is (x 1 um from it, y = r), not on the floor, where the crease's share rule lets
    // it go at once and it meets the floor at no speed again, every 1.59 s for ever (soak world 63N8ucl0hMR2 did that at
    // one instant, its collisions instant, and lagged for good).
    [Test]
    public void FrictionlessBall_RestsOnTheWall_WhenGravityTurnsIntoItWithAHairAlongTheCrease()
    {
        const float r = 0.1f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Volume });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        var style = new CartoonStyle(0f, 1f, 1f, 0f, 1f, 1f).WithFriction(0f);
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.2f, r + 1e-3f, 0f), Style = style });
        scene.StepAndWatch(ball, 1f / 60f, 120);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "at rest on the floor first");
        Vector3 rested = scene.World.GetPose(ball).Center;
        Assert.That(rested.Y, Is.EqualTo(r).Within(1e-6f), "on the floor");
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(rested.X + r + 1e-6f, 0f, 0f)));
        scene.StepAndWatch(ball, 1f / 60f, 10);
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "still on the floor beside the wall");

        scene.World.Gravity = new Vector3(9.81f, -1e-6f, 1e-28f);
        int floorRests = 0;
        double deepest = scene.StepAndWatch(ball, 1f / 60f, 120, _ =>
        {
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body == ball && e.Kind == CartoonEventKind.CameToRest && e.Collider == floor)
                {
                    floorRests++;
                }
            }
        });

        Assert.That(floorRests, Is.Zero, "rested on the floor, which the crease lets go at once");
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "settled within 2 s");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(wall), "on the wall");
        Vector3 c = scene.World.GetPose(ball).Center;
        Assert.That(c.X, Is.EqualTo(rested.X).Within(1e-6f), "where it was, 1 um from the wall");
        Assert.That(c.Y, Is.EqualTo(r).Within(1e-6f), "on the floor's plane");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }

    // Floor y = 0 (normal +y); a rigid ball (r 0.1 m, restitution 0, friction 0.5) rests on it at (0.2, 0.1) and a wall
    // (normal -x) is added 1 um from it. Gravity turns to (5, -5, 0): the ball meets the wall and slides on it, in the
    // crease with the floor, and is set moving along the crease's line at 2 m/s. Gravity then turns to (1e-6, -9.81, 0):
    // the wall it slides on is pressed by 1e-7 of the weight, the floor takes up all of it, and friction (0.5 * 9.81) stops
    // it along the line. It must come to rest once, on the floor, touching the wall (x = 0.200001, y = r): rested on the
    // wall, its support in the slide, the crease's share rule let it go at once and it met the floor at no speed.
    [Test]
    public void Ball_RestsOnTheFloorOnce_WhenItsSlideAlongTheCreaseStopsOnAWallGravityNoLongerPresses()
    {
        const float r = 0.1f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Volume });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        var style = new CartoonStyle(0f, 1f, 1f, 0f, 1f, 1f);
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.2f, r + 1e-3f, 0f), Style = style });
        scene.StepAndWatch(ball, 1f / 60f, 120);
        Vector3 rested = scene.World.GetPose(ball).Center;
        Assert.That(rested.X, Is.EqualTo(0.2f).Within(1e-6f), "at rest on the floor first");
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(rested.X + r + 1e-6f, 0f, 0f)));
        scene.World.Gravity = new Vector3(5f, -5f, 0f);
        scene.World.Step(1f / 60f);
        scene.World.SetVelocity(ball, new Vector3(0f, 0f, 2f));
        scene.StepAndWatch(ball, 1f / 60f, 3);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Slide), "sliding along the crease");

        scene.World.Gravity = new Vector3(1e-6f, -9.81f, 0f);
        int rests = 0, wakes = 0;
        double deepest = scene.StepAndWatch(ball, 1f / 60f, 60, _ =>
        {
            rests += scene.Count(ball, CartoonEventKind.CameToRest);
            wakes += scene.Count(ball, CartoonEventKind.WokeUp);
        });

        Assert.That(wakes, Is.Zero, "let go of a rest it was just given");
        Assert.That(rests, Is.EqualTo(1), "rests once");
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "at rest");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "on the floor");
        Vector3 c = scene.World.GetPose(ball).Center;
        Assert.That(c.X, Is.EqualTo(rested.X + 1e-6f).Within(1e-6f), "touching the wall");
        Assert.That(c.Y, Is.EqualTo(r).Within(1e-6f), "on the floor");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }
}
