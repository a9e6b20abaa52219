using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body squashing against its primary grows across the normal (by 1/s in a plane). Between two queued surfaces that
/// face each other across that growth it squashes no deeper than fills the room between them, and gives way where the
/// room narrows (docs/model.md, "Decision (the squash fills its room)"). Before, it kept the squash its collision gave
/// it and reached into both surfaces: 1 m into each wall of a 1 m room, 0.63 m into the floor under an overhang.
/// </summary>
public class SquashRoomTests
{
    /// <summary>
    /// A box 0.2 m tall (its principal axis, local x, upright) and 0.6 m wide, 0.1 m right of the middle of a 1 m room,
    /// dropped at 3 m/s onto the floor: rigid in flight (<c>s_max</c> 1), its collision squashes it to
    /// <c>s_mid</c> = 1 − (1 − 0.2) · 1 / 1 = 0.2, where it would be 0.6 / 0.2 = 3 m wide. It reaches the right wall at
    /// 0.1 + 0.3 / s = 0.5 (s = 0.75), is pushed left along the floor as it grows, and reaches the left wall when
    /// 0.6 / s = 1 m: s = 0.6. There it holds, touching both walls, its centre at x = 0, half its squashed height
    /// (0.1 · 0.6 = 0.06 m) above the floor. Before: s = 0.2, 3 m wide, 1 m into each wall (the two walls sharing the
    /// overlap, soak world <c>2oj7jDO2dx-1</c>'s fix).
    /// </summary>
    [Test]
    public void BoxSquashingBetweenTwoWalls_HoldsItsSquash_WhereItFillsTheRoom()
    {
        (BodyPose mid, float least, float deepest) = SquashInRoom(DeformationMode.Planar, 0f);
        Assert.That(mid.Stretch, Is.EqualTo(0.6f).Within(1e-4f));
        Assert.That(least, Is.EqualTo(0.6f).Within(1e-4f), "the squash never goes deeper than fills the room");
        Assert.That(mid.Center.X, Is.EqualTo(0f).Within(1e-3f));
        // The bounce is vertical: no turn, the box lies flat on the floor.
        Assert.That(mid.Center.Y, Is.EqualTo(0.1f * 0.6f).Within(1e-4f));
        Assert.That(deepest, Is.LessThan(1e-4f), "in a wall");
    }

    /// <summary>
    /// The box and room above with the right wall leaning back 12 degrees from upright (its normal (−cos 12°, sin 12°),
    /// 168 degrees from the left wall's, as a diamond hull's face meets another hull's vertex plane in soak world
    /// <c>atKI2SNgIeX1</c>): the room is still 1 m wide at the floor, where the box's lower corners reach both walls, so
    /// it holds at s = 0.6 again, centre at x = 0, 0.06 m up. Before, two planes more than 8 degrees off opposite were no
    /// room: the box squashed on to s = 0.2 and was pushed out of the room up the leaning wall (its centre at (1.0, 9.4) at its
    /// maximum squash).
    /// </summary>
    [Test]
    public void BoxSquashingBetweenAWallAndALeaningWall_HoldsItsSquash_WhereItFillsTheRoom()
    {
        (BodyPose mid, float least, float deepest) = SquashInRoom(DeformationMode.Planar, 12f);
        Assert.That(mid.Stretch, Is.EqualTo(0.6f).Within(1e-4f));
        Assert.That(least, Is.EqualTo(0.6f).Within(1e-4f), "the squash never goes deeper than fills the room");
        Assert.That(mid.Center.X, Is.EqualTo(0f).Within(1e-3f));
        Assert.That(mid.Center.Y, Is.EqualTo(0.1f * 0.6f).Within(1e-4f));
        Assert.That(deepest, Is.LessThan(1e-4f), "in a wall");
    }

    /// <summary>
    /// The box and room above with the right wall leaning back 18 degrees (its normal (−cos 18°, sin 18°), 162 degrees
    /// from the left wall's: further off opposite than two planes that face each other, 14 degrees). Across the floor,
    /// where the squash grows, the two walls still face each other head-on and the room at the floor is 1 m: the box
    /// holds at s = 0.6 again, centre at x = 0, 0.06 m up. Before, the walls were no room: the box squashed on to s = 0.2
    /// and was pushed along the floor out of one wall into the other (a hull's vertex plane square to the primary and a
    /// wall 15 degrees off, soak world <c>0H_rSvHXwx_2</c>, 2.7 m into the wall).
    /// </summary>
    [Test]
    public void BoxSquashingBetweenAWallAndAWallLeaning18Degrees_HoldsItsSquash_WhereItFillsTheRoom()
    {
        (BodyPose mid, float least, float deepest) = SquashInRoom(DeformationMode.Planar, 18f);
        Assert.That(mid.Stretch, Is.EqualTo(0.6f).Within(1e-4f));
        Assert.That(least, Is.EqualTo(0.6f).Within(1e-4f), "the squash never goes deeper than fills the room");
        Assert.That(mid.Center.X, Is.EqualTo(0f).Within(1e-3f));
        Assert.That(mid.Center.Y, Is.EqualTo(0.1f * 0.6f).Within(1e-4f));
        Assert.That(deepest, Is.LessThan(1e-4f), "in a wall");
    }

    /// <summary>
    /// The same box and room in volume: the lateral scale is 1/sqrt s, so the box is 0.6 / sqrt 0.2 = 1.34 m wide at
    /// <c>s_mid</c> and fills the 1 m room at sqrt s = 0.6, s = 0.36 (it reaches the right wall at 0.1 + 0.3 / sqrt s = 0.5,
    /// s = 0.5625, first); its centre then lies midway, 0.1 · 0.36 = 0.036 m above the floor.
    /// </summary>
    [Test]
    public void BoxSquashingBetweenTwoWallsInVolume_HoldsItsSquash_WhereItFillsTheRoom()
    {
        (BodyPose mid, _, float deepest) = SquashInRoom(DeformationMode.Volume, 0f);
        Assert.That(mid.Stretch, Is.EqualTo(0.36f).Within(1e-4f));
        Assert.That(mid.Center.X, Is.EqualTo(0f).Within(1e-3f));
        Assert.That(mid.Center.Y, Is.EqualTo(0.1f * 0.36f).Within(1e-4f));
        Assert.That(deepest, Is.LessThan(1e-4f), "in a wall");
    }

    /// <summary>
    /// The box above (0.2 m tall, 0.6 m wide, 0.1 m right of the middle, dropped at 3 m/s onto the floor, <c>s_mid</c>
    /// 0.2) between an upright right wall at x = 0.5 and, on the left, an overhang leaning 45 degrees over the floor: the
    /// plane through (−0.5, 0) with normal (cos 45°, −sin 45°), x ≥ −0.5 + y. The two are 45 degrees apart, neither facing
    /// the other nor both upright on the floor, but the three close a pocket (the push along the floor out of one runs
    /// into the other, the push off the floor into the overhang). The box reaches the wall at 0.1 + 0.3 / s = 0.5
    /// (s = 0.75) and is pushed left; its top corner meets the overhang where 0.6 / s = 1 − 0.2 s, the room at its top
    /// (0.2 s up): s = (1 − sqrt(1 − 0.48)) / 0.4 = 0.69722. There it holds, from x = −0.5 + 0.2 s = −0.36056 to the wall:
    /// centre (0.06972, 0.1 s = 0.06972). Before, two planes 45 degrees apart were no room: it squashed on to s = 0.2
    /// (3 m wide) and reached into the wall and the overhang (soak world <c>5LjJ1VsQ6SY2</c>: a wall and a box's bottom
    /// over a slope, 0.68 m into the wall).
    /// </summary>
    [Test]
    public void BoxSquashingUnderAnOverhangBesideAWall_HoldsItsSquash_WhereItFillsThePocket()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        float c45 = MathF.Sqrt(0.5f);
        ColliderId overhang = world.AddCollider(ColliderDef.HalfSpace(new Vector3(c45, -c45, 0f), new Vector3(-0.5f, 0f, 0f)));
        ColliderId wall = world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.5f, 0f, 0f)));
        BodyId box = DropBox(world);

        (BodyPose mid, float least, float deepest) = StepToMaxSquash(world, box, overhang, wall);
        TestContext.Out.WriteLine($"mid stretch {mid.Stretch}, least {least}, centre {mid.Center}, deepest {deepest:E2} m");
        Assert.That(mid.Stretch, Is.EqualTo(0.69722f).Within(1e-4f));
        Assert.That(least, Is.EqualTo(0.69722f).Within(1e-4f), "the squash never goes deeper than fills the pocket");
        Assert.That(mid.Center.X, Is.EqualTo(0.06972f).Within(1e-3f));
        Assert.That(mid.Center.Y, Is.EqualTo(0.06972f).Within(1e-4f));
        Assert.That(deepest, Is.LessThan(1e-4f), "in the wall or the overhang");
    }

    /// <summary>
    /// The same box in a 4 m room: 3 m wide at <c>s_mid</c> = 0.2, it fits, touches no wall and squashes the paper's
    /// depth (the hold acts only between two queued surfaces it would not fit between).
    /// </summary>
    [Test]
    public void BoxSquashingInARoomWiderThanItsSquash_SquashesThePapersDepth()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(2f, 0f, 0f)));
        BodyId box = DropBox(world);

        double maxSquashTime = FirstEvent.StepUntil(world, box, CartoonEventKind.MaxSquash, 1f / 240f, 240);

        Assert.That(maxSquashTime, Is.Not.NaN, "the box reaches its maximum squash within 1 s");
        BodyPose mid = world.GetPose(box, maxSquashTime);
        Assert.That(mid.Stretch, Is.EqualTo(0.2f).Within(1e-4f));
        Assert.That(mid.Center.X, Is.EqualTo(0.1f).Within(1e-4f));
    }

    /// <summary>
    /// Soak world <c>1giud_WUa_z2</c> (planar, 486 m out), replayed with only the body that broke: a box body
    /// (0.74 x 0.8 m, <c>s_min</c> 0.13, restitution 0) squashes against a box's right face (x = 0.134) under a thin
    /// diamond hull overhanging that face by 0.23 m; it queues the floor (top at y = −1.6178) at t = 1.6224 s and the
    /// diamond's underside (5.4 degrees off facing the floor, y = 0.2210 at the face, rising 0.094 per metre out to the
    /// tip) at 1.6285 s. The pocket is 1.839 m tall at the face: the 0.8 m box fills it upright at s = 0.8 / 1.839 = 0.435.
    /// Before, it squashed on to s = 0.257, 3.1 m tall, and shared the excess between the two: 0.24 m in the floor and
    /// 0.20 m in the diamond at 1.639 s, 0.63 m in the floor by 1.66 s. Now it holds there (0.434: touching the underside
    /// a little right of the face, where the pocket is taller) and gives way to 0.4365 as its turn carries it toward
    /// the face, where the pocket is lower.
    /// </summary>
    [Test]
    public void BoxSquashedUnderAnOverhang_StaysOutOfTheFloor_WhenThePocketIsShorterThanItsSquash()
    {
        var offset = new Vector3(0f, -486.23785f, 0f);
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(-1.759258f, 0f, 0f) + offset, new Vector3(0.14141414f, 1.9006722f, 1f)));
        world.AddCollider(ColliderDef.Box(new Vector3(1.759258f, 0f, 0f) + offset, new Vector3(0.14141414f, 1.9006722f, 1f)));
        ColliderId floor = world.AddCollider(ColliderDef.Box(new Vector3(0f, -1.759258f, 0f) + offset, new Vector3(1.9006722f, 0.14141414f, 1f)));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 1.759258f, 0f) + offset, new Vector3(1.9006722f, 0.14141414f, 1f)));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 0.068844415f, 0f) + offset, new Vector3(0.13431157f, 0.2876167f, 1f)));
        ReadOnlySpan<Vector3> diamond =
        [
            new(0.36090365f, 0f, 0f), new(-0.36090365f, 0f, 0f), new(0f, 0.034059875f, 0f), new(0f, -0.034059875f, 0f),
            new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.18045183f, 0.017029937f, 0.5f),
        ];
        ColliderId overhang = world.AddCollider(ColliderDef.ConvexHull(diamond, new Vector3(0f, 0.2423757f, 0f) + offset, Quaternion.Identity));
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.37037036f, 0.4f, 0.022402188f)),
            Position = new Vector3(0.67813873f, 0.020904586f, 0f) + offset,
            Velocity = new Vector3(3.9537764f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, 0.00926208f, 0.9999571f),
            Style = new CartoonStyle(0f, 1.5709131f, 0.12990803f, 0.4447105f, 4f, 0.071428575f),
        });

        float inFloor = 0f, inOverhang = 0f, least = float.MaxValue;
        for (int step = 0; step < 200; step++)
        {
            if (step == 54)
            {
                world.Gravity = new Vector3(-9.584531f, -2.0911417f, 0f);
            }

            world.Step(step == 77 ? 1f : 1f / 144f);
            inFloor = MathF.Max(inFloor, -world.SignedDistance(box, floor, out _));
            inOverhang = MathF.Max(inOverhang, -world.SignedDistance(box, overhang, out _));
            least = step > 77 ? MathF.Min(least, world.GetPose(box).Stretch) : least;
        }

        TestContext.Out.WriteLine($"least stretch {least}, at most {inFloor:E2} m in the floor and {inOverhang:E2} m in the overhang");
        Assert.That(least, Is.EqualTo(0.435f).Within(0.002f), "the squash holds where the box fills the pocket");
        // (The random worlds' penetration tolerance, 0.1 mm.)
        Assert.That(inFloor, Is.LessThan(1e-4f), "in the floor");
        Assert.That(inOverhang, Is.LessThan(1e-4f), "in the overhang");
    }

    /// <summary>
    /// Drops the box of these tests (0.2 m tall, 0.6 m wide, 0.1 m right of the middle, at 3 m/s) into the 1 m room with
    /// its right wall leaning back <paramref name="leanDegrees"/> from upright, and steps it at 240 Hz to its maximum
    /// squash: the pose then, the least stretch on the way and the deepest it reached into either wall.
    /// </summary>
    private static (BodyPose Mid, float Least, float Deepest) SquashInRoom(DeformationMode mode, float leanDegrees)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = mode });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        ColliderId left = world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-0.5f, 0f, 0f)));
        float lean = leanDegrees * MathF.PI / 180f;
        Vector3 rightNormal = leanDegrees == 0f ? -Vector3.UnitX : new Vector3(-MathF.Cos(lean), MathF.Sin(lean), 0f);
        ColliderId right = world.AddCollider(ColliderDef.HalfSpace(rightNormal, new Vector3(0.5f, 0f, 0f)));
        BodyId box = DropBox(world);

        return StepToMaxSquash(world, box, left, right);
    }

    /// <summary>Creates the box of these tests: 0.2 m tall (its principal axis, local x, upright), 0.6 m wide, 0.1 m right of the middle, dropped at 3 m/s, rigid in flight.</summary>
    private static BodyId DropBox(CartoonWorld world) =>
        world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.3f, 0.25f)),
            Position = new Vector3(0.1f, 0.11f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Velocity = new Vector3(0f, -3f, 0f),
            Style = new CartoonStyle(0.5f, 1f, 0.2f, 0f, 1f, 0.5f),
        });

    /// <summary>
    /// Steps <paramref name="box"/>'s world at 240 Hz to its maximum squash (within 1 s): the pose then, the least stretch
    /// on the way and the deepest it reached into <paramref name="a"/> or <paramref name="b"/>.
    /// </summary>
    private static (BodyPose Mid, float Least, float Deepest) StepToMaxSquash(CartoonWorld world, BodyId box, ColliderId a, ColliderId b)
    {
        double maxSquashTime = double.NaN;
        float deepest = 0f, least = float.MaxValue;
        for (int k = 0; k < 240 && double.IsNaN(maxSquashTime); k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                maxSquashTime = e.Body == box && e.Kind == CartoonEventKind.MaxSquash ? e.Time : maxSquashTime;
            }

            deepest = MathF.Max(deepest, MathF.Max(-world.SignedDistance(box, a, out _), -world.SignedDistance(box, b, out _)));
            least = MathF.Min(least, world.GetPose(box).Stretch);
        }

        Assert.That(maxSquashTime, Is.Not.NaN, "the box reaches its maximum squash within 1 s");
        return (world.GetPose(box, maxSquashTime), least, deepest);
    }
}
