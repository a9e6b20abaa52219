using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The take-off lift off a plane within 30 degrees of level moves the centre along the normal (model.md, "Decision
/// (take-off lift)"): whatever digs the free pose into that plane while the lift is on raises the centre, and where the
/// collider is no longer under the body when the lift ends the flight goes on from the lifted centre. Open defect
/// (docs/reliability.md, "Open defects": the take-off lift raises a body whose turn digs into a near-level corner's plane).
/// </summary>
public class TakeOffTurnLiftTests
{
    /// <summary>
    /// Planar, g = 9.81: a 1 m box whose top-right corner is at (0.5, 0), and a thin box (0.3 x 0.1 m, bottom at
    /// y = 0.24) over it. A rigid diamond hull (0.32 x 0.77 m, its axis the short one, restitution 1, `s_min` 0.5,
    /// friction 0), created falling straight down at 0.13 m/s, axis vertical, meets the corner with its lower-left face
    /// (normal (0.384, 0.923), 22.6 degrees from up) at 0.150 m/s. With the thin box over its left tip (which its
    /// collision's clockwise turn raises) it leaves at 0.379 s at 0.163 m/s, (0.115, 0.114), its axis 20 degrees off its
    /// velocity. Its flight turns the axis on through the apex (37.5 degrees in 17 ms), swinging its right tip down past
    /// the corner, below the corner's plane; the lift holds it out of that plane along the normal (the centre 5 cm up
    /// within one 1/240 s step) and ends at the apex with no contact, the flight going on from the lifted centre:
    /// 0.719 J/kg at the take-off, 1.212 J/kg after (+0.49 J/kg). Not the take-off's start turn: the flight is not near
    /// its apex at the take-off (0.114 m/s up, a quarter window 0.106 m/s), and keeping any start turn out of the lift's
    /// plane (the candidate fix) leaves every figure here unchanged.
    /// </summary>
    [Test]
    [Explicit("open defect: the lift along a near-level normal raises the centre (docs/reliability.md, Open defects)")]
    public void DiamondLeavingABoxCornerSlowly_KeepsItsTakeOffEnergy_WhenItsFlightTurnDigsPastTheCorner()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(0.5f, 0.5f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0.3f, 0.29f, 0f), new Vector3(0.15f, 0.05f, 1f), Quaternion.Identity));
        Vector3[] diamond =
        {
            new(0.16f, 0f, -0.5f), new(0.16f, 0f, 0.5f), new(-0.16f, 0f, -0.5f), new(-0.16f, 0f, 0.5f),
            new(0f, 0.385f, -0.5f), new(0f, 0.385f, 0.5f), new(0f, -0.385f, -0.5f), new(0f, -0.385f, 0.5f),
        };
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(diamond),
            Position = new Vector3(0.6925f, 0.0805f, 0f),
            Velocity = new Vector3(0f, -0.13f, 0f),
            Style = new CartoonStyle(1f, 1f, 0.5f, 0f, 20f, 0f).WithFriction(0f),
        });

        double takeOffEnergy = double.NaN, takeOffTime = double.NaN;
        double after = double.NaN;
        for (int k = 0; k < 96 && double.IsNaN(after); k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body && e.Kind == CartoonEventKind.TakeOff && double.IsNaN(takeOffTime))
                {
                    takeOffEnergy = 0.5 * e.Speed * e.Speed + 9.81 * e.Point.Y;
                    takeOffTime = e.Time;
                }
            }

            if (!double.IsNaN(takeOffTime) && !world.IsLifted(body) && world.GetPose(body).Mode == BodyMode.FreeSpace)
            {
                // The first step end after the take-off with the lift over.
                after = 0.5 * world.GetMotion(body).Velocity.LengthSquared() + 9.81 * world.GetPose(body).Center.Y;
            }
        }

        TestContext.Out.WriteLine($"take-off at {takeOffTime:F6} s, {takeOffEnergy:F5} J/kg; lift over by {world.Time:F6} s: {after:F5} J/kg");
        Assert.That(takeOffTime, Is.EqualTo(0.37903).Within(1e-4), "the collision on the corner ends in a take-off");
        // Ballistic once the lift is over: the take-off's energy (float round-off on the centre's height).
        Assert.That(after, Is.EqualTo(takeOffEnergy).Within(1e-3), "energy after the lift (J/kg)");
    }
}
