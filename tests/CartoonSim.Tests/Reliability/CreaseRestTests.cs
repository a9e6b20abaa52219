using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body pressed into a crease of a steep slope and a wall rests there: the slope alone cannot hold it (friction), the
/// wall alone holds nothing up (gravity does not press it), together they do. Soak world 6yt_ffk8BTz2, cut down: a box
/// standing on a 57 degree slope against a box collider's face slid into the face, left it at the bounce floor, met the
/// slope again and slid back, or rested on the slope and was let go, all at one instant until its event budget ran out,
/// every step (301 events a step, its clock never moving).
/// </summary>
public class CreaseRestTests
{
    // The slope: a half-space through the origin, normal (0.838, 0.545) (57.0 degrees from level, the soak world's hull
    // face). The wall: a box collider's left face at x = 0.3, normal (-1, 0).
    private static readonly Vector3 Slope = Vector3.Normalize(new Vector3(0.838f, 0.545f, 0f));
    private const float Wall = 0.3f;

    // The soak world's box: restitution 1e-7, s_max 3, s_min 0.218, k_st 0, k_sq 16.26, rest speed 0, friction 0.0877.
    // tan 57.0 = 0.838 / 0.545 = 1.5376 > 0.0877: the slope alone lets it go. The wall is vertical: gravity does not press
    // it. Together: -g = a n_slope + b n_wall with a = 9.81 / 0.545 = 18.0 and b = 0.838 a = 15.1, both positive.
    private static readonly CartoonStyle Style = new CartoonStyle(1e-7f, 3f, 0.218f, 0f, 16.26f, 0f).WithFriction(0.0877f);

    // A box 0.444 m tall and 0.182 m wide (its long axis turns onto its fall: upright), set down with its right face
    // 1 mm from the wall and its lower left corner 0.1 mm above the slope. It slides 1 mm down into the wall and rests
    // with the right face on the wall, x = 0.3 - 0.0909 = 0.2091, and the lower left corner (0.1182, y - 0.2222) on the
    // slope: y = 0.2222 - 1.5376 * 0.1182 = 0.04045.
    [TestCase(DeformationMode.Volume)]
    [TestCase(DeformationMode.Planar)]
    public void Box_RestsInTheCrease_WhenSetDownOnASteepSlopeBesideAWall(DeformationMode deformation)
    {
        const float hx = 0.0909f, hy = 0.2222f;
        float x = Wall - hx;
        float y = hy - Slope.X / Slope.Y * (x - hx);
        Assert.That(y, Is.EqualTo(0.04045f).Within(1e-4f), "the hand-worked rest height");
        Vector3 end = SetDownAndRun(ShapeDef.Box(new Vector3(hy, hx, hx)), new Vector3(x - 1e-3f, y + 1e-4f, 0f), deformation, out Vector3 axis, out _, out _);
        Assert.That(end.X, Is.EqualTo(x).Within(1e-4f), "the right face on the wall");
        Assert.That(end.Y, Is.EqualTo(y).Within(1e-4f), "the lower left corner on the slope");
        Assert.That(MathF.Abs(axis.Y), Is.GreaterThan(0.9999f), "still upright");
    }

    // A 0.1 m ball: at rest it touches both, its centre 0.1 m from each plane: x = 0.3 - 0.1 = 0.2 and
    // 0.838 x + 0.545 y = 0.1 (the slope's normal unit to 1e-3), y = (0.1 - 0.838 * 0.2) / 0.545 = -0.1241.
    [Test]
    public void Ball_RestsTouchingTheSlopeAndTheWall_WhenSetDownBesideTheWall()
    {
        const float r = 0.1f;
        float x = Wall - r;
        float y = (r - Slope.X * x) / Slope.Y;
        Assert.That(y, Is.EqualTo(-0.1241f).Within(1e-4f), "the hand-worked rest height");
        Vector3 end = SetDownAndRun(ShapeDef.Sphere(r), new Vector3(x - 1e-3f, y + 1e-4f, 0f), DeformationMode.Volume, out _, out _, out _);
        Assert.That(end.X, Is.EqualTo(x).Within(1e-4f), "touching the wall");
        Assert.That(end.Y, Is.EqualTo(y).Within(1e-4f), "touching the slope");
    }

    // A cylinder (radius 0.1 m, half length 0.2 m) dropped 5 cm into the crease lands on the slope at 0.53 m/s and rattles
    // between the two, each pass keeping about 0.69 of its speed (the wall takes its speed across, the slope its speed
    // into it), then rests touching both. It stands almost upright (its axis 2 degrees off, as the slide that ends the
    // rattle turned it), so its pose is not the upright one; it must touch both surfaces, neither more than 1e-4 m away.
    [Test]
    public void Cylinder_RestsTouchingTheSlopeAndTheWall_WhenDroppedIntoTheCrease()
    {
        const float r = 0.1f, h = 0.2f;
        float x = Wall - r;
        float y = h - Slope.X / Slope.Y * (x - r);
        SetDownAndRun(ShapeDef.Cylinder(r, h), new Vector3(x - 1e-3f, y + 0.05f, 0f), DeformationMode.Volume, out _, out double slope, out double wall, 64);
        Assert.That(slope, Is.LessThanOrEqualTo(1e-4), "touching the slope");
        Assert.That(wall, Is.LessThanOrEqualTo(1e-4), "touching the wall");
    }

    // The crease holds the rest only while the wall is there: removed, the box is let go and slides down the slope
    // (its support alone cannot hold it), its centre dropping along the slope's downhill line.
    [Test]
    public void Box_LeavesItsCreaseRest_WhenTheWallIsRemoved()
    {
        const float hx = 0.0909f, hy = 0.2222f;
        float x = Wall - hx;
        float y = hy - Slope.X / Slope.Y * (x - hx);
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        scene.Add(ColliderDef.HalfSpace(Slope, Vector3.Zero));
        ColliderId wall = scene.Add(ColliderDef.Box(new Vector3(Wall + 0.5f, 0f, 0f), new Vector3(0.5f, 1f, 1f)));
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Box(new Vector3(hy, hx, hx)), Position = new Vector3(x - 1e-3f, y + 1e-4f, 0f), Style = Style });
        for (int k = 0; k < 30; k++)
        {
            scene.World.Step(1f / 60f);
        }

        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Rest), "at rest in the crease");
        Vector3 rest = scene.World.GetPose(body).Center;
        scene.World.RemoveCollider(wall);
        for (int k = 0; k < 6; k++)
        {
            scene.World.Step(1f / 60f);
        }

        Vector3 moved = scene.World.GetPose(body).Center - rest;
        TestContext.Out.WriteLine($"moved {moved} in 0.1 s, now {scene.World.GetMode(body)}");
        Assert.That(scene.World.GetMode(body), Is.Not.EqualTo(BodyMode.Rest), "let go");
        Assert.That(moved.Y, Is.LessThan(-1e-3f), "down the slope");
        Assert.That(moved.X, Is.GreaterThan(1e-3f), "toward where the wall was");
    }

    // The crease test by hand, g = (0, -9.81, 0), p = -g.n, c = n1.n2, shares a = p1 - c p2 and b = p2 - c p1:
    // the slope and the wall: p1 = 9.81 * 0.5452 = 5.348, p2 = 0, c = -0.8383: a = 5.348, b = 4.483 (a crease);
    // a floor and a wall: p1 = 9.81, p2 = 0, c = 0: b = 0 (none: the floor alone holds);
    // two 60 degree slopes facing each other, n = (+-0.866, 0.5): p = 4.905 each, c = -0.5: a = b = 7.358 (a crease);
    // the slope and a ceiling, n2 = (0, -1): p2 = -9.81, c = -0.5452: b = -9.81 + 0.5452 * 5.348 = -6.894 (none).
    // (The rest test's crease, CreaseHolds, allows shares down to -1e-4 |g| sin^2: the floor and wall's b = 0 passes it.)
    [TestCase(0.8383064f, 0.5451993f, -1f, 0f, true, true)]
    [TestCase(0f, 1f, -1f, 0f, false, true)]
    [TestCase(0.8660254f, 0.5f, -0.8660254f, 0.5f, true, true)]
    [TestCase(0.8383064f, 0.5451993f, 0f, -1f, false, false)]
    public void CreaseCarries_IsTrue_WhereBothNormalsTakeUpGravityAcrossTheLine(float n1x, float n1y, float n2x, float n2y, bool carries, bool holds)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        var n1 = new Vector3(n1x, n1y, 0f);
        var n2 = new Vector3(n2x, n2y, 0f);
        Assert.That(world.CreaseCarries(n1, n2, 1e-4f), Is.EqualTo(carries));
        Assert.That(world.CreaseCarries(n2, n1, 1e-4f), Is.EqualTo(carries), "either way round");
        // Along the line (z here) gravity pulls nothing: friction 0 is enough.
        Assert.That(world.CreaseHolds(n1, n2, 0f), Is.EqualTo(holds));
    }

    // Gravity tilted along a crease line: with g = (0, -9.81, 2) the line z takes 2 m/s^2 along it and 9.81 across it,
    // so friction of 2 / 9.81 = 0.2039 holds it, 0.2 (+ the rest test's 1e-4 slack) does not.
    [TestCase(0.21f, true)]
    [TestCase(0.2f, false)]
    public void CreaseHolds_IsTrue_WhereFrictionHoldsGravityAlongTheLine(float friction, bool holds)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 2f) });
        Assert.That(world.CreaseHolds(Slope, -Vector3.UnitX, friction), Is.EqualTo(holds));
    }

    // Soak world 09z-A3nUgUA2, cut down: a box collider (half extents 0.35 x 0.2857 m, centred at the origin) hangs over
    // a 33.9 degree slope, n1 = (-0.5577, 0.8301), 6.14 cm below the box's lower right corner (0.35, -0.2857). A rigid
    // box body 7.3 cm tall (s_min = s_max = 1, friction 0.5 < tan 33.9 = 0.672: the slope alone lets it go) is set down
    // flat on the slope, its left face 2 cm uphill (right) of the corner, and slides down under the corner, too low for
    // it: it stops against the corner, whose contact normal (about (0.90, -0.43)) points down, so gravity pulls the body
    // off it (p2 < 0) and only the slope presses it there. The crease by hand with n2 = (0.9012, -0.4334):
    // p1 = 9.81 * 0.8301 = 8.143, p2 = -4.252, c = -0.5026 - 0.3598 = -0.8623: a = 8.143 - 0.8623 * 4.252 = 4.476 and
    // b = -4.252 + 0.8623 * 8.143 = 2.770, both positive: a crease. Before the crease rule took a second surface pressed
    // through the first (6yt_ffk8BTz2), this body was still in collision with the corner after 2 s; in the soak world the
    // slide ended on the corner at zero speed, the bounce floor took it off, it met the slope and slid back, all at one
    // instant until its budget ran out, every step from t = 0.83 s.
    [Test]
    public void RigidBox_RestsInTheCrease_WhenItSlidesDownASlopeUnderABoxCorner()
    {
        Vector3 n1 = Vector3.Normalize(new Vector3(-0.557672f, 0.83006144f, 0f));
        var corner = new Vector3(0.35f, -0.2857143f, 0f);
        // The slope plane 6.14 cm below the corner along its normal.
        Vector3 onSlope = corner - 0.0614f * n1;
        var half = new Vector3(0.03125f, 0.036585364f, 0.027221195f);
        // Flat on the slope: the body's y axis along n1 (a turn of atan(0.5577 / 0.8301) = 33.9 degrees about z), its
        // centre half its height (plus 0.1 mm) above the slope, 2 cm uphill of where its upper left corner meets the box.
        Vector3 tangent = new Vector3(n1.Y, -n1.X, 0f);
        Quaternion flat = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.Atan2(-n1.X, n1.Y));
        Vector3 start = onSlope + (half.Y + 1e-4f) * n1 + (half.X + 0.02f) * tangent;
        var style = new CartoonStyle(0.5f, 1f, 1f, 0f, 1f, 0.5f);
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(n1, onSlope));
        scene.Add(ColliderDef.Box(Vector3.Zero, new Vector3(0.35f, 0.2857143f, 1f)));
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Box(half), Position = start, Orientation = flat, Style = style });
        RunInCrease(scene, body, out double slope, out double box);
        Assert.That(slope, Is.LessThanOrEqualTo(1e-4), "touching the slope");
        Assert.That(box, Is.LessThanOrEqualTo(1e-4), "touching the box's corner");
    }

    // Found cutting down soak world 5upbysLn2Yk2: a planar hull body (an irregular hexagon 0.2 m across, restitution
    // 0.396, rest speed 2 m/s, friction 0.5) set down still on a 62.3 degree slope, n = (-0.8858, 0.4641), beside a box
    // collider's right face (normal (1, 0)) downhill of it, slides about 1.3 cm into the face and hits it at 0.134 m/s (a
    // visible bounce, so no crease rest at once), the slope queued at the impact. The collision's 150 degree turn about
    // the contact point stood the hexagon taller across the slope, and the push out of the queued slope's plane (along the
    // face: straight up it) carried the centre 3 cm up the face by the take-off, which the take-off speed could not pay:
    // it took off at the bounce floor higher than it met the face and cycled for ever (1.26 s a cycle, no rest). The
    // rise of the turn is now measured with that push when the plane is queued at the impact, and the turn cut back: each
    // squash against the face keeps the energy it came with, friction on the slope drains it, and it rests in the crease
    // after three squashes (t = 1.43 s).
    [Test]
    public void HullBody_RestsInTheCrease_WhenSetDownOnASteepSlopeBesideABoxFace()
    {
        Scene scene = HullBesideFace(out BodyId body);
        RunInCrease(scene, body, out double slope, out double box, 600);
        Assert.That(slope, Is.LessThanOrEqualTo(1e-4), "touching the slope");
        Assert.That(box, Is.LessThanOrEqualTo(1e-4), "touching the box's face");
    }

    // The same body: no squash against the face may leave it with more energy than it met the face with. Energy per unit
    // mass as a height, E = y + v^2 / 2g. The first squash by hand: on the slope (sin 62.3 = 0.88577, cos = 0.46412, friction
    // 0.5) the slide accelerates at a = 9.81 (0.88577 - 0.5 x 0.46412) = 6.4129 m/s^2; from its pose at t = 0.05 s (centre
    // (-0.28880, 0.19375), 0.0946 m/s) it runs s = 3.289 cm along the slope to the face, where its centre is at y = 0.16462:
    // v^2 = 0.0946^2 + 2 x 6.4129 x 0.03289 = 0.4308, v = 0.6563 m/s, E = 0.16462 + 0.4308 / 19.62 = 0.18657 m (the same as
    // the slide's energy at 0.05 s, 0.19421, less friction's 0.5 x 0.46412 x 0.03289 = 0.00763). It takes off from the face
    // at the bounce floor (1 mm/s), so its centre may be no higher than 0.18657 m then; before, the push out of the queued
    // slope carried it up the face to 0.19420 m (7.6 mm above), and 2 cm above on the squashes after.
    [Test]
    public void HullBody_LeavesTheFaceWithNoMoreEnergyThanItMetItWith_WhenTheSlopeIsQueued()
    {
        const float g = 9.81f;
        Scene scene = HullBesideFace(out BodyId body);
        double met = double.NaN, first = double.NaN, firstOut = double.NaN, slid = double.NaN;
        int squashes = 0;
        for (int k = 0; k < 120; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                double energy = e.Point.Y + (double)e.Speed * e.Speed / (2.0 * g);
                if (e.Kind == CartoonEventKind.SlideEnded)
                {
                    // Point is the centre and Speed the slide's speed where it ends, on meeting the face.
                    slid = energy;
                }
                else if (e.Kind == CartoonEventKind.Impact && e.Normal.X > 0.999f)
                {
                    met = slid;
                    first = double.IsNaN(first) ? met : first;
                }
                else if (e.Kind == CartoonEventKind.TakeOff && e.Normal.X > 0.999f)
                {
                    // Point is the centre and Speed the take-off speed.
                    TestContext.Out.WriteLine($"squash {squashes}: met the face with E = {met:F5} m, left it at t = {e.Time:F4} s with E = {energy:F5} m");
                    Assert.That(energy, Is.LessThanOrEqualTo(met + 1e-6), $"squash {squashes} against the face");
                    firstOut = double.IsNaN(firstOut) ? energy : firstOut;
                    squashes++;
                }
            }
        }

        Assert.That(squashes, Is.GreaterThanOrEqualTo(1), "it squashes against the face");
        Assert.That(first, Is.EqualTo(0.18657).Within(2e-5), "the hand-worked energy it meets the face with");
        Assert.That(firstOut, Is.LessThanOrEqualTo(0.18657 + 2e-5), "the first take-off from the face");
    }

    /// <summary>
    /// The hull body of soak world 5upbysLn2Yk2 set down still on a 62.3 degree slope 1 mm from a box collider's right face
    /// downhill of it (colliders: 0 the slope, 1 the box).
    /// </summary>
    private static Scene HullBesideFace(out BodyId body)
    {
        Vector3 n1 = Vector3.Normalize(new Vector3(-0.88577193f, 0.46412086f, 0f));
        const float face = -0.39392272f;
        ReadOnlySpan<Vector3> points =
        [
            new(0.1f, 0f, -0.05f), new(0.05f, 0.08f, -0.05f), new(-0.06f, 0.07f, -0.05f), new(-0.1f, -0.01f, -0.05f), new(-0.04f, -0.09f, -0.05f), new(0.06f, -0.07f, -0.05f),
            new(0.1f, 0f, 0.05f), new(0.05f, 0.08f, 0.05f), new(-0.06f, 0.07f, 0.05f), new(-0.1f, -0.01f, 0.05f), new(-0.04f, -0.09f, 0.05f), new(0.06f, -0.07f, 0.05f),
        ];
        var style = new CartoonStyle(0.3956044f, 2f, 0.5253961f, 1.609e-5f, 10.719512f, 2f);
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // The slope through (-0.3, 0), running down to the left into the box's face at x = -0.3939.
        scene.Add(ColliderDef.HalfSpace(n1, new Vector3(-0.3f, 0f, 0f)));
        scene.Add(ColliderDef.Box(new Vector3(face - 0.5f, 0f, 0f), new Vector3(0.5f, 1f, 1f)));
        // Set down still with its leftmost vertex (-0.1, -0.01) 1 mm from the face and its lowest point along n1 (the
        // vertex of least n1.v) 0.1 mm above the slope.
        float least = float.PositiveInfinity;
        foreach (Vector3 v in points)
        {
            least = MathF.Min(least, Vector3.Dot(n1, v));
        }

        var start = new Vector3(face + 0.1f + 1e-3f, 0f, 0f);
        start.Y = (1e-4f - least - n1.X * (start.X + 0.3f)) / n1.Y;
        body = scene.Body(new BodyDef { Shape = ShapeDef.ConvexHull(points), Position = start, Style = style });
        return scene;
    }

    /// <summary>
    /// Steps the scene <paramref name="steps"/> times at 60 Hz (2 s unless told); its body must come to rest in the crease
    /// of the first two colliders: no step with more than 32 of the body's events, none ending with it behind world time,
    /// never more than 1e-4 m in a collider, at rest at the end. Returns its gaps to the two colliders.
    /// </summary>
    private static void RunInCrease(Scene scene, BodyId body, out double first, out double second, int steps = 120)
    {
        int most = 0, lagging = 0;
        double deepest = double.PositiveInfinity;
        for (int k = 0; k < steps; k++)
        {
            scene.World.Step(1f / 60f);
            int count = 0;
            foreach (CartoonEvent e in scene.World.Events)
            {
                count += e.Body == body ? 1 : 0;
            }

            most = Math.Max(most, count);
            lagging += scene.World.IsLagging(body) ? 1 : 0;
            deepest = Math.Min(deepest, scene.MinGap(body));
        }

        BodyPose pose = scene.World.GetPose(body);
        first = scene.Gap(body, 0);
        second = scene.Gap(body, 1);
        TestContext.Out.WriteLine($"most events in a step {most}, steps lagging {lagging}, deepest {deepest:E2} m; ends {pose.Mode} at {pose.Center}, axis {pose.PrincipalAxis}, gaps {first:E2} {second:E2}");
        Assert.That(most, Is.LessThanOrEqualTo(32), "events of the body in one step");
        Assert.That(lagging, Is.Zero, "steps that ended with the body behind world time");
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4), "penetration");
        Assert.That(pose.Mode, Is.EqualTo(BodyMode.Rest), "at rest after 2 s");
    }

    /// <summary>
    /// Creates the body still at <paramref name="start"/> in the crease, steps 2 s at 60 Hz and checks every step: no more
    /// than <paramref name="events"/> of its events (the loop spent the whole budget, 151 at this step length), never
    /// lagging world time, never more than 1e-4 m in either collider; and at the end it rests. Returns its centre and
    /// principal axis then, and its gaps to the slope and the wall.
    /// </summary>
    private static Vector3 SetDownAndRun(ShapeDef shape, Vector3 start, DeformationMode deformation, out Vector3 axis, out double slope, out double wall, int events = 32)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = deformation });
        scene.Add(ColliderDef.HalfSpace(Slope, Vector3.Zero));
        scene.Add(ColliderDef.Box(new Vector3(Wall + 0.5f, 0f, 0f), new Vector3(0.5f, 1f, 1f)));
        BodyId body = scene.Body(new BodyDef { Shape = shape, Position = start, Style = Style });
        int most = 0, lagging = 0;
        double deepest = double.PositiveInfinity;
        for (int k = 0; k < 120; k++)
        {
            scene.World.Step(1f / 60f);
            int count = 0;
            foreach (CartoonEvent e in scene.World.Events)
            {
                count += e.Body == body ? 1 : 0;
            }

            most = Math.Max(most, count);
            lagging += scene.World.IsLagging(body) ? 1 : 0;
            deepest = Math.Min(deepest, scene.MinGap(body));
        }

        BodyPose pose = scene.World.GetPose(body);
        TestContext.Out.WriteLine($"most events in a step {most}, steps lagging {lagging}, deepest {deepest:E2} m; ends {pose.Mode} at {pose.Center}, axis {pose.PrincipalAxis}, gaps {scene.Gap(body, 0):E2} {scene.Gap(body, 1):E2}");
        Assert.That(most, Is.LessThanOrEqualTo(events), "events of the body in one step");
        Assert.That(lagging, Is.Zero, "steps that ended with the body behind world time");
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4), "penetration");
        Assert.That(pose.Mode, Is.EqualTo(BodyMode.Rest), "at rest after 2 s");
        axis = pose.PrincipalAxis;
        slope = scene.Gap(body, 0);
        wall = scene.Gap(body, 1);
        return pose.Center;
    }
}
