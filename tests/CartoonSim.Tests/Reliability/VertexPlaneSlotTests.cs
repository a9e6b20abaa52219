using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body squashing on a hull's vertex grows along the primary into the narrowing slot between that hull and a second
/// one below it, whose vertex is queued as a plane square to the primary. Inside the second hull, its shortest way out
/// is its top face, which faces the primary head-on: no push serves it (the primary holds the body), so it no longer
/// replaces the vertex's plane, which the push along the primary serves (docs/reliability.md, soak world
/// <c>0H_rSvHXwx_2</c>). Before, the body was left 0.19 m in the second hull and 0.24 m in a box beyond it.
/// </summary>
public class VertexPlaneSlotTests
{
    private static readonly Vector3[] Diamond6 =
    [
        new(0.80689657f, 0f, 0f), new(-0.80689657f, 0f, 0f), new(0f, 0.24451411f, 0f), new(0f, -0.24451411f, 0f),
        new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.40344828f, 0.122257054f, 0.5f),
    ];

    private static readonly Vector3[] Diamond4 =
    [
        new(0.67241377f, 0f, 0f), new(-0.67241377f, 0f, 0f), new(0f, 0.12452106f, 0f), new(0f, -0.12452106f, 0f),
        new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.33620688f, 0.06226053f, 0.5f),
    ];

    /// <summary>
    /// The soak world's scene at t = 15.2949 s: a closed 6.72 m box of box walls; a diamond hull at the origin turned
    /// -2.53 degrees (its right vertex at (0.806, -0.036)), a flatter diamond at (0.166, -0.287) (right vertex at
    /// (0.838, -0.287)), a box 0.51 x 1.01 m at the origin; a cylinder (r 0.25 m, half length 0.266 m, <c>s_min</c>
    /// 0.071, restitution 1) at (1.105, -0.239) moving at (-0.82, 3.01) m/s meets the upper diamond's vertex at 3.1 m/s
    /// 3 ms later, squashes along the normal (0.265, -0.964) and grows along (0.964, 0.265), between the lower diamond's
    /// vertex and the right wall. Through its whole collision it stays out of every collider (within 1e-4 m).
    /// </summary>
    [Test]
    public void CylinderSquashingOnAHullVertex_StaysOutOfTheHullBelow_WhenItGrowsIntoTheSlotBetweenThem()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        var colliders = new[]
        {
            world.AddCollider(ColliderDef.Box(new Vector3(-3.42536f, 0f, 0f), new Vector3(0.06329114f, 3.4886513f, 1f), Quaternion.Identity)),
            world.AddCollider(ColliderDef.Box(new Vector3(3.42536f, 0f, 0f), new Vector3(0.06329114f, 3.4886513f, 1f), Quaternion.Identity)),
            world.AddCollider(ColliderDef.Box(new Vector3(0f, -3.42536f, 0f), new Vector3(3.4886513f, 0.06329114f, 1f), Quaternion.Identity)),
            world.AddCollider(ColliderDef.Box(new Vector3(0f, 3.42536f, 0f), new Vector3(3.4886513f, 0.06329114f, 1f), Quaternion.Identity)),
            world.AddCollider(ColliderDef.ConvexHull(Diamond4, new Vector3(0.16611983f, -0.28700587f, 0f), Quaternion.Identity)),
            world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.25520715f, 0.50371385f, 1f), Quaternion.Identity)),
            world.AddCollider(ColliderDef.ConvexHull(Diamond6, Vector3.Zero, new Quaternion(0f, 0f, -0.022064306f, 0.9997566f))),
        };
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.2501369f, 0.2658228f),
            Position = new Vector3(1.1052653f, -0.23913613f, 0f),
            Orientation = Quaternion.Normalize(new Quaternion(0f, 0f, 0.60721946f, -0.7945341f)),
            Velocity = new Vector3(-0.81944317f, 3.0113664f, 0f),
            Style = new CartoonStyle(1f, 1f, 0.071428575f, 1f, 10.719512f, 6.94e-28f),
        });

        bool impact = false, tookOff = false;
        float deepest = 0f, least = float.MaxValue;
        for (int k = 0; k < 240 && !tookOff; k++)
        {
            world.Step(1f / 1000f);
            foreach (CartoonEvent e in world.Events)
            {
                impact |= e.Body == body && e.Kind == CartoonEventKind.Impact;
                tookOff |= e.Body == body && e.Kind == CartoonEventKind.TakeOff;
            }

            foreach (ColliderId c in colliders)
            {
                deepest = MathF.Max(deepest, -world.SignedDistance(body, c, out _));
            }

            least = MathF.Min(least, world.GetPose(body).Stretch);
        }

        Assert.That(impact && tookOff, Is.True, "the cylinder meets the diamond and takes off within 0.24 s");
        Assert.That(least, Is.LessThan(0.25f), "it squashes into the slot (wider than the 2.7 m room at its s_min)");
        Assert.That(deepest, Is.LessThan(1e-4f), "in a collider");
    }
}
