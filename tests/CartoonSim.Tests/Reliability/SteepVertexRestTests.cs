using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>41k0o4OCjVD1</c>: a rigid cylinder (s_min = 1) resting against a hull's lowest vertex while gravity
/// points up wakes when gravity turns sideways; the vertex is then a surface 89° from level. The wake meets the vertex
/// at zero speed: too steep for friction to hold, and an edge or vertex has no plane to slide along, so the contact
/// skims off at the bounce floor, but the collision's turn about the contact point raised the centre a little against
/// the new gravity, the energy rule took that bounce floor back, and the body "settled" into a rest its own support
/// test lets go of at once: wake, impact and rest at one instant, 64 events a step, lagging world time for ever.
/// A contact that friction cannot hold never rests.
/// </summary>
public class SteepVertexRestTests
{
    // A diamond 1.58 m wide and 0.26 m tall (in-plane vertices (±0.788, 0), (0, ±0.129), apexes off the plane), the soak
    // world's hull, with its lowest vertex at y = 0.
    private static ColliderDef Diamond() => ColliderDef.ConvexHull(
        new[] { new Vector3(0.78830194f, 0f, 0f), new Vector3(-0.78830194f, 0f, 0f), new Vector3(0f, 0.1290166f, 0f), new Vector3(0f, -0.1290166f, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f) },
        new Vector3(0f, 0.1290166f, 0f),
        Quaternion.Identity);

    [Test]
    public void RigidCylinderUnderAVertex_FallsOff_WhenGravityTurnsSideways()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, 9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId hull = world.AddCollider(Diamond());
        // The soak world's cylinder: radius 0.237 m, half length 0.14 m, axis upright (along y), restitution 0, s_min 1,
        // friction 1.70; created 1 cm below the vertex, gravity up lifts it onto it.
        var style = new CartoonStyle(0f, 2.6425295f, 1f, 0.24528302f, 3.0972867f, 1.1320754f).WithFriction(1.6975656f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.23706424f, 0.14035088f),
            Position = new Vector3(0f, -0.15035088f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Style = style,
        });

        const float Dt = 1f / 144f;
        for (int k = 0; k < 144 && world.GetMode(body) != BodyMode.Rest; k++)
        {
            world.Step(Dt);
        }

        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "the cylinder rests against the vertex while gravity points up");
        Vector3 start = world.GetPose(body).Center;

        world.Gravity = new Vector3(9.81f, 0f, 0f);
        int rests = 0;
        double turned = world.Time;
        for (int k = 0; k < 36; k++)
        {
            world.Step(Dt);
            foreach (CartoonEvent e in world.Events)
            {
                rests += e.Kind == CartoonEventKind.CameToRest && e.Collider == hull ? 1 : 0;
            }

            Assert.That(world.IsLagging(body), Is.False, $"the cylinder keeps up with world time (step {k} after the turn)");
        }

        // Free fall along +x from the vertex for the 0.25 s since the turn: x = g t² / 2 = 9.81 · 0.25² / 2 = 0.3066 m
        // (less the few mm/s the skim-off and the collision's turn give or take, well under a millimetre here).
        Vector3 end = world.GetPose(body).Center;
        double t = world.Time - turned;
        Assert.That(rests, Is.Zero, "rests against the vertex after gravity turned sideways");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(end.X - start.X, Is.EqualTo(0.5 * 9.81 * t * t).Within(2e-3), "fall along +x");
    }
    // Soak world fbtUf7f7er01, found with the rule above: a frictionless cylinder landing flat on a thin hull's apex met
    // it with a normal 1.3e-6 off level (float noise of a vertex's normal). With no friction nothing held it there, so it
    // left the apex at the bounce floor and landed again 0.2 ms later, for ever, lagging world time. A surface within
    // LevelSlope (1e-4) of level holds a body whatever its friction, in the settling rule and in the rest's own test.
    [Test]
    public void FrictionlessCylinderOnAnApex_Rests_WhenGravityIsWithinTheLevelSlopeOfItsNormal() => LandOnApex(5e-5f);

    /// <summary>Drops a frictionless cylinder flat onto a diamond's apex under gravity <paramref name="tilt"/> rad off upright; it must keep up with world time and, within the level slope, end at rest.</summary>
    private static void LandOnApex(float tilt)
    {
        // tan(tilt) against the level slope of 1e-4.
        float Tilt = tilt;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(9.81f * MathF.Sin(Tilt), -9.81f * MathF.Cos(Tilt), 0f), Deformation = DeformationMode.Planar });
        // The diamond's top vertex at the origin.
        world.AddCollider(ColliderDef.ConvexHull(
            new[] { new Vector3(0.78830194f, 0f, 0f), new Vector3(-0.78830194f, 0f, 0f), new Vector3(0f, 0.1290166f, 0f), new Vector3(0f, -0.1290166f, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f) },
            new Vector3(0f, -0.1290166f, 0f),
            Quaternion.Identity));
        // A frictionless, nearly inelastic cylinder lying flat (axis upright), its flat end 2 cm above the apex.
        var style = new CartoonStyle(0.034087658f, 1f, 0.19717874f, 0.17333333f, 17f, 0f).WithFriction(0f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.26328623f, 0.0882353f),
            Position = new Vector3(0f, 0.1082353f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Style = style,
        });

        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
            Assert.That(world.IsLagging(body), Is.False, $"the cylinder keeps up with world time (step {k})");
        }

        if (tilt < CartoonWorld.LevelSlope)
        {
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "at rest on the apex after 2 s");
        }
    }
}

