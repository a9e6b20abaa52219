using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.Numerics;
using CartoonSim.Benchmarks.Baselines;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim.Benchmarks.Diagnostics;

/// <summary>
/// Not a benchmark: a Stopwatch breakdown of where Step spends its time (scene ablations and the hot internal
/// functions on their own), a drift check of every steady workload, and a plain stepping loop for an external
/// profiler. Run with <c>-- --diagnose</c>, <c>-- --loop-steps SCENE STEPS [N]</c> (a fixed number of steps of a loop scene, for comparing builds) or <c>-- --loop box|floor|pen|rest|free|flight|flight-floor|floor-lanes SECONDS [N]</c> (flight: the free-flight benchmark's restarts; pen: the floor drop inside four far walls; rest: the floor drop after 30 s, every body at rest; floor-lanes: the floor drop with the collision pass's vector lanes on, off, and the pass off, in turns).
/// </summary>
public static class StepBreakdown
{
    private const int Repeats = 7;

    public static int Run()
    {
        Console.WriteLine($"# Step breakdown ({Environment.ProcessorCount} cores, {System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription})");
        Console.WriteLine("All figures: median over 7 repeats, ns per body per Step (1/60 s), single thread.");
        Console.WriteLine();
        Console.WriteLine("## Scene ablation (N = 10,000)");
        const int n = 10_000;
        Report("free flight, no collider", BenchScenes.FreeFlight(n, 1).CreateWorld().World, n);
        Report("box scene, 1 far plane (no impact)", WithFarPlanes(BenchScenes.BallInBox(n, 2, 1f), 1).CreateWorld().World, n);
        Report("box scene, 6 far planes (no impact)", WithFarPlanes(BenchScenes.BallInBox(n, 2, 1f), 6).CreateWorld().World, n);
        Report("box scene, 6 walls (real)", BenchScenes.BallInBox(n, 2, 1f).CreateWorld().World, n);
        CartoonWorld floor = BenchScenes.FloorDrop(n, 4).CreateWorld().World;
        SteadyState.StepUntilColliding(floor, CollisionHeavyBenchmarks.TargetCollisionShare, 600);
        Settle(floor);
        Report($"floor drop, {SteadyState.CollisionShare(floor):P0} in collision", floor, n);
        using (Jitter2.World jitter = JitterBoxScene.Create(BenchScenes.BallInBox(n, 2, 1f)))
        {
            Report("Jitter2 box scene", () => jitter.Step(BenchSizes.Dt, multiThread: false), n);
        }

        Console.WriteLine();
        Console.WriteLine("## Hot functions on their own (ns per call)");
        Micro();
        Console.WriteLine();
        Console.WriteLine("## Drift check (N = 1,000, 60 s of simulated time)");
        Drift();
        return 0;
    }

    /// <summary>
    /// Steps one scene of <paramref name="n"/> bodies for <paramref name="seconds"/> of wall time, for perf/valgrind to
    /// sample: the box is the benchmark's (the 1,000-ball density at any N, pre-rolled like it), the floor drop is
    /// stepped into its steady mix first.
    /// </summary>
    public static int Loop(string scene, double seconds, int n, int fixedSteps = 0)
    {
        if (scene is "flight" or "flight-floor")
        {
            return FlightLoop(scene == "flight-floor", seconds, n);
        }

        if (scene is "crowd" or "bodybox")
        {
            return CrowdLoop(scene == "bodybox", seconds, n, fixedSteps);
        }

        if (scene == "floor-lanes")
        {
            return FloorLanesLoop(seconds, n);
        }

        CartoonWorld world = LoopWorld(scene, n);
        var clock = Stopwatch.StartNew();
        long steps = 0;
        long cpu = ThreadCpuNanoseconds();
        while (clock.Elapsed.TotalSeconds < seconds)
        {
            world.Step(BenchSizes.Dt);
            steps++;
        }

        cpu = ThreadCpuNanoseconds() - cpu;
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{scene}: {steps} steps, wall {clock.Elapsed.TotalMilliseconds * 1e6 / steps / n:0.0} ns/body, thread CPU {cpu / (double)steps / n:0.0} ns/body"));
        PrintMix(world, scene);
        return 0;
    }

    /// <summary>
    /// Steps one <see cref="Loop"/> scene of <paramref name="n"/> bodies, set up as there and then 400 steps more (in two
    /// passes with a pause after each, past tiered compilation), for a fixed <paramref name="steps"/> steps (the same simulated stretch in every run of the same build: two builds of the same
    /// motion time the same work) in windows of 10; prints the stepping thread's CPU ns/body over all of them, over the
    /// median window and over the fastest one.
    /// </summary>
    public static int StepsLoop(string scene, int steps, int n)
    {
        CartoonWorld world = LoopWorld(scene, n);
        // Past tiered compilation by a count of steps, not a time, so every run times the same stretch.
        for (int pass = 0; pass < 2; pass++)
        {
            for (int k = 0; k < 200; k++)
            {
                world.Step(BenchSizes.Dt);
            }

            System.Threading.Thread.Sleep(200);
        }

        const int window = 10;
        var windows = new double[Math.Max(1, steps / window)];
        long total = 0;
        for (int w = 0; w < windows.Length; w++)
        {
            long cpu = ThreadCpuNanoseconds();
            for (int k = 0; k < window; k++)
            {
                world.Step(BenchSizes.Dt);
            }

            cpu = ThreadCpuNanoseconds() - cpu;
            total += cpu;
            windows[w] = cpu / (double)window / n;
        }

        Array.Sort(windows);
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{scene}: {windows.Length * window} steps, thread CPU {total / (double)(windows.Length * window) / n:0.00} ns/body, median window {windows[windows.Length / 2]:0.00}, fastest window {windows[0]:0.00}"));
        PrintMix(world, scene);
        return 0;
    }

    /// <summary>
    /// One step of a <see cref="Loop"/> scene's world, set up as there: for a harness that loads two builds of this
    /// assembly side by side (each in its own load context) and steps their worlds in turns, so both see the same load.
    /// </summary>
    public static Action LoopStepper(string scene, int n)
    {
        CartoonWorld world = LoopWorld(scene, n);
        return () => world.Step(BenchSizes.Dt);
    }

    /// <summary>The world of a <see cref="Loop"/> scene, stepped to where the loop starts timing.</summary>
    private static CartoonWorld LoopWorld(string scene, int n)
    {
        CartoonWorld world = scene switch
        {
            "box" => BenchScenes.BallInBox(n, 2, 1f, halfSize: BenchScenes.FairBoxHalfSize(n)).CreateWorld().World,
            "floor" => BenchScenes.FloorDrop(n, 4).CreateWorld().World,
            "pen" => BenchScenes.FloorPen(n, 4).CreateWorld().World,
            // The library's floor drop with its own styles (rest speeds above 0): after 30 s every body rests on the floor.
            "rest" => SceneLibrary.FloorDrop(n, 4).CreateWorld().World,
            _ => BenchScenes.FreeFlight(n, 1).CreateWorld().World,
        };
        if (scene is "floor" or "pen")
        {
            SteadyState.StepUntilColliding(world, CollisionHeavyBenchmarks.TargetCollisionShare, 600);
            Settle(world);
        }
        else if (scene == "box")
        {
            SteadyState.PreRoll(world);
        }
        else if (scene == "rest")
        {
            for (int k = 0; k < 1800; k++)
            {
                world.Step(BenchSizes.Dt);
            }
        }

        return world;
    }

    /// <summary>The mode mix over the next 120 steps (after the timed loop, so the counting is not timed): per step, how many bodies are free, lifted, handed to the free pass.</summary>
    private static void PrintMix(CartoonWorld world, string scene)
    {
        const int steps = 120;
        var bodies = new BodyId[world.BodyCount];
        world.CopyBodies(bodies);
        long free = 0, lifted = 0, clear = 0, colliding = 0, resting = 0;
        long quiet = world.QuietCollisionCount, proofs = world.ReachProofsMade;
        for (int k = 0; k < steps; k++)
        {
            world.Step(BenchSizes.Dt);
            clear += world.CountClear(world.Time + BenchSizes.Dt);
            foreach (BodyId b in bodies)
            {
                BodyMode mode = world.GetMode(b);
                free += mode == BodyMode.FreeSpace ? 1 : 0;
                colliding += mode == BodyMode.Collision ? 1 : 0;
                resting += mode == BodyMode.Rest ? 1 : 0;
                lifted += world.IsLifted(b) ? 1 : 0;
            }
        }

        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{scene} mix per step (mean of {steps}): free {free / (double)steps:0.0} (lifted {lifted / (double)steps:0.0}, to the free pass next step {clear / (double)steps:0.0}), colliding {colliding / (double)steps:0.0} (in the collision pass {(world.QuietCollisionCount - quiet) / (double)steps:0.0}, reach proofs made {(world.ReachProofsMade - proofs) / (double)steps:0.0}), resting {resting / (double)steps:0.0}, of {bodies.Length}"));
    }

    private static void Settle(CartoonWorld world)
    {
        for (int k = 0; k < CollisionHeavyBenchmarks.SettleSteps; k++)
        {
            world.Step(BenchSizes.Dt);
        }
    }

    private static SceneDef WithFarPlanes(SceneDef scene, int planes)
    {
        // The box's bodies with its walls replaced by planes 100 km away: detection cost without impacts.
        var colliders = new List<SceneCollider>();
        for (int k = 0; k < planes; k++)
        {
            Vector3 normal = (k % 3) switch { 0 => Vector3.UnitX, 1 => Vector3.UnitY, _ => Vector3.UnitZ } * (k < 3 ? 1f : -1f);
            colliders.Add(SceneCollider.HalfSpace(normal, -1e5f * normal));
        }

        return new SceneDef(scene.Name + " far", scene.Gravity, scene.Deformation, scene.Bodies, colliders, scene.BodyContacts);
    }

    private static void Report(string label, CartoonWorld world, int n)
    {
        world.Step(BenchSizes.Dt);
        Report(label, () => world.Step(BenchSizes.Dt), n);
    }

    private static void Report(string label, Action step, int n)
    {
        const int steps = 60;
        // Warm up past tiered compilation (tier 0, OSR, instrumented tier, then tier 1 compiled in the background).
        for (int pass = 0; pass < 2; pass++)
        {
            for (int k = 0; k < 150; k++)
            {
                step();
            }

            System.Threading.Thread.Sleep(200);
        }

        var samples = new double[Repeats];
        long allocated = GC.GetAllocatedBytesForCurrentThread();
        for (int r = 0; r < Repeats; r++)
        {
            long start = Stopwatch.GetTimestamp();
            for (int k = 0; k < steps; k++)
            {
                step();
            }

            samples[r] = Stopwatch.GetElapsedTime(start).TotalMilliseconds * 1e6 / steps / n;
        }

        allocated = GC.GetAllocatedBytesForCurrentThread() - allocated;
        Array.Sort(samples);
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"| {label,-44} | {samples[Repeats / 2],8:0.0} ns/body | {allocated / (Repeats * steps),6} B/step |"));
    }

    private static void Micro()
    {
        var trajectory = new FreeTrajectory
        {
            Origin = new CartoonSim.Geometry.Double3(1.0, 2.0, 3.0),
            Velocity = new Vector3(3f, 1f, -2f),
            Gravity = new Vector3(0f, -9.81f, 0f),
            Orientation = Quaternion.Identity,
            ForwardSign = 1f,
            MaxStretch = 2f,
            StretchRate = 0.1f,
            BoundingRadius = 0.2f,
            Deformation = DeformationMode.Volume,
        };
        var shape = Shapes.ShapeDef.Sphere(0.2f);
        float sink = 0f;
        Time("FreeTrajectory.PoseAt", k =>
        {
            trajectory.PoseAt(k * 1e-7, out CartoonSim.World.TrajectoryPose pose);
            sink += pose.Local.X.X;
        });
        Time("FreeTrajectory.MaxDisplacement", k => sink += trajectory.MaxDisplacement(k * 1e-7f, 0.0167f));
        trajectory.PoseAt(0.01, out CartoonSim.World.TrajectoryPose tp);
        Affine p = tp.Local;
        Time("ShapeSupport.SupportWorld (sphere)", k => sink += ShapeSupport.SupportWorld(shape, p, new Vector3(0f, -1f, k * 1e-9f)).Y);
        Time("Stretch.FreeSpace", k => sink += Stretch.FreeSpace(3f + (k * 1e-7f), 2f, 0.1f));
        Time("Alignment.Align", k =>
        {
            Quaternion q = Quaternion.Identity;
            float sign = 1f;
            Alignment.Align(ref q, ref sign, new Vector3(3f, 1f - (k * 1e-7f), -2f));
            sink += q.W;
        });
        if (sink == 12345f)
        {
            Console.WriteLine(sink);
        }
    }

    private static void Time(string label, Action<int> call)
    {
        const int calls = 2_000_000;
        for (int k = 0; k < calls / 10; k++)
        {
            call(k);
        }

        var samples = new double[Repeats];
        for (int r = 0; r < Repeats; r++)
        {
            long start = Stopwatch.GetTimestamp();
            for (int k = 0; k < calls; k++)
            {
                call(k);
            }

            samples[r] = Stopwatch.GetElapsedTime(start).TotalMilliseconds * 1e6 / calls;
        }

        Array.Sort(samples);
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"| {label,-44} | {samples[Repeats / 2],6:0.0} ns/call (incl. ~1-2 ns delegate call) |"));
    }

    private static void Drift()
    {
        CartoonWorld floor = BenchScenes.FloorDrop(1_000, 4).CreateWorld().World;
        CartoonWorld box = BenchScenes.BallInBox(1_000, 2, 1f).CreateWorld().World;
        using Jitter2.World jitter = JitterBoxScene.Create(BenchScenes.BallInBox(1_000, 2, 1f));
        for (int second = 0; second <= 60; second++)
        {
            if (second % 10 == 0)
            {
                Console.WriteLine($"- t={second,2}s floor: {SteadyState.Describe(floor, float.PositiveInfinity)}");
                Console.WriteLine($"         box: {SteadyState.Describe(box, BenchScenes.BoxHalfSize)}");
                Console.WriteLine($"     Jitter2: {SteadyState.Describe(jitter, BenchScenes.BoxHalfSize)}");
            }

            for (int k = 0; k < 60; k++)
            {
                floor.Step(BenchSizes.Dt);
                box.Step(BenchSizes.Dt);
                jitter.Step(BenchSizes.Dt, multiThread: false);
            }
        }
    }

    /// <summary>
    /// The collision-heavy floor drop stepped in turns of 20 steps with the collision pass's vector lanes on, with them
    /// off (the same pass posing each body on its own) and with the pass off (every colliding body through the event
    /// loop): the same motion to the bit, so all three time the same steps of one world on one machine load; prints the
    /// stepping thread's CPU ns/body of each.
    /// </summary>
    private static int FloorLanesLoop(double seconds, int n)
    {
        CartoonWorld world = BenchScenes.FloorDrop(n, 4).CreateWorld().World;
        SteadyState.StepUntilColliding(world, CollisionHeavyBenchmarks.TargetCollisionShare, 600);
        Settle(world);
        var cpu = new long[3];
        var steps = new long[3];
        var clock = Stopwatch.StartNew();
        for (int turn = 0; clock.Elapsed.TotalSeconds < seconds; turn = (turn + 1) % 3)
        {
            world.StraightLanes = turn == 0;
            world.CollisionPass = turn != 2;
            long start = ThreadCpuNanoseconds();
            for (int k = 0; k < 20; k++)
            {
                world.Step(BenchSizes.Dt);
            }

            cpu[turn] += ThreadCpuNanoseconds() - start;
            steps[turn] += 20;
        }

        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"floor-lanes N={n}: thread CPU lanes {cpu[0] / (double)steps[0] / n:0.0} ns/body, lanes off {cpu[1] / (double)steps[1] / n:0.0}, collision pass off {cpu[2] / (double)steps[2] / n:0.0} ({steps[0]} steps each)"));
        return 0;
    }

    /// <summary>
    /// The free-flight benchmark's schedule for a profiler: every <see cref="FreeFlightBenchmarks.StepsPerIteration"/>
    /// steps the bodies are thrown again from their start (as its iteration setup does), CartoonSim's world or, with
    /// <paramref name="floor"/>, the SoA floor kernel; prints ns/body over the timed steps only.
    /// </summary>
    private static int FlightLoop(bool floor, double seconds, int n)
    {
        SceneDef scene = BenchScenes.FreeFlight(n, 1);
        var kernel = floor ? new Floor.FreeFlightSoA(scene) : null;
        CartoonWorld? world = floor ? null : scene.CreateWorld().World;
        var bodies = new BodyId[n];
        world?.CopyBodies(bodies);
        var clock = new Stopwatch();
        long steps = 0;
        var perIteration = new List<double>();
        while (clock.Elapsed.TotalSeconds < seconds)
        {
            if (kernel is not null)
            {
                kernel.Restart();
                kernel.Step(BenchSizes.Dt);
            }
            else
            {
                for (int k = 0; k < n; k++)
                {
                    world!.SetPosition(bodies[k], scene.Bodies[k].Position);
                    world.SetVelocity(bodies[k], scene.Bodies[k].Velocity);
                }

                world!.Step(BenchSizes.Dt);
            }

            clock.Start();
            long cpu = ThreadCpuNanoseconds();
            for (int s = 0; s < FreeFlightBenchmarks.StepsPerIteration; s++)
            {
                if (kernel is not null)
                {
                    kernel.Step(BenchSizes.Dt);
                }
                else
                {
                    world!.Step(BenchSizes.Dt);
                }
            }

            perIteration.Add((ThreadCpuNanoseconds() - cpu) / (double)FreeFlightBenchmarks.StepsPerIteration / n);
            clock.Stop();
            steps += FreeFlightBenchmarks.StepsPerIteration;
        }

        perIteration.Sort();
        // Thread CPU time counts only while this thread runs, so other jobs on a loaded machine inflate it much less than the
        // wall clock; the minimum over iterations is the one least disturbed (caches shared with other jobs still are).
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{(floor ? "flight-floor" : "flight")} N={n}: {steps} steps, wall {clock.Elapsed.TotalMilliseconds * 1e6 / steps / n:0.00} ns/body, thread CPU min {perIteration[0]:0.00} / median {perIteration[perIteration.Count / 2]:0.00} ns/body"));
        return 0;
    }

    /// <summary>
    /// Body–body contact (<see cref="WorldDef.BodyContacts"/> on), thread CPU time per step. <c>crowd</c>: 0.1 m spheres
    /// filling 6 % of a closed box without gravity, restitution 1, up to 5 m/s per axis, not pre-rolled (the island
    /// loop's cost at constant density). <c>bodybox</c>: the body-body box benchmark's scene (0.5 m balls, gravity),
    /// CartoonSim with body contacts on and Jitter2 with its contacts, both pre-rolled to 3 s. Prints mean and worst
    /// ms/step and the islands of the last step; with <paramref name="fixedSteps"/> above 0, times exactly that many steps
    /// (the same simulated stretch in every run, for comparing two builds), and for the body-body box the pre-roll's
    /// thread CPU time per step too (its 180 steps are the same stretch in every run).
    /// </summary>
    private static int CrowdLoop(bool bodyBox, double seconds, int n, int fixedSteps)
    {
        SceneDef scene = bodyBox ? BenchScenes.BodyBodyBox(n, seed: 5) : CrowdScene(n);
        var world = new CartoonWorld(new WorldDef
        {
            Gravity = scene.Gravity,
            BodyCapacity = n,
            ColliderCapacity = 8,
            EventCapacity = Math.Max(4096, 16 * n),
            BodyContacts = true,
        });
        foreach (SceneBody body in scene.Bodies)
        {
            world.CreateBody(body.ToBodyDef());
        }

        foreach (SceneCollider collider in scene.Colliders)
        {
            world.AddCollider(collider.ToColliderDef());
        }

        if (bodyBox)
        {
            long preRollCpu = ThreadCpuNanoseconds();
            long preRollSteps = world.StepCount;
            SteadyState.PreRoll(world);
            Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"bodybox N={n}: CartoonSim pre-roll {world.StepCount - preRollSteps} steps, {(ThreadCpuNanoseconds() - preRollCpu) * 1e-6 / (world.StepCount - preRollSteps):0.00} ms/step mean (thread CPU)"));
        }

        // The first steps grow the island arrays: one step untimed.
        world.Step(BenchSizes.Dt);
        long rounds = world.IslandRounds, searches = world.IslandSearches, iterations = world.IslandSearchIterations, steps = world.StepCount;
        string times = TimeSteps(() => world.Step(BenchSizes.Dt), seconds, fixedSteps);
        steps = world.StepCount - steps;
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{(bodyBox ? "bodybox" : "crowd")} N={n}: CartoonSim {times}; per step {(world.IslandRounds - rounds) / steps} island events, {(world.IslandSearches - searches) / steps} pair searches ({(world.IslandSearchIterations - iterations) / steps} search iterations); last step {world.IslandCount} islands, {world.BroadphasePairCount} pairs"));
        if (bodyBox)
        {
            using Jitter2.World jitter = JitterBoxScene.Create(scene, bodyBodyContacts: true);
            SteadyState.PreRoll(jitter);
            Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"bodybox N={n}: Jitter2 {TimeSteps(() => jitter.Step(BenchSizes.Dt, multiThread: false), seconds)}"));
        }

        return 0;
    }

    private static string TimeSteps(Action step, double seconds, int fixedSteps = 0)
    {
        var clock = Stopwatch.StartNew();
        long steps = 0;
        double total = 0, worst = 0;
        long allocated = GC.GetAllocatedBytesForCurrentThread();
        while (fixedSteps > 0 ? steps < fixedSteps : clock.Elapsed.TotalSeconds < seconds || steps < 3)
        {
            long cpu = ThreadCpuNanoseconds();
            step();
            double ms = (ThreadCpuNanoseconds() - cpu) * 1e-6;
            total += ms;
            worst = Math.Max(worst, ms);
            steps++;
        }

        allocated = GC.GetAllocatedBytesForCurrentThread() - allocated;
        return string.Create(CultureInfo.InvariantCulture, $"{steps} steps, {total / steps:0.00} ms/step mean, {worst:0.00} worst (thread CPU), {allocated / steps} B/step");
    }

    /// <summary><paramref name="n"/> spheres of 0.1 m in a closed box they fill 6 % of, no gravity, on a jittered lattice (no overlaps).</summary>
    private static SceneDef CrowdScene(int n)
    {
        const float radius = 0.1f;
        float half = (float)(0.5 * Math.Cbrt(n * (4.0 / 3.0 * Math.PI * radius * radius * radius) / BenchScenes.BodyBodyVolumeFraction));
        int perAxis = (int)Math.Ceiling(Math.Cbrt(n) - 1e-9);
        while ((long)perAxis * perAxis * perAxis < n)
        {
            perAxis++;
        }

        float pitch = 2f * half / perAxis;
        float jitter = 0.5f * pitch - radius - 0.005f;
        var random = new Random(7);
        var bodies = new SceneBody[n];
        for (int i = 0; i < n; i++)
        {
            var center = new Vector3(-half + pitch * (i % perAxis + 0.5f), -half + pitch * (i / perAxis % perAxis + 0.5f), -half + pitch * (i / (perAxis * perAxis) + 0.5f));
            Vector3 offset = jitter * new Vector3(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f);
            Vector3 velocity = 5f * new Vector3(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f);
            bodies[i] = new SceneBody(SceneShape.Sphere(radius), center + offset, velocity, BenchScenes.Elastic, i);
        }

        var walls = new List<SceneCollider>();
        for (int axis = 0; axis < 3; axis++)
        {
            Vector3 normal = Vector3.Zero;
            normal[axis] = 1f;
            walls.Add(SceneCollider.HalfSpace(normal, -half * normal));
            walls.Add(SceneCollider.HalfSpace(-normal, half * normal));
        }

        return new SceneDef("crowd", Vector3.Zero, DeformationMode.Volume, bodies, walls);
    }

    /// <summary>CPU time (ns) the calling thread has used (clock_gettime(CLOCK_THREAD_CPUTIME_ID) on Linux; elsewhere the process's).</summary>
    internal static long ThreadCpuNanoseconds()
    {
        if (OperatingSystem.IsLinux() && ClockGetTime(3, out TimeSpec t) == 0)
        {
            return (t.Seconds * 1_000_000_000L) + t.Nanoseconds;
        }

        return Process.GetCurrentProcess().TotalProcessorTime.Ticks * 100L;
    }

    [System.Runtime.InteropServices.DllImport("libc", EntryPoint = "clock_gettime")]
    private static extern int ClockGetTime(int clock, out TimeSpec time);

    private struct TimeSpec
    {
        public long Seconds;
        public long Nanoseconds;
    }
}
