using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// A rigid box with two local axes equally long looks the same with either as its principal axis: its collision should
/// turn the one nearer the normal line onto it, not a quarter turn about the contact point for nothing.
/// </summary>
public class RigidSymmetricTurnTests
{
    private const float Dt = 1f / 60f;

    [Test]
    [Explicit("Open defect (docs/reliability.md, \"A rigid box turned 90° about a wall's edge\"): the collision lasts 0.7626 s and the cube gains 1.1 mJ/kg after it; the equal-axes fix tried on branch edgepivot-fix breaks SlidingSupportTests")]
    public void RigidCube_TurnsShortAboutAnEdge_WhenItsAxisLiesAlongTheFace()
    {
        // Planar, no body contacts: a rigid cube (half side 0.1 m, friction 1) created at (1.29, 0.30) moving at 0.335 m/s
        // toward a hanging wall (face x = 1.4 m, bottom edge y = 0.25 m). Created at its path's apex, its axis (local x)
        // aligns at once nearly straight down, along the wall's face, and it meets the edge with a face within the first
        // step, at no less than 0.335 m/s. The contact normal is that face's normal, on which one of its local axes lies:
        // that axis taken as principal, the squash turns nothing, and the stretch turns at most 90 degrees (a take-off
        // turns the short way) about the edge, at an arm of at most the half diagonal 0.1 sqrt 2 m, timed at no less than
        // 0.335 m/s: the collision lasts at most 0.14142 (pi / 2) / 0.335 = 0.6631 s. Open: the axis along the face is
        // turned 90 degrees onto the normal first, and the cube pivots under the edge for 0.7626 s, gravity off, until
        // the floor is queued and its centre jumps 4.5 cm in one step; it gains 1.1 mJ/kg in the step after its take-off.
        // With the equal-axes rule tried on branch edgepivot-fix it passes (0.2645 s, 7.4 mm a step at most).
        var w = new CartoonWorld(new WorldDef { BodyContacts = false, Deformation = DeformationMode.Planar });
        w.AddCollider(ColliderDef.Floor());
        ColliderId wall = w.AddCollider(ColliderDef.Box(new Vector3(1.5f, 1.25f, 0f), new Vector3(0.1f, 1f, 1f)));
        BodyId cube = w.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.1f, 0.1f)),
            Position = new Vector3(1.29f, 0.30f, 0f),
            Velocity = new Vector3(0.335f, 0f, 0f),
            Style = CartoonStyle.Rigid.WithFriction(1f),
        });

        const float G = 9.81f;
        double impact = double.NaN;
        double takeOff = double.NaN;
        Vector3 previous = w.GetPose(cube).Center;
        float energy = (0.5f * 0.335f * 0.335f) + (G * previous.Y);
        float widestCollisionStep = 0f;
        for (int k = 1; k <= 60; k++)
        {
            BodyMode before = w.GetMode(cube);
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Collider == wall && e.Kind == CartoonEventKind.Impact && double.IsNaN(impact))
                {
                    impact = e.Time;
                }
                else if (e.Collider == wall && e.Kind == CartoonEventKind.TakeOff && double.IsNaN(takeOff))
                {
                    takeOff = e.Time;
                }
            }

            Vector3 center = w.GetPose(cube).Center;
            if (before == BodyMode.Collision && w.GetMode(cube) == BodyMode.Collision && double.IsNaN(takeOff))
            {
                // Within the collision with the wall's edge.
                widestCollisionStep = MathF.Max(widestCollisionStep, Vector3.Distance(center, previous));
            }

            if (w.GetMode(cube) != BodyMode.Collision)
            {
                // Out of a collision (in one the velocity is the planned outgoing one, not the pose's motion).
                float v = w.GetMotion(cube).Velocity.Length();
                float now = (0.5f * v * v) + (G * center.Y);
                Assert.That(now, Is.LessThanOrEqualTo(energy + 1e-4f), $"step {k}: energy gained");
                energy = now;
            }

            previous = center;
        }

        TestContext.Out.WriteLine($"impact {impact:F5} s, take-off {takeOff:F5} s, widest collision step {widestCollisionStep:F5} m");
        Assert.That(impact, Is.LessThan(Dt), "meets the edge in the first step");
        Assert.That(takeOff - impact, Is.LessThanOrEqualTo(0.6631), "no turn onto the normal: at most the stretch half's 90 degrees");
        // The turn about the edge carries the centre at |v_in| (5.6 mm a step) and the pose's push onto the contact
        // plane adds to it; open, the centre jumps 4.5 cm in one step where the floor is queued.
        Assert.That(widestCollisionStep, Is.LessThan((2f * 0.3353f * Dt) + 1e-3f), "the centre moves on continuously");
        Assert.That(w.GetMode(cube), Is.EqualTo(BodyMode.Rest), "fallen from the edge, it rests on the floor");
    }
}
