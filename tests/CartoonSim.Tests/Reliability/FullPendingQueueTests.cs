using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A colliding body queues every other surface it touches (paper §3.6) and is pushed out of their planes; the queue
/// holds <c>PendingContacts.Capacity</c> (8) surfaces, and while it was full (4, before) the search for the next one did
/// not run: a body squashing wide across a tiled floor, the neighbouring tiles queued, grew into the block beside it
/// unseen (docs/model.md, "Decision (eight pending contacts)"; soak world <c>eIUv3ztaITu2</c>).
/// </summary>
public class FullPendingQueueTests
{
    /// <summary>
    /// Five floor tiles 0.2 m wide (their tops at y = 0, centred at x = 0, ±0.2, ±0.4) and a 0.1 m tall block standing on
    /// the right from x = 0.4. A box 0.2 m tall (its principal axis, local x, upright) and 0.18 m wide, dropped at 3 m/s
    /// onto the middle tile, rigid in flight (<c>s_max</c> 1), squashes to <c>s_mid</c> = 1 − (1 − 0.15) · 1 / 1 = 0.15,
    /// where it would be 0.18 / 0.15 = 1.2 m wide. It meets tiles ±1 at half-width 0.1 (s = 0.9), tiles ±2 at 0.3
    /// (s = 0.3) and the block at 0.4 (s = 0.225), the fifth surface: it is queued and the box pushed left along the floor,
    /// its right side on the block's face, so at its maximum squash its centre is at x = 0.4 − 0.6 = −0.2, half its
    /// squashed height (0.1 · 0.15 = 0.015 m) above the tiles. Before: the block was never searched and the box reached
    /// 0.6 − 0.4 = 0.2 m into it.
    /// </summary>
    [Test]
    public void BoxSquashingAcrossTiles_IsPushedOutOfTheBlock_WhenTheBlockIsTheFifthSurfaceItMeets()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId[] tiles = new ColliderId[5];
        float[] at = [0f, -0.2f, 0.2f, -0.4f, 0.4f];
        for (int k = 0; k < tiles.Length; k++)
        {
            // The side tiles half a millimetre low: within the hand-off reach they are queued by their tops (coplanar, the
            // touching corners read as planes facing each other across the middle tile, which held the squash there).
            float top = k == 0 ? 0f : -5e-4f;
            tiles[k] = world.AddCollider(ColliderDef.Box(new Vector3(at[k], top - 0.05f, 0f), new Vector3(0.1f, 0.05f, 1f), Quaternion.Identity));
        }

        ColliderId block = world.AddCollider(ColliderDef.Box(new Vector3(0.6f, 0.05f, 0f), new Vector3(0.2f, 0.05f, 1f), Quaternion.Identity));
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.09f, 0.25f)),
            Position = new Vector3(0f, 0.11f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Velocity = new Vector3(0f, -3f, 0f),
            Style = new CartoonStyle(0.5f, 1f, 0.15f, 0f, 1f, 0.5f),
        });

        double maxSquashTime = double.NaN;
        bool blockQueued = false;
        int queued = 0;
        float deepest = 0f;
        for (int k = 0; k < 240 && double.IsNaN(maxSquashTime); k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                maxSquashTime = e.Body == box && e.Kind == CartoonEventKind.MaxSquash ? e.Time : maxSquashTime;
                queued += e.Body == box && e.Kind == CartoonEventKind.ContactQueued ? 1 : 0;
                blockQueued |= e.Body == box && e.Kind == CartoonEventKind.ContactQueued && e.Collider == block;
            }

            deepest = MathF.Max(deepest, -world.SignedDistance(box, block, out _));
        }

        Assert.That(deepest, Is.LessThan(1e-4f), "in the block");
        Assert.That(maxSquashTime, Is.Not.NaN, "the box reaches its maximum squash within 1 s");
        Assert.That(queued, Is.EqualTo(5), "tiles ±1, tiles ±2, then the block");
        Assert.That(blockQueued, Is.True, "the block is queued");
        BodyPose mid = world.GetPose(box, maxSquashTime);
        Assert.That(mid.Stretch, Is.EqualTo(0.15f).Within(1e-4f));
        Assert.That(mid.Center.X, Is.EqualTo(-0.2f).Within(1e-3f));
        Assert.That(mid.Center.Y, Is.EqualTo(0.1f * 0.15f).Within(1e-4f));
    }
}

/// <summary>The world of soak seed eIUv3ztaITu2 (at the origin; it fails the same 56.7 km up), its cylinder alone.</summary>
public class SquashedPlankPendingTests
{
    /// <summary>
    /// A closed 4 m room of half-spaces, three floor wedges and two diamonds; a cylinder (r = 0.32 m, half-length
    /// 0.148 m, <c>s_min</c> 0.097, restitution 0.68, squash rate 0.32) lands at 1.88 m/s on the big wedge's slope
    /// (n = (0.54, 0.84)) and squashes for a second to a plank 0.64 / 0.145 = 4.4 m wide and 0.3 · 0.145 = 4.3 cm thick
    /// across the room. Queued in turn: the right wall, the left wall, the floor and the middle diamond's bottom vertex;
    /// then at t = 0.9696 s the small wedge's corner poking 4.5 cm out of the big wedge's foot, the fifth surface: with
    /// four at most, it was never searched and the plank lay 2.63 cm inside it from t = 0.983 s to 1.18 s. Queued, the
    /// push out of the floor's plane along the slope carried the plank into that wedge, whose plane there bounded a
    /// second push straight up out of the floor; that one ran the plank's upper end 4.25 cm into the diamond at
    /// t = 1.067 s, which was clear of the first push and never measured again. Each push's pose is now measured against
    /// the colliders of the corner and vertex planes it left out.
    /// </summary>
    [Test]
    public void SquashedCylinder_StaysOutOfEveryCollider_WhenItTouchesFiveSurfacesAtOnce()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(new Vector3(1f, 0f, 0f), new Vector3(-2f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(new Vector3(-1f, 0f, 0f), new Vector3(2f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(new Vector3(0f, 1f, 0f), new Vector3(0f, -2f, 0f)));
        scene.Add(ColliderDef.HalfSpace(new Vector3(0f, -1f, 0f), new Vector3(0f, 2f, 0f)));
        scene.Add(ColliderDef.ConvexHull(Wedge(0.6f, 0.39569545f), new Vector3(0.48398504f, -2f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(Wedge(1f, 1.2889622f), new Vector3(0f, -2f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(Wedge(1f, 0.3f), new Vector3(0f, -2f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(Diamond(0.19962417f, 0.2556701f), new Vector3(0f, -0.034117103f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(Diamond(0.46086955f, 0.17569093f), new Vector3(0f, 0.73002696f, 0f), new Quaternion(0f, 0f, -0.33233237f, 0.9431623f)));
        BodyId cylinder = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.31986737f, 0.14773194f),
            Position = new Vector3(0f, -0.73940873f, 0f),
            Velocity = new Vector3(0.07345916f, 0.007614062f, 0f),
            Orientation = new Quaternion(0f, 0f, -0.10493822f, 0.99447876f),
            Style = new CartoonStyle(0.6799681f, 1f, 0.09739033f, 0.010309278f, 0.32058737f, 1f).WithFriction(9.750001E-31f),
        });

        int queued = 0;
        bool cornerQueued = false;
        double deepest = 0.0;
        int deepestCollider = -1;
        double deepestTime = 0.0;
        for (int k = 0; k < 80; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                queued += e.Kind == CartoonEventKind.ContactQueued ? 1 : 0;
                cornerQueued |= e.Kind == CartoonEventKind.ContactQueued && e.Collider == scene.Colliders[4].Id;
            }

            double gap = scene.MinGap(cylinder, out int which);
            if (-gap > deepest)
            {
                (deepest, deepestCollider, deepestTime) = (-gap, which, scene.World.Time);
            }
        }

        Assert.That(deepest, Is.LessThan(1e-4), $"{deepest} m inside collider {deepestCollider} at t = {deepestTime} s");
        Assert.That(cornerQueued, Is.True, "the small wedge is queued");
    }

    /// <summary>A floor wedge as the soak's generator builds it (planar): x in [−s, s], its top from height h at −s to 0 at s.</summary>
    private static Vector3[] Wedge(float s, float h) =>
        [new(-s, 0f, -1f), new(s, 0f, -1f), new(-s, 0f, 1f), new(s, 0f, 1f), new(-s, h, -1f), new(-s, h, 1f)];

    /// <summary>A diamond hull as the soak's generator builds it (planar): half-width x, half-height y, 1 m deep.</summary>
    private static Vector3[] Diamond(float x, float y) =>
        [new(x, 0f, 0f), new(-x, 0f, 0f), new(0f, y, 0f), new(0f, -y, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.5f * x, 0.5f * y, 0.5f)];
}
