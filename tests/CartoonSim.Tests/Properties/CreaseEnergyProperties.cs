using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Random bodies set down still on a steep slope beside a box's face downhill of it (the slope's angle, the body's
/// shape, size, turn and style, the gap to the face, planar or in space): no collision that ends in a take-off leaves the
/// body with more energy (its centre's height plus v^2 / 2g) than it met the surface with, whatever the pending planes
/// pushed it out of while it squashed (model.md, "Decision (the rise of a turn)"). Regression of this property:
/// <c>CreaseRestTests.HullBody_LeavesTheFaceWithNoMoreEnergyThanItMetItWith_WhenTheSlopeIsQueued</c> (the slope queued at
/// the impact, pushed out of up the face: 7.6 mm above).
/// </summary>
[TestFixture]
public sealed class CreaseEnergyProperties
{
    internal sealed record CreaseSpec(float Slope, float Turn, float Size, float Gap, CartoonStyle Style, bool Planar)
    {
        public override string ToString() =>
            $"slope {Slope} rad, turn {Turn} rad, size {Size}, gap {Gap} m, style (r {Style.Restitution}, smax {Style.MaxStretch}, smin {Style.MinSquash}, kstr {Style.StretchRate}, ksq {Style.SquashRate}, rest {Style.RestSpeed}, friction {Style.Friction}, never {Style.NeverRest}), planar {Planar}";
    }

    private static readonly Gen<CreaseSpec> Spec =
        from slope in Gen.Float[0.8f, 1.36f]
        from turn in Gen.Float[0f, 6.283f]
        from size in Gen.Float[0.5f, 2f]
        from gap in Gen.Float[5e-4f, 0.04f]
        from style in WorldGen.Style
        from planar in Gen.Bool
        select new CreaseSpec(slope, turn, size, gap, style, planar);

    // The irregular hexagon of soak world 5upbysLn2Yk2 (0.2 m across, 0.1 m thick), scaled by the spec's size.
    private static readonly Vector3[] Hexagon =
    [
        new(0.1f, 0f, -0.05f), new(0.05f, 0.08f, -0.05f), new(-0.06f, 0.07f, -0.05f), new(-0.1f, -0.01f, -0.05f), new(-0.04f, -0.09f, -0.05f), new(0.06f, -0.07f, -0.05f),
        new(0.1f, 0f, 0.05f), new(0.05f, 0.08f, 0.05f), new(-0.06f, 0.07f, 0.05f), new(-0.1f, -0.01f, 0.05f), new(-0.04f, -0.09f, 0.05f), new(0.06f, -0.07f, 0.05f),
    ];

    [Test]
    public void TakeOff_LeavesNoMoreEnergyThanTheImpactBrought_WhenABodySlidesIntoACrease()
    {
        int takeOffs = 0;
        PropertySeeds.Sample(Spec, spec => System.Threading.Interlocked.Add(ref takeOffs, Run(spec)), 64, s => s.ToString());
        TestContext.Out.WriteLine($"{takeOffs} take-offs checked");
        Assert.That(takeOffs, Is.GreaterThan(64), "take-offs checked");
    }

    // Fixed (docs/reliability.md, "the take-off turn"): a rigid hexagon (s_min = s_max = 1) on a 76.4 degree slope left the
    // box's face at t = 0.9576 s at 0.32 m/s, its collision's turn cut to 1.5 % in the slot; the free path turned its axis
    // onto the velocity at its first instant, unchecked, 17 mm into the slope; the slope's collision pushed it out along
    // the slope's normal, 13 mm into the face, and the pushes out of the face and then the slope lifted it: it left 7.3 mm
    // above the energy the slide brought (hand-built: TakeOffTurnTests). That turn is now kept out of the slope and held.
    [TestCase("0000c3-Xy1vK")]
    public void TakeOff_LeavesNoMoreEnergyThanTheImpactBrought_ForItsRegressionSeed(string seed)
    {
        Spec.Sample(spec => { Run(spec); }, seed: seed, iter: 1, threads: 1, print: s => s.ToString());
    }

    /// <summary>Runs one world 4 s at 60 Hz, checking every take-off; returns how many were checked.</summary>
    private static int Run(CreaseSpec spec)
    {
        const float g = 9.81f;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -g, 0f), Deformation = spec.Planar ? DeformationMode.Planar : DeformationMode.Volume });
        // The slope through the origin, running down to the left into the box's right face at x = -0.3.
        var n1 = new Vector3(-MathF.Sin(spec.Slope), MathF.Cos(spec.Slope), 0f);
        world.AddCollider(ColliderDef.HalfSpace(n1, Vector3.Zero));
        const float face = -0.3f;
        world.AddCollider(ColliderDef.Box(new Vector3(face - 0.5f, 0f, 0f), new Vector3(0.5f, 2f, 1f)));
        var points = new Vector3[Hexagon.Length];
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, spec.Turn);
        float least = float.PositiveInfinity, left = float.PositiveInfinity;
        for (int k = 0; k < points.Length; k++)
        {
            points[k] = Hexagon[k] * spec.Size;
            Vector3 p = Vector3.Transform(points[k], q);
            least = MathF.Min(least, Vector3.Dot(n1, p));
            left = MathF.Min(left, p.X);
        }

        // Set down still, its leftmost point the gap from the face and its lowest point along n1 0.1 mm above the slope.
        var start = new Vector3(face - left + spec.Gap, 0f, 0f);
        start.Y = (1e-4f - least - n1.X * start.X) / n1.Y;
        world.CreateBody(new BodyDef { Shape = ShapeDef.ConvexHull(points), Position = start, Orientation = q, Style = spec.Style });
        return CheckTakeOffEnergies(world, start.Y, g, 240);
    }

    /// <summary>
    /// Steps <paramref name="world"/> <paramref name="steps"/> times at 60 Hz and asserts that no take-off leaves with more
    /// energy (centre height plus v^2 / 2g, gravity <paramref name="g"/> along -y) than the surface met brought: a body set
    /// down still at height <paramref name="startY"/>, then what the slide it ends or the flight it left a take-off on
    /// brought (free flight keeps it). Returns how many take-offs were checked.
    /// </summary>
    internal static int CheckTakeOffEnergies(CartoonWorld world, double startY, float g, int steps)
    {
        int takeOffs = 0;
        double known = startY, met = double.NaN;
        for (int step = 0; step < steps; step++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                double energy = e.Point.Y + (double)e.Speed * e.Speed / (2.0 * g);
                switch (e.Kind)
                {
                    case CartoonEventKind.SlideEnded when e.Speed > 0f:
                        // Point is the centre and Speed the slide's speed where it ends (a slide ending at rest is no impact).
                        known = energy;
                        break;
                    case CartoonEventKind.SlideStarted:
                    case CartoonEventKind.CameToRest:
                    case CartoonEventKind.WokeUp:
                        // A collision that settles, and a rest, start no flight whose energy is known here.
                        known = double.NaN;
                        break;
                    case CartoonEventKind.Impact:
                        met = known;
                        break;
                    case CartoonEventKind.TakeOff:
                        // Point is the centre and Speed the take-off speed; the bounce floor (1 mm/s) adds 5e-8 m.
                        if (!double.IsNaN(met))
                        {
                            Assert.That(energy, Is.LessThanOrEqualTo(met + 1e-6), $"take-off at t = {e.Time:F4} s from {e.Collider} (normal {e.Normal})");
                            takeOffs++;
                        }

                        known = energy;
                        met = double.NaN;
                        break;
                }
            }
        }

        return takeOffs;
    }
}
