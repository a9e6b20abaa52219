using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>2zYXo2FAvAV1</c>: a body on a box's corner steeper than 45 degrees from level, where friction cannot
/// hold it and an edge or a corner has no plane to slide along, skims off at the bounce floor (1 mm/s along the normal).
/// Gravity brings it back a fraction of a millisecond later, with the speed it gained down the slope meanwhile. When the
/// collision planned for that take-off would raise the centre (its turn about the contact point) the energy rule takes
/// the speed back and the collision is rebuilt at the bounce floor; the take-off keeps what the rebuilt collision's rise
/// leaves. Measured on the planned collision instead, the speed gained down the slope was thrown away at every hop: the
/// body hopped in place for ever, lagging world time.
/// </summary>
public class CornerSkimTests
{
    [Test]
    public void FrictionlessRigidCylinderOnASteepBoxCorner_MovesOffIt_InsteadOfHoppingInPlace()
    {
        // The soak world cut down to its failing body (planar, a closed 4.7 m box of half-spaces, its colliders): a rigid (s_min 1),
        // frictionless cylinder 0.55 m across and 0.23 m long, restitution 0, created at the centre of a 0.62 x 0.73 m box
        // and thrown at 16 m/s. The push out of the box sets it on the box's top-left corner, normal (-0.784, 0.620), 52
        // degrees from level; 1/60 s steps.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        const float Half = 2.342351f;
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(-Half, 0f, 0f), Vector3.UnitX));
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(Half, 0f, 0f), -Vector3.UnitX));
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, -Half, 0f), Vector3.UnitY));
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, Half, 0f), -Vector3.UnitY));
        // A turned box to the right and a flat diamond hull across the middle box's bottom (they shape the push out).
        world.AddCollider(ColliderDef.Box(new Vector3(1.1217434f, 0f, 0f), new Vector3(0.38593546f, 0.43723884f, 1f), new Quaternion(0f, 0f, -0.9457763f, 0.3248187f)));
        world.AddCollider(ColliderDef.ConvexHull(
            [new(0.39639786f, 0f, 0f), new(-0.39639786f, 0f, 0f), new(0f, 0.27590913f, 0f), new(0f, -0.27590913f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.19819893f, 0.13795456f, 0.5f)],
            new Vector3(0f, -0.40991142f, 0f), new Quaternion(0f, 0f, -0.044491738f, 0.9990097f)));
        ColliderId box = world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.31231347f, 0.3673207f, 1f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.27519977f, 0.11549969f),
            Velocity = new Vector3(12.583335f, -9.956121f, 0f),
            Style = new CartoonStyle(0f, 1.731776f, 1f, 4.64E-19f, 0.11111111f, 0f).WithFriction(0f),
        });

        Vector3? start = null;
        int takeOffs = 0;
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff && e.Collider == box)
                {
                    // A take-off's point is the body's centre: the first is where it left the corner.
                    start ??= e.Point;
                    takeOffs++;
                }
            }
        }

        // Before: hopping on the corner at the bounce floor every 0.164 ms, 130 events a step (the whole budget), its clock
        // 0.42 s after 1 s and its centre 0.26 mm from where it first left the corner, still hopping (free space). Now the
        // speed down the slope adds up, 1.26 mm/s a hop: after 8 hops (1.3 ms) it leaves at 1 cm/s down the slope, its axis
        // turns onto that line (kept out of the corner's plane), and it falls off the corner down the box's left side: after
        // 1 s its centre is at (-0.725, -0.368), beside the box and 0.85 m below where it first left the corner. (Before
        // the upright turn at a steep start was checked against the lift's plane, it stood up onto the top face instead and
        // rested there, its centre 0.27 m past the edge.)
        Vector3 end = world.GetPose(body).Center;
        Assert.Multiple(() =>
        {
            Assert.That(start, Is.Not.Null, "it never left the box");
            Assert.That(takeOffs, Is.LessThan(20), "take-offs from the box");
            Assert.That(world.IsLagging(body), Is.False, "the cylinder keeps up with world time");
            Assert.That(world.BodyClock(body), Is.EqualTo(world.Time), "its clock");
            Assert.That(Vector3.Distance(end, start ?? end), Is.GreaterThan(0.1f), "moved off the corner");
            // Down the slope, off the corner: left of the box's left face (x = -0.312) and well below the corner (y = 0.367).
            Assert.That(end.X, Is.LessThan(-0.3123135f - 0.2f), "beside the box's left side");
            Assert.That(end.Y, Is.LessThan((start ?? end).Y - 0.5f), "fallen from the corner");
        });
    }
}
