using System;
using System.Numerics;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Random impacts of two cartoon bodies (any shape, mass, style, speed and aim, zero gravity so nothing else acts): no
/// penetration between them beyond 1e-4 m at any step, and momentum after the impact equal to momentum before to 1e-5
/// of the momenta involved.
/// </summary>
[TestFixture]
public sealed class BodyPairProperties
{
    internal sealed record PairSpec(ShapeDef ShapeA, ShapeDef ShapeB, CartoonStyle StyleA, CartoonStyle StyleB, float DensityA, float DensityB,
        Vector3 Direction, float Gap, float SpeedA, float SpeedB, Vector3 Miss, Quaternion OrientationA, Quaternion OrientationB)
    {
        public override string ToString() =>
            $"A {ShapeA.Kind} {WorldGen.Reach(ShapeA)} r{StyleA.Restitution} rho{DensityA} v{SpeedA}; B {ShapeB.Kind} {WorldGen.Reach(ShapeB)} r{StyleB.Restitution} rho{DensityB} v{SpeedB}; dir {Direction} gap {Gap} miss {Miss}";
    }

    private static readonly Gen<ShapeDef> Shape = WorldGen.BodyShape(0.05f, 0.5f);

    private static readonly Gen<PairSpec> Pair =
        from shapeA in Shape
        from shapeB in Shape
        from styleA in WorldGen.Style
        from styleB in WorldGen.Style
        from densityA in Gen.Float[0.1f, 10f]
        from densityB in Gen.Float[0.1f, 10f]
        from direction in WorldGen.UnitVector
        from gap in Gen.Float[0.05f, 3f]
        from speedA in Gen.Float[0.5f, 30f]
        from speedB in Gen.Float[-5f, 30f]
        from miss in WorldGen.UnitVector
        from missScale in Gen.Float[0f, 0.3f]
        from qa in WorldGen.Rotation
        from qb in WorldGen.Rotation
        select new PairSpec(shapeA, shapeB, styleA, styleB, densityA, densityB, direction, gap, speedA, speedB, miss * missScale, qa, qb);

    [Test]
    public void BodyPairs_NeverPenetrateAndConserveMomentum_OverRandomImpacts()
    {
        int impacts = 0;
        PropertySeeds.Sample(Pair, spec =>
        {
            var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true });
            float separation = WorldGen.Reach(spec.ShapeA) * spec.StyleA.MaxStretch + WorldGen.Reach(spec.ShapeB) * spec.StyleB.MaxStretch + spec.Gap;
            Vector3 pb = spec.Direction * separation + spec.Miss;
            BodyId a = w.CreateBody(new BodyDef { Shape = spec.ShapeA, Style = spec.StyleA, Density = spec.DensityA, Orientation = spec.OrientationA, Velocity = spec.Direction * spec.SpeedA });
            BodyId b = w.CreateBody(new BodyDef { Shape = spec.ShapeB, Style = spec.StyleB, Density = spec.DensityB, Orientation = spec.OrientationB, Position = pb, Velocity = -spec.Direction * spec.SpeedB });
            float ma = w.GetMass(a), mb = w.GetMass(b);
            Vector3 before = ma * w.GetMotion(a).Velocity + mb * w.GetMotion(b).Velocity;
            float scale = ma * w.GetMotion(a).Velocity.Length() + mb * w.GetMotion(b).Velocity.Length();
            bool hit = false;
            var log = new System.Text.StringBuilder();
            for (int k = 0; k < 120; k++)
            {
                w.Step(1f / 60f);
                foreach (CartoonEvent e in w.Events)
                {
                    hit |= e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull;
                    log.Append($"\n{e.Time:F5} {e.Body.Index} {e.Kind} other {e.OtherBody.Index} v {e.Speed} v_a {w.GetMotion(a).Velocity} v_b {w.GetMotion(b).Velocity}");
                }

                // Between poses at the same time: a body that lags (its state behind world time) is compared once it caught up.
                float d = w.IsLagging(a) || w.IsLagging(b) ? 0f : w.SignedDistance(a, b);
                if (!(d > -1e-4f))
                {
                    throw new Exception($"bodies penetrate by {-d} m at step {k}");
                }
            }

            if (w.GetMode(a) != BodyMode.FreeSpace || w.GetMode(b) != BodyMode.FreeSpace || w.IsLagging(a) || w.IsLagging(b))
            {
                return;
            }

            Vector3 after = ma * w.GetMotion(a).Velocity + mb * w.GetMotion(b).Velocity;
            if (!((after - before).Length() <= 1e-5f * scale))
            {
                throw new Exception($"momentum {before} became {after} (|dp| = {(after - before).Length()}, allowed {1e-5f * scale}){log}");
            }

            if (hit)
            {
                System.Threading.Interlocked.Increment(ref impacts);
            }
        }, count: 150, print: s => s.ToString());
        // Most draws aim the bodies at each other: the property is not vacuous.
        Assert.That(impacts, Is.GreaterThan(75));
    }
}
