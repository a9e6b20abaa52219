using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class IslandFreezeTests
{
    private static CartoonWorld Box24(int seed)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = 32, EventCapacity = 4096, BodyContacts = true });
        for (int axis = 0; axis < 3; axis++)
        {
            Vector3 n = Vector3.Zero;
            n[axis] = 1f;
            w.AddCollider(ColliderDef.HalfSpace(n, -4f * n));
            w.AddCollider(ColliderDef.HalfSpace(-n, 4f * n));
        }

        var random = new Random(seed);
        for (int k = 0; k < 24; k++)
        {
            var p = new Vector3(-3f + 2f * (k % 4), -3f + 2f * (k / 4 % 3), -2f + 4f * (k / 12));
            var v = new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 8f;
            w.CreateBody(new BodyDef { Shape = k % 3 == 0 ? ShapeDef.Box(new Vector3(0.3f, 0.25f, 0.2f)) : ShapeDef.Sphere(0.35f), Position = p, Velocity = v, Style = k % 2 == 0 ? CartoonStyle.Figure1 : CartoonStyle.LightAndRigid });
        }

        return w;
    }

    private static int StepsToRun => int.Parse(Environment.GetEnvironmentVariable("ISL_STEPS") ?? "600");

    [Test]
    public void Probe([Values(1, 2, 3, 4, 5)] int seed)
    {
        CartoonWorld w = Box24(seed);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        double worst = 0;
        int worstStep = -1;
        var sw = System.Diagnostics.Stopwatch.StartNew();
        double slowest = 0;
        for (int step = 0; step < StepsToRun; step++)
        {
            long t0 = sw.ElapsedTicks;
            w.Step(1f / 60f);
            slowest = Math.Max(slowest, (sw.ElapsedTicks - t0) * 1000.0 / System.Diagnostics.Stopwatch.Frequency);
            foreach (BodyId id in bodies)
            {
                double lag = (w.Time - w.BodyClock(id)) * 60.0;
                if (lag > worst) { worst = lag; worstStep = step; }
            }
        }

        TestContext.Out.WriteLine($"seed {seed}: worst lag {worst:F2} steps at step {worstStep}, slowest step {slowest:F1} ms");
    }
}
