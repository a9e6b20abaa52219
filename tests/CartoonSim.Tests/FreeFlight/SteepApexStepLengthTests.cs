using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// A steep free path (speed across gravity under 9.81 / 2 pi = 1.56 m/s) whose start axis shows a narrow window leans far
/// on either side of its apex; a step that crosses the apex must turn the axis through the vertical, as shorter steps
/// do, or an asymmetric body flies on turned half a turn the other way and lands otherwise (seed c56jP00U0A_1).
/// </summary>
public sealed class SteepApexStepLengthTests
{
    /// <summary>A lopsided tetrahedron (no half turn maps it onto itself), about 0.3 m long along its principal axis.</summary>
    private static readonly Vector3[] Tetrahedron =
    [
        new(0.3f, 0f, 0f),
        new(-0.3f, 0.1f, 0f),
        new(0f, -0.1f, 0.15f),
        new(0.05f, -0.12f, -0.15f),
    ];

    /// <summary>Centres (m) and orientations at every 1/30 s for <paramref name="seconds"/>, the world stepped at <paramref name="rate"/> Hz.</summary>
    private static (Double3[] Centres, Quaternion[] Orientations) Run(int rate, double seconds)
    {
        var world = new CartoonWorld(new WorldDef());
        world.AddCollider(ColliderDef.Floor(-0.6f));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(Tetrahedron),
            // Across gravity 1.5 m/s (steep), rising at 0.427 m/s: inside the full window sqrt(1.5 x 9.81 / 2 pi) =
            // 1.53 m/s and above a quarter of it, so the axis, created along the velocity, shows the window 0.427 m/s.
            Velocity = new Vector3(1.5f, 0.427f, 0f),
            Style = CartoonStyle.Soft,
        });
        int samples = (int)Math.Round(seconds * 30.0);
        var centres = new Double3[samples];
        var orientations = new Quaternion[samples];
        int perSample = rate / 30;
        for (int f = 1; f <= samples * perSample; f++)
        {
            world.Step(1f / rate);
            if (f % perSample == 0)
            {
                centres[(f / perSample) - 1] = world.ExactCenter(body);
                orientations[(f / perSample) - 1] = world.GetPose(body).Orientation;
            }
        }

        return (centres, orientations);
    }

    [Test]
    public void SteepHull_FliesAndLandsTheSameAtEveryStepLength_WhenOneStepCrossesItsApex()
    {
        // The apex is at 0.427 / 9.81 = 43.5 ms. At 30 Hz the step from 1/30 s (rising at 0.100 m/s, the axis leaning
        // atan(1.5 x 0.100 / 0.427²) = 39 degrees from upright) to 2/30 s (falling at 0.227 m/s, 62 degrees on the other
        // side) turns the axis 101 degrees through the vertical; one turn onto the end lean went 79 degrees the other
        // way, through the level, half a turn from the 60 Hz pose about the path plane's normal (whose steps cross
        // the apex from 0.100 to 0.064 m/s: 39 + 28 degrees). The centre is ballistic until the landing; turned so, the
        // lopsided hull met the floor 18 ms later (0.290 s, not 0.272 s) with another vertex, 2.7 cm apart at 0.3 s.
        // Compared through the slide that follows and into its rest (1.27 s): at 0.953557 s (the same time, point and
        // normal at both rates) its swinging vertex meets the floor again and it starts a slide along x with its axis
        // on the normal, across the slide's line to round-off (cosine +1.2e-7 at 30 Hz, -6e-8 at 60 Hz). The nearer end
        // of the line is round-off's there, and the two ends of this lopsided hull are two poses: the start turn takes
        // the lower one (a half turn about z from the other) at both rates (`AlignSlideStart`; docs/model.md, "Decision
        // (an axis across the slide's line)"). Onto the nearer end the axis turned 90 degrees one way at 30 Hz and the
        // other at 60 Hz, and the centres were 1.9 cm apart at 0.967 s (y -0.5057 against -0.4869 m); with the
        // lower-end rule removed this test fails there.
        var (a, qa) = Run(30, 1.4);
        var (b, qb) = Run(60, 1.4);
        for (int k = 0; k < a.Length; k++)
        {
            double time = (k + 1) / 30.0;
            // The same rotation (q and -q are one): |q . q'| = cos(half the angle between them).
            float dot = MathF.Abs(Quaternion.Dot(qa[k], qb[k]));
            Assert.That(dot, Is.GreaterThan(1f - 1e-6f), $"orientation at t = {time:0.000} s: {qa[k]} at 30 Hz, {qb[k]} at 60 Hz");
            Assert.That((a[k] - b[k]).Length(), Is.LessThan(1e-5), $"centre at t = {time:0.000} s: {a[k]} at 30 Hz, {b[k]} at 60 Hz");
        }
    }
}
