using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using CartoonSim.Colliders;
using CsCheck;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>How the bodies of a <see cref="FreeWorldSpec"/> move: each kind aims at one branch of the free step.</summary>
public enum FlightKind
{
    /// <summary>Any direction, up to 50 m/s.</summary>
    Random,

    /// <summary>Passes the apex of its parabola within the run, at up to 0.4 m/s across gravity (steep or not, with the gravity).</summary>
    NearApex,

    /// <summary>Speed around <see cref="CartoonSim.Model.Alignment.HoldSpeed"/> at the apex or (zero gravity) all along.</summary>
    NearHoldSpeed,

    /// <summary>Fast enough to cross the re-base distance within a few steps (up to 2 km/s).</summary>
    Fast,

    /// <summary>
    /// Thrown up steeply with its apex within the run: across gravity exactly 0 (vertical), within a millionth of
    /// <see cref="CartoonSim.Model.Alignment.SteepSpeed"/> either side, or anywhere up to twice it.
    /// </summary>
    Steep,
}

/// <summary>
/// A random world of free bodies for comparing the free pass's widths: gravity, body count, holes (destroyed bodies),
/// an optional floor near some of them (so runs of clear bodies are broken by bodies on the per-body path), step
/// lengths, and a seed the bodies are drawn from (far coordinates, every <see cref="FlightKind"/> or only
/// <paramref name="Only"/>, random styles).
/// </summary>
public sealed record FreeWorldSpec(Vector3 Gravity, int Bodies, int Seed, bool Floor, float Dt, int Steps, double DestroyShare, float Offset, FlightKind? Only = null)
{
    /// <summary>Builds the world (with <paramref name="workers"/> threads) and returns it with its live bodies in slot order.</summary>
    public (CartoonWorld World, List<BodyId> Bodies) Build(int workers = 1)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity, BodyCapacity = 16, WorkerCount = workers });
        if (Floor)
        {
            world.AddCollider(ColliderDef.Floor(Offset - 3f));
        }

        var random = new Random(Seed);
        var created = new List<BodyId>();
        float g = Gravity.Length();
        Vector3 down = g > 0f ? Gravity / g : -Vector3.UnitY;
        for (int i = 0; i < Bodies; i++)
        {
            var kind = (FlightKind)random.Next(5);
            kind = Only ?? kind;
            Vector3 position = new Vector3(Offset) + new Vector3(Uniform(random, 20f), Uniform(random, 20f), Uniform(random, 20f));
            Vector3 velocity = kind switch
            {
                FlightKind.Random => new Vector3(Uniform(random, 50f), Uniform(random, 50f), Uniform(random, 50f)),
                FlightKind.NearApex => Horizontal(random, down, random.NextSingle() * 0.4f) - down * (g * (float)(random.NextDouble() * Steps * Dt)),
                FlightKind.NearHoldSpeed => Horizontal(random, down, 0.005f + random.NextSingle() * 0.01f) - down * (g * Dt * random.Next(Steps)),
                FlightKind.Steep => Horizontal(random, down, SteepAcross(random, g)) - down * (g * (float)(random.NextDouble() * Steps * Dt)),
                _ => new Vector3(Uniform(random, 2000f), Uniform(random, 2000f), Uniform(random, 2000f)),
            };
            Quaternion orientation = Quaternion.Normalize(new Quaternion(Uniform(random, 1f), Uniform(random, 1f), Uniform(random, 1f), Uniform(random, 1f) + 0.01f));
            var style = new CartoonStyle(1f, 1f + random.NextSingle() * 4f, 0.5f, random.NextSingle() * 2f, 1f, 0f);
            // The free pass is under test: the bodies pass through each other (a shared negative group), so none leaves it for an island.
            created.Add(world.CreateBody(new BodyDef { Position = position, Velocity = velocity, Orientation = orientation, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        var live = new List<BodyId>();
        foreach (BodyId body in created)
        {
            if (random.NextDouble() < DestroyShare)
            {
                world.DestroyBody(body);
            }
            else
            {
                live.Add(body);
            }
        }

        return (world, live);
    }

    public override string ToString() => string.Create(CultureInfo.InvariantCulture, $"gravity {Gravity} bodies {Bodies} seed {Seed} floor {Floor} dt {Dt} steps {Steps} destroyed {DestroyShare:0.00} offset {Offset}");

    private static float Uniform(Random random, float half) => (random.NextSingle() * 2f - 1f) * half;

    /// <summary>A speed across gravity for a <see cref="FlightKind.Steep"/> throw: 0, at the steep speed's edge, or below twice it.</summary>
    private static float SteepAcross(Random random, float g)
    {
        float steep = CartoonSim.Model.Alignment.SteepSpeed(g);
        return random.Next(3) switch
        {
            0 => 0f,
            1 => steep * (1f + Uniform(random, 1e-6f)),
            _ => steep * 2f * random.NextSingle(),
        };
    }

    /// <summary>A vector of length <paramref name="speed"/> perpendicular to <paramref name="down"/>.</summary>
    private static Vector3 Horizontal(Random random, Vector3 down, float speed)
    {
        Vector3 any = new(Uniform(random, 1f), Uniform(random, 1f), Uniform(random, 1f));
        Vector3 flat = any - Vector3.Dot(any, down) * down;
        float length = flat.Length();
        return length > 1e-3f ? flat * (speed / length) : Vector3.Zero;
    }
}

/// <summary>Generators of <see cref="FreeWorldSpec"/>.</summary>
public static class FreeWorldGen
{
    private static readonly Gen<Vector3> Gravity = Gen.OneOf(
        Gen.Const(new Vector3(0f, -9.81f, 0f)),
        Gen.Const(Vector3.Zero),
        Gen.Select(Gen.Float[-20f, 20f], Gen.Float[-20f, 20f], Gen.Float[-20f, 20f], (x, y, z) => new Vector3(x, y, z)).Where(g => g.Length() >= 1e-3f),
        Gen.Select(Gen.Float[0.001f, 0.1f], g => new Vector3(0f, -g, 0f)),
        // Gravity whose square underflows or is denormal (|g|² around the 1e-30 below which AlignAlongPath sees no
        // direction; AlignForStart sees none below 1e-20 m/s²): the lane test must not miss what the scalar rule does.
        Gen.Select(Gen.Float[1e-24f, 1e-12f], g => new Vector3(0f, -g, 0f)));

    /// <summary>Worlds of up to <paramref name="maxBodies"/> bodies, near the origin or up to 10^6 m from it.</summary>
    public static Gen<FreeWorldSpec> World(int maxBodies) =>
        Gen.Select(
            Gravity,
            Gen.Int[1, maxBodies],
            Gen.Int,
            Gen.Bool,
            Gen.OneOf(Gen.Const(1f / 60f), Gen.Const(1f / 240f), Gen.Float[0.001f, 2f]),
            Gen.Int[2, 40],
            Gen.OneOf(Gen.Const(0.0), Gen.Double[0.0, 0.5]),
            Gen.OneOf(Gen.Const(0f), Gen.Float[-1e6f, 1e6f]))
        .Select(t => new FreeWorldSpec(t.Item1, t.Item2, t.Item3, t.Item4, t.Item5, t.Item6, t.Item7, t.Item8));

    /// <summary>True when the body's axis is off its velocity line by more than a milliradian (in free flight only the steep-path rule does that).</summary>
    public static bool Leans(CartoonWorld world, BodyId body)
    {
        Vector3 v = world.GetMotion(body).Velocity;
        if (v.Length() < 0.05f)
        {
            return false;
        }

        float cos = MathF.Abs(Vector3.Dot(Vector3.Normalize(v), world.GetPose(body).PrincipalAxis));
        return cos < MathF.Cos(1e-3f);
    }

    /// <summary>Worlds as <see cref="World"/> whose bodies are all <see cref="FlightKind.Steep"/> throws.</summary>
    public static Gen<FreeWorldSpec> SteepWorld(int maxBodies) => World(maxBodies).Select(spec => spec with { Only = FlightKind.Steep });
}
