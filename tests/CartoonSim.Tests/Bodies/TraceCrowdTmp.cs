using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class TraceCrowdTmp
{
    private static CartoonWorld Crowd(int workers, int count)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), WorkerCount = workers, BodyCapacity = count, EventCapacity = 4096, BodyContacts = true });
        int side = (int)MathF.Ceiling(MathF.Cbrt(count));
        float half = 0.25f * side + 0.5f;
        w.AddCollider(ColliderDef.Floor());
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-half, 0f, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(half, 0f, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -half)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, half)));
        var random = new Random(11);
        for (int i = 0; i < count; i++)
        {
            w.CreateBody(new BodyDef
            {
                Shape = i % 3 == 0 ? ShapeDef.Box(new Vector3(0.12f, 0.1f, 0.1f)) : ShapeDef.Sphere(0.12f),
                Position = new Vector3(-0.25f * side + 0.5f * (i % side) + 0.25f, 0.5f + 0.5f * (i / (side * side)), -0.25f * side + 0.5f * (i / side % side) + 0.25f) +
                           new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 0.2f,
                Velocity = new Vector3(random.NextSingle() * 4f - 2f, random.NextSingle() * 4f - 2f, random.NextSingle() * 4f - 2f),
                Style = i % 2 == 0 ? CartoonStyle.Figure1 : CartoonStyle.LightAndRigid,
            });
        }

        return w;
    }

    [Test, Explicit]
    public void Trace()
    {
        int body = int.Parse(Environment.GetEnvironmentVariable("TB") ?? "136");
        int other = int.Parse(Environment.GetEnvironmentVariable("TO") ?? "-1");
        int from = int.Parse(Environment.GetEnvironmentVariable("TF") ?? "44");
        int to = int.Parse(Environment.GetEnvironmentVariable("TT") ?? "48");
        CartoonWorld w = Crowd(1, 200);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        var colliders = new List<ColliderId>();
        foreach (ColliderId c in w.Colliders) colliders.Add(c);
        BodyId me = bodies[body];
        for (int step = 0; step <= to; step++)
        {
            w.Step(1f / 60f);
            if (step < from) continue;
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == me || e.OtherBody == me)
                    TestContext.Out.WriteLine($"{step} {e.Kind} {e.Body} other={e.OtherBody} {e.Collider} t={e.Time:F6} p={e.Point} n={e.Normal} v={e.Speed:F3}");
            }
            BodyPose p = w.GetPose(me);
            float floor = w.SignedDistance(me, colliders[0], out _);
            string o = other >= 0 ? $" pair={w.SignedDistance(me, bodies[other]):F5} otherMode={w.GetPose(bodies[other]).Mode}" : "";
            TestContext.Out.WriteLine($"{step} STATE {p.Mode} s={p.Stretch:F3} c={p.Center} v={w.GetMotion(me).Velocity} axis={p.PrincipalAxis} floor={floor:F5} lifted={w.IsLifted(me)}{o}");
        }
    }
}
