using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A colliding body between its primary surface and a queued one nearly parallel to it, facing it, closer than the
/// body's height: no push out of the queued plane runs to the far corner of the thin wedge between the two.
/// </summary>
public class NearlyParallelSlotTests
{
    // Soak world donTPhQ5JoF1 (58 km out), cut down to its cause: a 0.15 m cylinder met a diamond hull's face while 3.2 cm
    // into the plane of a face of the diamond below it, 0.11 degrees off parallel to it and facing it (it did not fit the
    // gap). The minimal push out of that plane, never into the primary, ran along the slot to where the two planes cross,
    // depth / sin(angle) away: 13.3 m, out of the 3.55 m room, for a frame. Here a 0.4 m ball bounces at 8 m/s on a floor
    // under a ceiling 0.42 m up, tilted a little: stretched, it is in the ceiling's plane (queued) while it still touches
    // the floor. Before, at 2 degrees the push out of the ceiling's plane carried it 2.3 m sideways in one step (at 0.5
    // degrees its placement out of the ceiling happened to leave it clear; at 0.1 degrees the solve is refused as
    // ill-conditioned and it was squeezed already). Such a push is now refused as squeezed: the ball stays where it
    // bounces.
    [TestCase(2f)]
    [TestCase(-2f)]
    public void BallStretchingUnderANearlyParallelCeiling_StaysWhereItBounces_WhenItTouchesBoth(float tiltDegrees)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-3f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(3f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        float tilt = tiltDegrees * MathF.PI / 180f;
        scene.Add(ColliderDef.HalfSpace(new Vector3(MathF.Sin(tilt), -MathF.Cos(tilt), 0f), new Vector3(0f, 0.42f, 0f)));
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Style = CartoonStyle.Soft, Position = new Vector3(0f, 0.2f, 0f), Velocity = new Vector3(0f, -8f, 0f) });

        double jump = 0.0;
        // Created stretched into the ceiling's plane, the first step places it out of the ceiling (along the ceiling's
        // normal, sideways by its tilt): the moves are counted from there.
        scene.World.Step(1f / 120f);
        float x = scene.World.GetPose(body).Center.X;
        int queued = Queued(scene, body);
        for (int k = 1; k < 120; k++)
        {
            scene.World.Step(1f / 120f);
            queued += Queued(scene, body);

            float next = scene.World.GetPose(body).Center.X;
            jump = Math.Max(jump, Math.Abs(next - x));
            x = next;
        }

        TestContext.Out.WriteLine($"largest sideways move in a step {jump:E3} m, ceiling queued {queued} times");
        Assert.That(queued, Is.GreaterThan(0), "the ceiling is queued while the ball squashes on the floor");
        // Its bounces off the tilted ceiling carry it sideways at a few cm/s (under 1 mm a step).
        Assert.That(jump, Is.LessThan(0.01), "the centre's largest sideways move in one step");
    }

    private static int Queued(Scene scene, BodyId body)
    {
        int count = 0;
        foreach (CartoonEvent e in scene.World.Events)
        {
            count += e.Body == body && e.Kind == CartoonEventKind.ContactQueued && e.Collider == scene.Colliders[3].Id ? 1 : 0;
        }

        return count;
    }
}
