using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The take-off lift off a box or hull holds the free pose out of the collider itself, along the lift's direction, and
/// only until the pose is clear of it (model.md, "Decision (take-off lift)"): a flight turn that swings a tip past a
/// corner's edge below the corner's plane is not lifted, and what the flight brings back onto the corner is met by the
/// time of impact on the path. Fixed defect (docs/reliability.md: the take-off lift raises a body whose turn digs into a
/// near-level corner's plane).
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
    /// plane (the candidate fix) left every figure here unchanged. Now the free pose at the take-off is 8.1 cm clear of
    /// the box itself (only the corner's plane cuts it), so the lift ends at once; the flight's turn swings the face back
    /// onto the corner at 0.3923 s, a contact the time of impact finds on the path, and the energy never exceeds the
    /// take-off's.
    /// </summary>
    [Test]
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
        double highest = double.NegativeInfinity;
        int checkedSteps = 0;
        for (int k = 0; k < 240 && checkedSteps < 60; k++)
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

            if (double.IsNaN(takeOffTime))
            {
                continue;
            }

            // Kinetic energy and the centre's height, whatever the mode (a collision reports no velocity: its height alone).
            double energy = 0.5 * world.GetMotion(body).Velocity.LengthSquared() + 9.81 * world.GetPose(body).Center.Y;
            highest = Math.Max(highest, energy);
            checkedSteps++;
            if (double.IsNaN(after) && !world.IsLifted(body) && world.GetPose(body).Mode == BodyMode.FreeSpace)
            {
                // The first step end after the take-off with the lift over.
                after = energy;
            }
        }

        TestContext.Out.WriteLine($"take-off at {takeOffTime:F6} s, {takeOffEnergy:F5} J/kg; lift over: {after:F5} J/kg; at most {highest:F5} J/kg over {checkedSteps} step ends");
        Assert.That(takeOffTime, Is.EqualTo(0.37903).Within(1e-4), "the collision on the corner ends in a take-off");
        // Ballistic once the lift is over: the take-off's energy (float round-off on the centre's height).
        Assert.That(after, Is.EqualTo(takeOffEnergy).Within(1e-3), "energy after the lift (J/kg)");
        // Before, the lift carried the centre 5 cm up as the turn dug into the corner's plane: 1.212 J/kg from 0.3958 s.
        Assert.That(highest, Is.LessThanOrEqualTo(takeOffEnergy + 1e-3), "energy over the next quarter second (J/kg)");
    }

    // The lift's depth into the collider (CartoonWorld.LiftColliderDepth), worked by hand: a 1 m box whose top-right
    // corner is at (0.5, 0) (its top face the take-off plane y = 0, normal and lift direction +y), and a 0.2 m square body.
    private static float LiftDepth(Vector3 center, float turn, out float planeLift)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(0.5f, 0.5f, 1f), Quaternion.Identity));
        ShapeDef square = ShapeDef.Box(new Vector3(0.1f, 0.1f, 0.5f));
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, turn);
        var local = Affine.FromRotationScale(q, Vector3.One, Vector3.Zero);
        // The plane's overlap: the lowest corner's depth below y = 0.
        float half = 0.1f * (MathF.Abs(MathF.Cos(turn)) + MathF.Abs(MathF.Sin(turn)));
        planeLift = half - center.Y;
        // (The first collider of a new world is slot 0.)
        return world.LiftColliderDepth(square, new Double3(center.X, center.Y, center.Z), local, 0, 0.0, Vector3.UnitY, planeLift);
    }

    [Test]
    public void LiftDepth_IsTheDepthIntoTheCollider_WhenATurnedFaceCutsItsCorner()
    {
        // Turned 45 degrees about (0.55, 0.05): the lowest vertex (0.55, -0.0914) is past the edge, outside the box; the
        // lower-left face (normal (-1, -1)/sqrt 2, 0.1 m from the centre) has the corner 0.1/sqrt 2 = 0.0707 m from the
        // centre along its normal, inside. Moved up by t the corner is on the face where (0.1 + t)/sqrt 2 = 0.1:
        // t = 0.1 (sqrt 2 - 1) = 0.0414214 (the corner is the box's deepest point along (1, 1)). The plane's overlap is
        // 0.1 sqrt 2 - 0.05 = 0.0914214.
        float depth = LiftDepth(new Vector3(0.55f, 0.05f, 0f), MathF.PI / 4f, out float plane);

        Assert.That(plane, Is.EqualTo(0.0914214f).Within(1e-6f), "the plane's overlap");
        // The cast stops within a tenth of a contact tolerance of the contact, over its closing rate (1/sqrt 2), above it.
        Assert.That(depth, Is.EqualTo(0.0414214f).Within(2e-6f));
    }

    [Test]
    public void LiftDepth_IsZero_WhenOnlyTheCornersPlaneCutsThePose()
    {
        // Unturned at (0.65, 0.05): the square spans x 0.55-0.75, past the box's right face at x = 0.5, and reaches
        // 0.05 m below the top's plane.
        float depth = LiftDepth(new Vector3(0.65f, 0.05f, 0f), 0f, out float plane);

        Assert.That(plane, Is.EqualTo(0.05f).Within(1e-6f));
        Assert.That(depth, Is.EqualTo(0f));
    }

    [Test]
    public void LiftDepth_IsThePlanesOverlapExactly_WhenTheBodyMeetsAFace()
    {
        // Unturned at (0.2, 0.05), over the top face: the depth into the box is the plane's, to the bit (a ball hopping
        // on a box's top keeps its path).
        float depth = LiftDepth(new Vector3(0.2f, 0.05f, 0f), 0f, out float plane);

        Assert.That(depth, Is.EqualTo(plane));
        Assert.That(depth, Is.EqualTo(0.05f).Within(1e-6f));
    }
}
