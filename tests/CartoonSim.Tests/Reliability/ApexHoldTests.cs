using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world egqoUYypPDV2: a body set moving sideways at the apex of a steep path. Within 1 cm/s of the apex (along
/// gravity) its axis is held at the start orientation, and it snaps onto the steep path's lean (upright there) as it
/// leaves that band; the free flight's motion bound does not cover that snap, so a search that skips its horizon probe
/// on the bound's word misses the stretched, upright body digging into the floor.
/// </summary>
public class ApexHoldTests
{
    [TestCase(1f / 144f)]
    [TestCase(1f / 60f)]
    public void BodySetMovingSidewaysWhileSquashedUpright_NeverDigsIntoTheFloor_WhenItsAxisSnapsUpright(float dt)
    {
        // Dropped upright onto a floor; while it squashes (axis vertical), the game sets a level velocity of 1 m/s (under
        // the steep speed |g| / 2 pi = 1.56 m/s, with no part along gravity): the body starts exactly at its apex, its axis
        // along the velocity, and about 1 ms later it stands upright, stretched to 1.25 (its free-space stretch at 1 m/s).
        // Set moving at every frame of the collision (the squash and the recovery), each in a fresh world.
        double minGap = double.PositiveInfinity;
        int tried = 0;
        for (int wait = 0; wait < 200; wait++)
        {
            var scene = new Scene();
            scene.Add(ColliderDef.Floor());
            BodyId body = scene.Body(new BodyDef
            {
                Shape = ShapeDef.Cylinder(1f / 6f, 0.19f),
                Position = new Vector3(0f, 0.6f, 0f),
                Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
                Style = CartoonStyle.SoftAndHeavy,
            });
            int k = 0;
            while (scene.World.GetMode(body) != BodyMode.Collision && k++ < 1000)
            {
                scene.World.Step(dt);
            }

            for (int w = 0; w < wait && scene.World.GetMode(body) == BodyMode.Collision; w++)
            {
                scene.World.Step(dt);
            }

            if (scene.World.GetMode(body) != BodyMode.Collision)
            {
                break;
            }

            Assert.That(MathF.Abs(scene.World.GetPose(body).PrincipalAxis.Y), Is.GreaterThan(0.99f), "squashing upright");
            tried++;
            scene.World.SetVelocity(body, new Vector3(-0.42079735f, 0f, 0.9071547f));
            for (int s = 0; s < 10; s++)
            {
                scene.World.Step(dt);
                minGap = Math.Min(minGap, scene.MinGap(body));
            }
        }

        Assert.That(tried, Is.GreaterThan(5), "frames of the collision tried");
        TestContext.Out.WriteLine($"dt {dt}: {tried} frames, min gap {minGap:E3} m");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "penetration");
    }
}
