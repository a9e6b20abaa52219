using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Driven;

public class DrivenAllocationTests
{
    [Test]
    public void DriveReportAndStep_AllocateNothing_ForAThousandBouncingDrivenBodies()
    {
        var world = new CartoonWorld(new WorldDef { BodyCapacity = 1000 });
        world.AddCollider(ColliderDef.Floor());
        var bodies = new BodyId[1000];
        var position = new Vector3[1000];
        var velocity = new Vector3[1000];
        var random = new Random(3);
        for (int i = 0; i < bodies.Length; i++)
        {
            position[i] = new Vector3(i * 2f, 1f + random.NextSingle() * 5f, 0f);
            velocity[i] = new Vector3(random.NextSingle(), 0f, 0f);
            bodies[i] = world.CreateDrivenBody(new DrivenBodyDef { Position = position[i], Velocity = velocity[i], FollowOrientation = i % 2 == 0 });
        }

        void Frame()
        {
            const float dt = 1f / 60f;
            for (int i = 0; i < bodies.Length; i++)
            {
                // A host ball: ballistic, bouncing off y = 0 at restitution 0.7, reporting each bounce and each resting step.
                Vector3 v = velocity[i] + new Vector3(0f, -9.81f * dt, 0f);
                Vector3 p = position[i] + v * dt;
                if (p.Y < 0.5f)
                {
                    world.ReportImpact(bodies[i], new Vector3(p.X, 0f, 0f), Vector3.UnitY, v);
                    p.Y = 0.5f;
                    v.Y = -0.7f * v.Y;
                    world.ReportContact(bodies[i], new Vector3(p.X, 0f, 0f), Vector3.UnitY);
                }

                position[i] = p;
                velocity[i] = v;
                world.Drive(bodies[i], p, v, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, p.X));
            }

            world.Step(dt);
        }

        for (int k = 0; k < 240; k++)
        {
            Frame(); // warm up: JIT, and the report and event buffers reach their largest burst
        }

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < 600; k++)
        {
            Frame();
        }

        Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.EqualTo(0));
    }
}
