using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Friction between bodies (docs/model.md, "Stacking: friction between bodies") over random boxes, speeds and
/// frictions: a box resting on a kinematic platform is carried at 0.2-1.2 m/s, and a narrower box of random size and
/// friction mu (0.25-1) is created 1 mm above it, 0.2 m ahead of its centre. It lands with no speed along the platform,
/// so it slides on the lower box for exactly v / (mu g) and slips exactly v^2 / (2 mu g) behind it (to 1e-4), the lower
/// box moving with the platform exactly all the while; then it rests on it and is carried, held there (to 1e-5 m) for 1 s.
/// </summary>
[TestFixture]
public sealed class BodyFrictionProperties
{
    private const float Dt = 1f / 60f;
    private const float G = 9.81f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    internal sealed record FrictionSpec(float LowerHeight, float LowerWidth, float UpperHeight, float UpperWidth, float Speed, float Friction)
    {
        public override string ToString() =>
            $"lower h{LowerHeight} w{LowerWidth}, upper h{UpperHeight} w{UpperWidth} mu {Friction}, platform {Speed} m/s";
    }

    private static readonly Gen<FrictionSpec> Spec =
        from lh in Gen.Float[0.2f, 0.8f]
        from lw in Gen.Float[1f, 1.6f]
        from uh in Gen.Float[0.2f, 0.8f]
        from uw in Gen.Float[0.2f, 0.5f]
        from speed in Gen.Float[0.2f, 1.2f]
        from mu in Gen.Float[0.25f, 1f]
        select new FrictionSpec(lh, lw, uh, uw, speed, mu);

    [Test]
    public void BoxDroppedOnACarriedBox_SlipsAsCoulombFrictionAllows_OverRandomBoxes()
    {
        PropertySeeds.Sample(Spec, Check, 40, s => s.ToString());
    }

    private static void Check(FrictionSpec spec)
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(20f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        // Boxes stand with their principal axis (local x, the height) vertical.
        ShapeDef lowerShape = ShapeDef.Box(new Vector3(0.5f * spec.LowerHeight, 0.5f * spec.LowerWidth, 0.5f * spec.LowerWidth));
        ShapeDef upperShape = ShapeDef.Box(new Vector3(0.5f * spec.UpperHeight, 0.5f * spec.UpperWidth, 0.5f * spec.UpperWidth));
        BodyId lower = w.CreateBody(new BodyDef { Shape = lowerShape, Position = new Vector3(0f, 0.5f * spec.LowerHeight + 1e-3f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        int moving = 0;
        void Step()
        {
            w.MoveKinematic(platform, new Vector3(spec.Speed * moving * Dt, -0.25f, 0f));
            w.Step(Dt);
        }

        for (int k = 0; k < 60; k++)
        {
            Step();
        }

        Assert.That(w.GetMode(lower), Is.EqualTo(BodyMode.Rest), $"setup: the lower box rests; {spec}");
        for (int k = 0; k < 10; k++)
        {
            moving++;
            Step();
        }

        Vector3 c = w.GetPose(lower).Center;
        float lowerStart = c.X;
        int movesSinceDrop = 0;
        BodyId upper = w.CreateBody(new BodyDef
        {
            Shape = upperShape, Position = new Vector3(c.X + 0.2f, c.Y + 0.5f * (spec.LowerHeight + spec.UpperHeight) + 1e-3f, 0f),
            Style = CartoonStyle.Figure1.WithFriction(spec.Friction), Orientation = Upright,
        });

        double started = double.NaN, ended = double.NaN;
        float startOffset = float.NaN;
        for (int k = 0; k < 120 && w.GetMode(upper) != BodyMode.Rest; k++)
        {
            moving++;
            movesSinceDrop++;
            Step();
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == upper && e.Kind == CartoonEventKind.SlideStarted)
                {
                    started = e.Time;
                    startOffset = w.GetPose(upper, e.Time).Center.X - w.GetPose(lower, e.Time).Center.X;
                }
                else if (e.Body == upper && e.Kind == CartoonEventKind.SlideEnded)
                {
                    ended = e.Time;
                }
            }
        }

        float v = spec.Speed;
        float mu = spec.Friction;
        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), $"the upper box rests; {spec}");
        Assert.That(ended - started, Is.EqualTo(v / (mu * G)).Within(1e-4), $"slide time v / (mu g); {spec}");
        float offset = w.GetPose(upper).Center.X - w.GetPose(lower).Center.X;
        Assert.That(offset - startOffset, Is.EqualTo(-v * v / (2f * mu * G)).Within(1e-4f), $"slip v^2 / (2 mu g); {spec}");
        Assert.That(w.GetPose(lower).Center.X - lowerStart, Is.EqualTo(v * movesSinceDrop * Dt).Within(1e-5f), $"the lower box is not disturbed; {spec}");
        Assert.That(w.SignedDistance(upper, lower), Is.InRange(-1e-4f, 2e-3f), $"on the lower box; {spec}");
        for (int k = 0; k < 60; k++)
        {
            moving++;
            Step();
            Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), $"carried; {spec}");
            Assert.That(w.GetPose(upper).Center.X - w.GetPose(lower).Center.X, Is.EqualTo(offset).Within(1e-5f), $"held on the lower box; {spec}");
        }
    }
}
