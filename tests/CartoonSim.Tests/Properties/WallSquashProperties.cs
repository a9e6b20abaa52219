using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Random pairs of balls (radii, styles, densities, speeds, aims, planar or in space, zero gravity): ball A flies into a
/// wall and squashes against it, ball B follows and hits it from the wall's far side at some moment of that squash (or
/// just before, or after). Neither ball's pose crosses the wall beyond the contact tolerance at any step, whatever the
/// body–body event (a queued contact, a bounce off the backed ball, a stuck pair resolved). Regressions of this
/// property: <c>WallSquashTests</c> (seed 0000c3-Xy0d5, the plane moving with the pair's centre of mass carried A 3.2 cm
/// through the wall; seed 0000c3-Xy3pH1, a stuck pair pushed A off B 1.9 cm into the wall).
/// </summary>
[TestFixture]
public sealed class WallSquashProperties
{
    internal sealed record WallSquashSpec(float RadiusA, float RadiusB, CartoonStyle StyleA, CartoonStyle StyleB, float DensityA, float DensityB,
        float SpeedA, float SlantA, float SpeedB, float Lead, Vector2 Aim, bool Planar)
    {
        public override string ToString() =>
            $"A r{RadiusA} e{StyleA.Restitution} smax{StyleA.MaxStretch} rho{DensityA} v{SpeedA} slant{SlantA}; B r{RadiusB} e{StyleB.Restitution} rho{DensityB} v{SpeedB} lead {Lead} aim {Aim} planar {Planar}";
    }

    private static readonly Gen<WallSquashSpec> Spec =
        from ra in Gen.Float[0.1f, 0.5f]
        from rb in Gen.Float[0.1f, 0.5f]
        from sa in WorldGen.Style
        from sb in WorldGen.Style
        from da in Gen.Float[0.2f, 5f]
        from db in Gen.Float[0.2f, 5f]
        from va in Gen.Float[2f, 15f]
        from slant in Gen.Float[-0.8f, 0.8f]
        from vb in Gen.Float[2f, 20f]
        from lead in Gen.Float[-0.05f, 0.25f]
        from ax in Gen.Float[-0.8f, 0.8f]
        from ay in Gen.Float[-0.8f, 0.8f]
        from planar in Gen.Bool
        select new WallSquashSpec(ra, rb, sa, sb, da, db, va, slant, vb, lead, new Vector2(ax, ay), planar);

    [Test]
    public void BallsNeverCrossAWall_WhenOneHitsTheOtherSquashingAgainstIt()
    {
        int busyHits = 0;
        PropertySeeds.Sample(Spec, spec =>
        {
            var w = new CartoonWorld(new WorldDef
            {
                Gravity = Vector3.Zero,
                Deformation = spec.Planar ? DeformationMode.Planar : DeformationMode.Volume,
                BodyContacts = true,
                EventCapacity = 2048,
            });
            ColliderId wall = w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
            // A reaches the wall (x = 1) after 1 m of travel along x; B, behind it, reaches the place A touches the wall
            // Lead seconds after A does (aimed off centre by up to 0.8 of the two radii).
            var dirA = Vector3.Normalize(new Vector3(1f, spec.SlantA, 0f));
            var pa = new Vector3(-spec.RadiusA, 0f, 0f);
            Vector3 hitA = pa + dirA * ((1f - spec.RadiusA - pa.X) / dirA.X);
            float tA = Vector3.Distance(pa, hitA) / spec.SpeedA;
            var offset = new Vector3(0f, spec.Aim.X, spec.Planar ? 0f : spec.Aim.Y) * (spec.RadiusA + spec.RadiusB);
            Vector3 target = hitA + offset - new Vector3(spec.RadiusA + spec.RadiusB, 0f, 0f) * 0.9f;
            float travel = spec.SpeedB * (tA + spec.Lead);
            var dirB = Vector3.Normalize(new Vector3(1f, 0.3f * spec.SlantA, 0f));
            Vector3 pb = target - dirB * travel;
            float clear = spec.RadiusA * spec.StyleA.MaxStretch + spec.RadiusB * spec.StyleB.MaxStretch;
            if (Vector3.Distance(pa, pb) < clear + 0.01f || Vector3.Distance(pa + dirA * spec.SpeedA * 0.05f, pb + dirB * spec.SpeedB * 0.05f) < clear)
            {
                // B would start on A (a placement, not this property).
                pb = pa - dirB * (clear + 0.05f) - dirB * travel;
            }

            BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(spec.RadiusA), Position = pa, Velocity = dirA * spec.SpeedA, Style = spec.StyleA, Density = spec.DensityA });
            BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(spec.RadiusB), Position = pb, Velocity = dirB * spec.SpeedB, Style = spec.StyleB, Density = spec.DensityB });
            for (int k = 0; k < 90; k++)
            {
                w.Step(1f / 60f);
                foreach (CartoonEvent e in w.Events)
                {
                    if (e.Kind == CartoonEventKind.ContactQueued && !e.OtherBody.IsNull)
                    {
                        System.Threading.Interlocked.Increment(ref busyHits);
                    }
                }

                foreach (BodyId body in new[] { a, b })
                {
                    float d = w.SignedDistance(body, wall, out _);
                    if (!(d > -1e-4f))
                    {
                        throw new Exception($"{(body == a ? "A" : "B")} {-d} m through the wall at step {k} ({w.GetMode(body)})");
                    }
                }
            }
        }, count: 120, print: s => s.ToString());
        // Many draws reach A while it squashes (B queued as its pending contact): the property is not vacuous.
        Assert.That(busyHits, Is.GreaterThan(20));
    }
}
