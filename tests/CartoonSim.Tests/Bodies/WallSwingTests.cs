using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>A pair contact with a body whose wall squash swings it toward the other body (docs/model.md, body–body contact).</summary>
[TestFixture]
public sealed class WallSwingTests
{
    private const float Dt = 1f / 60f;

    /// <summary>
    /// Regression (the 300-body ball pit's step 74: a ball thrown off a ball squashing into the wall at 241 m/s). A box
    /// flying down into a wall at 7.1 m/s with a light ball beside it (restitution 0.5 and 0.8): the ball bounces off the
    /// wall first, the box meets it and the wall, and in its collision its squash's turn swings its centre toward the
    /// ball far faster than it moves. Kept in that collision (the wall backs it), the pair contact's opening read the
    /// swing as closing and gave it to the ball, thrown along z at 28 m/s, the pair's energy from 0.49 J to 3.24 J. With
    /// restitution at most 1 and gravity the only force, the pair's energy (kinetic plus potential, read while both fly
    /// free) can only stay or fall: it may rise by no more than float round-off, a millionth of it. (It fails with the
    /// partner-leaves rule alone, PairFallTests; on main 88ada48, before that rule, the box stays in one collision from
    /// step 3 to the end and nothing is thrown.)
    /// </summary>
    [Test]
    public void PairContact_GivesTheOtherBodyNoEnergy_WhenABodySwingsTowardItInAWallSquash()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true });
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1f, 0f, 0f)));
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.15f, 0.1f, 0.1f)), Position = new Vector3(-0.5f, 0f, 0f), Velocity = new Vector3(-5.06178331f, -5.03446627f, 0f), Style = CartoonStyle.Figure1 });
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.12f), Position = new Vector3(-0.72132802f, -0.0611635037f, 0.158253625f), Velocity = new Vector3(-5.74010372f, -4.43385029f, 0f), Style = CartoonStyle.LightAndRigid });
        double start = Energy(w, box) + Energy(w, ball);
        double most = start;
        int free = 0;
        for (int s = 0; s < 12; s++)
        {
            w.Step(Dt);
            if (w.GetPose(box).Mode == BodyMode.FreeSpace && w.GetPose(ball).Mode == BodyMode.FreeSpace)
            {
                most = Math.Max(most, Energy(w, box) + Energy(w, ball));
                free++;
            }
        }

        Assert.That(free, Is.GreaterThanOrEqualTo(3), "both fly free after the collisions");
        Assert.That(most, Is.LessThanOrEqualTo(start * (1.0 + 1e-6)), $"the pair's energy (J), {start} at the start");
    }

    /// <summary>Kinetic plus potential energy (J) of a body, from its velocity and centre.</summary>
    private static double Energy(CartoonWorld w, BodyId id)
    {
        Vector3 v = w.GetMotion(id).Velocity;
        return w.GetMass(id) * ((0.5 * v.LengthSquared()) + (9.81 * w.GetMotion(id).Center.Y));
    }
}
