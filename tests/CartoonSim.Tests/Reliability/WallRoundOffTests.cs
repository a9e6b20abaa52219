using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>3_OD0di53j62</c> (planar, 10 km out): a box collider turned 2.8e-40 rad has a left face whose
/// normal is 5.5e-40 off the horizontal, so gravity pressed onto it by 5.4e-39 m/s² and the collision pose read the
/// face as a slope, not a wall. A diamond hull left in the collision it had there at no speed, met the face again at
/// once, at no speed, touching it with the tip across its axis; the turn planned from there (a half turn about the
/// tip) ends with the centre at its impact height, so its rise was round-off, and its sign picked the rule: above the
/// impact speed's reach (0) the pose kept the centre's height, else it turned down about the tip. At 30 Hz the rise was
/// +8.5e-8 m (held), at 60 Hz -5.1e-8 m (turned down), the pose a frame-rate push apart: 2 cm apart at t = 1.83 s.
/// A face that gravity presses onto by under 1e-7 of |g| (about the round-off of a unit normal's components) is now a wall: the pose keeps the centre's height.
/// </summary>
public class WallRoundOffTests
{
    // The diamond of the soak world: its tip (0, -0.2857143) along its local y is across its principal axis (local x).
    private static readonly Vector3[] Diamond =
    [
        new(0f, 0f, -0.33333334f), new(0f, 0.2857143f, 0f), new(0.2962963f, 0f, 0f), new(0f, 0f, 0.33333334f),
        new(0f, -0.2857143f, 0f), new(-0.2962963f, 0f, 0f),
    ];

    private const float HalfWidth = 0.1451209f;
    private const float Height = 0.48f;

    [TestCase(30, -2.75634e-40f, 0f, Description = "The soak world's turn: the turn's rise is -3.4e-8 m, read as a slope on main (it turned down 0.266 m).")]
    [TestCase(60, -2.75634e-40f, 0f)]
    [TestCase(30, -2.75634e-40f, 1e-7f, Description = "Turned 1e-7 rad more: the rise is +6e-13 m, held on main.")]
    [TestCase(60, -2.75634e-40f, 1e-7f)]
    public void CollisionFromStill_KeepsItsHeight_WhenTheWallIsTiltedUnderRoundOff(int rate, float wallTurn, float bodyTurn)
    {
        // The wall's left face at x = 10000 - 0.1451209; the diamond stands still with its axis up (turned a quarter
        // about z) and its tip on the face at y = 0.48 (the centre 0.2857 m left of it, rounded at 10 km to 0.5 mm,
        // pushed out where it overlaps). It meets the face at once at no speed; the collision turns its axis over toward
        // the normal line for 2.6 s. On a wall the pose keeps the centre at its impact height: after 1 s, with the axis
        // turned 68 degrees (about the tip, the centre would be 0.2857 sin 68 = 0.266 m lower), the centre is at 0.48.
        var offset = new Vector3(10000f, 0f, 0f);
        var world = new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar });
        ColliderId wall = world.AddCollider(ColliderDef.Box(offset, new Vector3(HalfWidth, 0.825f, 1f), new Quaternion(0f, 0f, wallTurn, 1f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(Diamond),
            Position = offset + new Vector3(-HalfWidth - 0.2857143f, Height, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f + bodyTurn),
            // The soak world's style without its free-flight stretch (s_max 1), which would narrow it off the face as it falls.
            Style = new CartoonStyle(0.5f, 1f, 0.2f, 0f, 1f, 0.5f),
        });

        int impacts = 0;
        float impactSpeed = float.NaN;
        for (int f = 0; f < rate; f++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == body)
                {
                    Assert.That(e.Collider, Is.EqualTo(wall), "impact on the wall");
                    impacts++;
                    impactSpeed = e.Speed;
                }
            }
        }

        Double3 center = world.ExactCenter(body);
        Vector3 axis = world.GetDeformation(body).PrincipalAxis;
        Assert.That(impacts, Is.EqualTo(1), "impacts");
        Assert.That(impactSpeed, Is.EqualTo(0f).Within(1e-6f), "impact speed (m/s)");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Collision), "mode at t = 1 s");
        Assert.That(MathF.Atan2(-axis.X, axis.Y), Is.EqualTo(1.193).Within(0.01), "axis turned toward the normal line (rad)");
        Assert.That(center.Y, Is.EqualTo(Height).Within(1e-5), "centre height (m)");
    }
}
