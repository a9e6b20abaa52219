using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using CartoonSim.Geometry;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Steps the same world at 1/30, 1/60, 1/144 and 1/240 s and compares, body by body, the impact sequence (body,
/// collider, time within <see cref="ImpactTimeTolerance"/>, normal within <see cref="ImpactNormalTolerance"/>, point within
/// <see cref="ImpactPointTolerance"/>) and the
/// centre at the times all four share (every 1/6 s), until the first impact or take-off that differs (a take-off after
/// pushes out of queued contacts, made once a frame, follows the frame rate).
/// </summary>
public static class StepLengthAgreement
{
    public const float Tolerance = 1e-3f;

    /// <summary>Two impacts further apart in time than this (s) are different impacts.</summary>
    public const double ImpactTimeTolerance = 1e-5;

    /// <summary>
    /// Two impacts whose normals differ by more than this (radians) are different impacts: a knife-edge contact (a vertex
    /// meeting a vertex or an edge end on, as random worlds place them) has a normal that jumps with the contact point's
    /// round-off, and a well-posed one agrees to round-off divided by its feature size (far below this).
    /// </summary>
    public const double ImpactNormalTolerance = 1e-4;

    /// <summary>
    /// Two impacts whose contact points differ by more than this (m) are different impacts: an edge or a face meeting a
    /// face almost parallel has its lowest point jump from one end to the other with round-off (a knife edge), and the
    /// squash turns the body about that point. (Plus the float rounding of an event point far from the origin.)
    /// </summary>
    public const double ImpactPointTolerance = 1e-3;

    private static readonly int[] Rates = [30, 60, 144, 240];

    public static string? Compare(WorldSpec spec)
    {
        float seconds = spec.Steps.Length / 60f;
        var runs = Rates.Select(rate => Record(spec, rate, seconds)).ToArray();
        int bodies = spec.Bodies.Length;
        for (int b = 0; b < bodies; b++)
        {
            // Valid until the first impact whose collider differs between two rates.
            double until = double.PositiveInfinity;
            var reference = runs[0].Impacts[b];
            for (int r = 1; r < runs.Length; r++)
            {
                var other = runs[r].Impacts[b];
                int n = Math.Min(reference.Count, other.Count);
                for (int k = 0; k < n; k++)
                {
                    // The same impact: the same collider at the same time (a slow approach can shift its time by
                    // round-off over the step, and everything after it by a lot: that is a different impact).
                    if (reference[k].Collider != other[k].Collider || Math.Abs(reference[k].Time - other[k].Time) > ImpactTimeTolerance ||
                        (reference[k].Normal - other[k].Normal).Length() > ImpactNormalTolerance ||
                        (reference[k].Point - other[k].Point).Length() > ImpactPointTolerance + 4e-7 * reference[k].Point.Length())
                    {
                        until = Math.Min(until, Math.Min(reference[k].Time, other[k].Time));
                        break;
                    }
                }

                if (reference.Count != other.Count)
                {
                    int k = n;
                    double a = k < reference.Count ? reference[k].Time : double.PositiveInfinity;
                    double c = k < other.Count ? other[k].Time : double.PositiveInfinity;
                    until = Math.Min(until, Math.Min(a, c) - 0.05);
                }
            }

            for (int s = 0; s < runs[0].Samples[b].Count; s++)
            {
                double time = (s + 1) / 6.0;
                if (time >= until - 0.05)
                {
                    break;
                }

                Double3 a = runs[0].Samples[b][s];
                for (int r = 1; r < runs.Length; r++)
                {
                    Double3 c = runs[r].Samples[b][s];
                    double error = (a - c).Length();
                    if (double.IsNaN(a.X) || double.IsNaN(c.X))
                    {
                        // Pushed out of a queued contact, or lagging, in one of the runs (see Record).
                        continue;
                    }

                    if (!(error <= Tolerance))
                    {
                        return string.Create(CultureInfo.InvariantCulture,
                            $"body {b} at t = {time:0.###}: {Rates[0]} Hz {a} vs {Rates[r]} Hz {c} ({error} m apart), first differing impact at {until}");
                    }
                }
            }
        }

        return null;
    }

    /// <summary>Added to a take-off's collider index, so that a take-off never matches an impact.</summary>
    private const int TakeOffMark = 1 << 20;

    private sealed record Impact(double Time, int Collider, System.Numerics.Vector3 Normal, System.Numerics.Vector3 Point);

    private sealed record Recording(List<Impact>[] Impacts, List<Double3>[] Samples);

    private static Recording Record(WorldSpec spec, int rate, float seconds)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = spec.Gravity, Deformation = spec.Deformation });
        var colliders = new Dictionary<ColliderId, int>();
        for (int k = 0; k < spec.Colliders.Length; k++)
        {
            colliders[world.AddCollider(spec.Colliders[k].ToDef(spec.Offset))] = k;
        }

        var bodies = spec.Bodies.Select(b => world.CreateBody(b.ToDef(spec.Offset))).ToArray();
        var index = new Dictionary<BodyId, int>();
        for (int b = 0; b < bodies.Length; b++)
        {
            index[bodies[b]] = b;
        }

        var impacts = bodies.Select(_ => new List<Impact>()).ToArray();
        // A collision with queued contacts pushes the body out of them once a frame (model.md, "Pending contacts"): its
        // centre then depends on the frame rate until the collision ends, and is not compared.
        var pushed = new bool[bodies.Length];
        var samples = bodies.Select(_ => new List<Double3>()).ToArray();
        int frames = (int)Math.Round(seconds * rate);
        int perSample = rate / 6 == 0 ? 1 : rate / 6;
        for (int f = 1; f <= frames; f++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (!index.TryGetValue(e.Body, out int b))
                {
                    continue;
                }

                // A take-off is compared as an impact is: where the collision before it was pushed out of queued contacts
                // (once a frame, below), its take-off point follows the frame rate, and all that comes after it may differ
                // as after a differing impact (steady soak world 3VGKBJ3gUDv1: a squashed plank pushed out of a hull and a
                // box at 240 Hz also touched the floor, left its collision 7.9 cm from where it left at 30 Hz and met the
                // next collider at the same vertex, so that impact agreed, but left that one 10 ms apart).
                if (e.Kind is CartoonEventKind.Impact or CartoonEventKind.TakeOff)
                {
                    impacts[b].Add(new Impact(e.Time, (colliders.TryGetValue(e.Collider, out int c) ? c : -1) + (e.Kind == CartoonEventKind.TakeOff ? TakeOffMark : 0), e.Normal, e.Point));
                }

                pushed[b] = e.Kind switch
                {
                    CartoonEventKind.ContactQueued => true,
                    CartoonEventKind.TakeOff or CartoonEventKind.CameToRest or CartoonEventKind.SlideStarted => false,
                    _ => pushed[b],
                };
            }

            if (f % perSample == 0)
            {
                for (int b = 0; b < bodies.Length; b++)
                {
                    // A lagging body's state is at its own clock, behind the world's (it catches up: the CatchesUp
                    // invariant): its centre is not at the common time, and is not compared either.
                    bool behind = world.IsLagging(bodies[b]);
                    samples[b].Add(pushed[b] || behind ? new Double3(double.NaN, double.NaN, double.NaN) : world.ExactCenter(bodies[b]));
                }
            }
        }

        return new Recording(impacts, samples);
    }
}
