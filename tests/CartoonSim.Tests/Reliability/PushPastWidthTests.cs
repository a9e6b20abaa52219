using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A push out of pending planes runs no farther than the body is wide along it: the planes stand for their colliders only
/// where they were measured, and a longer push carries the body wholly off that place. Two soak worlds, replayed with only
/// the body that broke (the generated bodies pass through each other, so the others do not touch it).
/// </summary>
public class PushPastWidthTests
{
    /// <summary>
    /// Soak world <c>1giud_WUa_z2</c> (planar, 486 m out): a box body (0.74 x 0.8 m, <c>s_min</c> 0.13, restitution 0)
    /// squashes against a box's right face (x = 0.134) under a thin diamond hull overhanging that face by 0.23 m. At
    /// s = 0.26 it is 3 m tall in the 1.84 m pocket between the floor and the diamond's underside (normals 5.4 degrees off
    /// facing): squeezed. The floor's plane read 1.52 m deep, the underside's 0.24 m clear, and the minimal push off the box
    /// face out of both ran along the thin wedge between the two planes: (13.52, 1.52) m, 8.9 times the depth, under the
    /// ten-per-plane bound; the body was 13.8 m out of the 3.2 m room at t = 1.667 s. Such a push is 1.5 m wider than the
    /// squashed body (0.5 m along it); the body is now served as squeezed. (Nor does it squash that tall any more: its
    /// squash holds where it fills the pocket, <see cref="SquashRoomTests"/>.)
    /// </summary>
    [Test]
    public void SqueezedBox_StaysInTheRoom_WhenTheWedgeBetweenFacingPlanesIsLong()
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
        world.AddCollider(ColliderDef.ConvexHull(diamond, new Vector3(0f, 0.2423757f, 0f) + offset, Quaternion.Identity));
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.37037036f, 0.4f, 0.022402188f)),
            Position = new Vector3(0.67813873f, 0.020904586f, 0f) + offset,
            Velocity = new Vector3(3.9537764f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, 0.00926208f, 0.9999571f),
            Style = new CartoonStyle(0f, 1.5709131f, 0.12990803f, 0.4447105f, 4f, 0.071428575f),
        });

        float farthest = 0f, deepest = 0f;
        for (int step = 0; step < 100; step++)
        {
            if (step == 54)
            {
                world.Gravity = new Vector3(-9.584531f, -2.0911417f, 0f);
            }

            world.Step(step == 77 ? 1f : 1f / 144f);
            Vector3 c = world.GetPose(box).Center - offset;
            farthest = MathF.Max(farthest, MathF.Max(MathF.Abs(c.X), MathF.Abs(c.Y)));
            deepest = MathF.Max(deepest, -world.SignedDistance(box, floor, out _));
        }

        // The room's inner half-width is 1.618 m; before the fix the centre reached x = 13.77 m at step 96. (Squeezed, the
        // box then shared its 1.27 m of excess height between the floor and the diamond, 0.64 m in the floor; its squash
        // now holds where it fills the pocket: SquashRoomTests.)
        Assert.That(farthest, Is.LessThan(1.618f));
        Assert.That(deepest, Is.LessThan(2e-4f));
    }

    /// <summary>
    /// Soak world <c>8hwDUjwmF9B1</c> (planar, a floor half-space 3 m down, a 0.64 x 0.16 m box turned 8.8 degrees, a diamond hull): a box body
    /// (0.32 x 0.74 m) squashing on the box's top-left corner (contact plane (-0.83, 0.56)) with a pending plane 6.1 degrees
    /// off it (n = (-0.88, 0.47), 0.294 m deep) was pushed out of that plane along the corner's plane by 0.294 / sin 6.1
    /// degrees: 2.76 m (9.4 times the depth, under the ten-per-plane bound), off the box, into the floor 2.4 m below, at
    /// t = 6.237 s (2.1 cm deep). A push along the primary longer than the body is wide along it leaves the body off its
    /// contact point: it is now lifted off the primary instead, as where no push along it serves.
    /// </summary>
    [Test]
    public void BoxOnACorner_StaysOnTheCorner_WhenAPendingPlaneIsNearlyParallel()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId floor = world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -3f, 0f)));
        ColliderId corner = world.AddCollider(ColliderDef.Box(new Vector3(0f, -0.15789473f, 0f), new Vector3(0.32000002f, 0.07906316f, 1f), new Quaternion(0f, 0f, 0.076997064f, 0.99703133f)));
        ReadOnlySpan<Vector3> diamond =
        [
            new(0.32542375f, 0f, 0f), new(-0.32542375f, 0f, 0f), new(0f, 0.4835821f, 0f), new(0f, -0.4835821f, 0f),
            new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.16271187f, 0.24179105f, 0.5f),
        ];
        world.AddCollider(ColliderDef.ConvexHull(diamond, new Vector3(0.5041725f, 0f, 0f), Quaternion.Identity));
        // Created overlapping the box and the diamond (it is pushed out).
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.15909056f, 0.36842105f, 0.36764482f)),
            // The seed's values, subnormal ones too (a velocity of 5e-39 m/s still has a direction for the stretch axis).
            Position = new Vector3(-4.6786746E-37f, 0f, 0f),
            Velocity = new Vector3(0f, -5.263517E-39f, 0f),
            Style = new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 1f, 0.5f),
        });

        float deepest = 0f, jump = 0f;
        Vector3 last = world.GetPose(box).Center;
        for (int step = 0; step < 100; step++)
        {
            if (step == 62)
            {
                // The seed's call (a zero velocity change): the body's motion is planned afresh from here.
                world.AddVelocity(box, Vector3.Zero);
            }

            bool longStep = step == 28 || step == 86;
            world.Step(step == 28 ? 5f : step == 86 ? 0.59090906f : 1f / 144f);
            deepest = MathF.Max(deepest, -world.SignedDistance(box, floor, out _));
            Vector3 c = world.GetPose(box).Center;
            // (Step 0 pushes the body out of the box it was created in.)
            jump = longStep || step == 0 ? jump : MathF.Max(jump, Vector3.Distance(c, last));
            last = c;
        }

        // Before the fix the centre jumped 2.76 m in the 1/144 s step 94, to (-1.72, -2.52), 2.1 cm into the floor. The
        // body moves at about 0.5 m/s there: 3.5 mm a step.
        Assert.That(deepest, Is.LessThan(1e-4f));
        Assert.That(jump, Is.LessThan(0.05f));
    }
}
