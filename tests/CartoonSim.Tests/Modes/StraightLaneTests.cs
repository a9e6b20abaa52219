using System;
using System.Numerics;
using System.Runtime.Intrinsics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// The collision pass poses head-on bounces eight at a time in vector lanes; each lane must give the scalar pose's
/// bits. These check the lane pieces one by one against the scalar calls they stand for, over random inputs with the
/// awkward values in (exact zeros of both signs, axis-aligned and 90-degree rotations, directions too short to normalise).
/// </summary>
public class StraightLaneTests
{
    private const int Samples = 40_000;

    [Test]
    public void LaneRotation_GivesCreateFromQuaternionsBits_ForRandomRotations()
    {
        var random = new Random(11);
        Span<float> x = stackalloc float[8], y = stackalloc float[8], z = stackalloc float[8], w = stackalloc float[8];
        for (int n = 0; n < Samples / 8; n++)
        {
            for (int k = 0; k < 8; k++)
            {
                Quaternion q = RandomRotation(random);
                (x[k], y[k], z[k], w[k]) = (q.X, q.Y, q.Z, q.W);
            }

            var r = CartoonWorld.LaneRotation.From(Vector256.Create<float>(x), Vector256.Create<float>(y), Vector256.Create<float>(z), Vector256.Create<float>(w));
            for (int k = 0; k < 8; k++)
            {
                var m = Matrix4x4.CreateFromQuaternion(new Quaternion(x[k], y[k], z[k], w[k]));
                float[] expected = [m.M11, m.M12, m.M13, m.M21, m.M22, m.M23, m.M31, m.M32, m.M33];
                float[] actual = [r.XX[k], r.XY[k], r.XZ[k], r.YX[k], r.YY[k], r.YZ[k], r.ZX[k], r.ZY[k], r.ZZ[k]];
                for (int e = 0; e < 9; e++)
                {
                    Assert.That(Bits(actual[e]), Is.EqualTo(Bits(expected[e])), $"entry {e} of ({x[k]}, {y[k]}, {z[k]}, {w[k]})");
                }
            }
        }
    }

    [Test]
    public void LaneDot_GivesVector3DotsBits_WithSignedZeros()
    {
        var random = new Random(12);
        Span<float> a = stackalloc float[48];
        for (int n = 0; n < Samples / 8; n++)
        {
            for (int k = 0; k < a.Length; k++)
            {
                a[k] = RandomComponent(random);
            }

            Vector256<float> dot = CartoonWorld.Dot(Lane(a, 0), Lane(a, 1), Lane(a, 2), Lane(a, 3), Lane(a, 4), Lane(a, 5));
            for (int k = 0; k < 8; k++)
            {
                float expected = Vector3.Dot(new Vector3(a[k], a[8 + k], a[16 + k]), new Vector3(a[24 + k], a[32 + k], a[40 + k]));
                Assert.That(Bits(dot[k]), Is.EqualTo(Bits(expected)), $"lane {k}");
            }
        }
    }

    [Test]
    public void LaneSupport_GivesShapeSupportsBits_ForSpheresBoxesAndCylinders()
    {
        var random = new Random(13);
        ShapeDef[] shapes = [ShapeDef.Sphere(0.5f), ShapeDef.Box(new Vector3(0.5f, 0.4f, 0.3f)), ShapeDef.Cylinder(0.4f, 0.5f), ShapeDef.Sphere(0.27f), ShapeDef.Cylinder(0.13f, 0.9f)];
        Span<float> sphere = stackalloc float[8], box = stackalloc float[8], a = stackalloc float[8], b = stackalloc float[8], c = stackalloc float[8];
        Span<float> dx = stackalloc float[8], dy = stackalloc float[8], dz = stackalloc float[8];
        var kinds = new ShapeDef[8];
        float allBits = BitConverter.Int32BitsToSingle(-1);
        int tiny = 0;
        for (int n = 0; n < Samples / 8; n++)
        {
            for (int k = 0; k < 8; k++)
            {
                ShapeDef shape = shapes[random.Next(shapes.Length)];
                kinds[k] = shape;
                bool isBox = shape.Kind == ShapeKind.Box;
                sphere[k] = shape.Kind == ShapeKind.Sphere ? allBits : 0f;
                box[k] = isBox ? allBits : 0f;
                a[k] = isBox ? shape.HalfExtents.X : shape.Radius;
                b[k] = isBox ? shape.HalfExtents.Y : shape.HalfLength;
                c[k] = isBox ? shape.HalfExtents.Z : 0f;
                // Some directions are too short to normalise (below 1e-15 in length): the support's fallback.
                float scale = random.Next(8) == 0 ? 1e-16f : 1f;
                dx[k] = RandomComponent(random) * scale;
                dy[k] = RandomComponent(random) * scale;
                dz[k] = RandomComponent(random) * scale;
                tiny += scale < 1f ? 1 : 0;
            }

            CartoonWorld.LaneSupport(Vector256.Create<float>(sphere), Vector256.Create<float>(box), Vector256.Create<float>(a), Vector256.Create<float>(b), Vector256.Create<float>(c),
                Vector256.Create<float>(dx), Vector256.Create<float>(dy), Vector256.Create<float>(dz), out Vector256<float> px, out Vector256<float> py, out Vector256<float> pz);
            for (int k = 0; k < 8; k++)
            {
                Vector3 expected = ShapeSupport.Support(kinds[k], new Vector3(dx[k], dy[k], dz[k]));
                Assert.That((Bits(px[k]), Bits(py[k]), Bits(pz[k])), Is.EqualTo((Bits(expected.X), Bits(expected.Y), Bits(expected.Z))), $"{kinds[k].Kind} along ({dx[k]}, {dy[k]}, {dz[k]})");
            }
        }

        Assert.That(tiny, Is.GreaterThan(Samples / 16), "directions too short to normalise");
    }

    [Test]
    public void UnheldLanes_GiveUnheldsBits_ForRandomCollisionsAtEveryPhase()
    {
        // Collisions of every preset style at random speeds, angles and stretches (a rigid style's degenerate phases
        // among them), each lane at its own time: before impact, exactly at 0, t_mid and t_out, inside either half, after.
        var random = new Random(14);
        CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid];
        var interpolations = new CollisionInterpolation[8];
        Span<float> t = stackalloc float[8], sIn = stackalloc float[8], sMid = stackalloc float[8], sOut = stackalloc float[8];
        Span<float> wIn = stackalloc float[8], wOut = stackalloc float[8], tMid = stackalloc float[8], tOut = stackalloc float[8];
        int squashing = 0, stretching = 0, held = 0;
        for (int n = 0; n < Samples / 8; n++)
        {
            for (int k = 0; k < 8; k++)
            {
                var velocity = new Vector3(RandomComponent(random), -0.05f - random.NextSingle(), RandomComponent(random)) * (0.1f + (20f * random.NextSingle()));
                CollisionInterpolation c = CollisionInterpolation.Compute(velocity, Vector3.UnitY, 0.5f + (1.5f * random.NextSingle()), 0.2f + random.NextSingle(),
                    styles[random.Next(styles.Length)], toRest: random.Next(8) == 0);
                interpolations[k] = c;
                t[k] = random.Next(8) switch
                {
                    0 => 0f,
                    1 => c.TimeMid,
                    2 => c.TimeOut,
                    3 => -0.01f * random.NextSingle(),
                    4 => c.TimeOut * (1f + random.NextSingle()),
                    _ => c.TimeOut * random.NextSingle(),
                };
                (sIn[k], sMid[k], sOut[k], wIn[k], wOut[k], tMid[k], tOut[k]) = (c.StretchIn, c.StretchMid, c.StretchOut, c.OmegaIn, c.OmegaOut, c.TimeMid, c.TimeOut);
                squashing += t[k] > 0f && t[k] < c.TimeMid ? 1 : 0;
                stretching += t[k] > c.TimeMid && t[k] < c.TimeOut ? 1 : 0;
                held += t[k] <= 0f || t[k] >= c.TimeOut ? 1 : 0;
            }

            Vector256<float> lanes = CollisionInterpolation.UnheldLanes(Vector256.Create<float>(t), Vector256.Create<float>(sIn), Vector256.Create<float>(sMid), Vector256.Create<float>(sOut),
                Vector256.Create<float>(wIn), Vector256.Create<float>(wOut), Vector256.Create<float>(tMid), Vector256.Create<float>(tOut));
            for (int k = 0; k < 8; k++)
            {
                float expected = interpolations[k].Unheld(t[k]);
                if (Bits(lanes[k]) != Bits(expected))
                {
                    Assert.Fail($"lane {k} at t = {t[k]:R} (t_mid {tMid[k]:R}, t_out {tOut[k]:R}): {lanes[k]:R} against {expected:R}");
                }
            }
        }

        // Every branch of Unheld was taken many times.
        Assert.That(squashing, Is.GreaterThan(Samples / 8), "lanes inside the squash half");
        Assert.That(stretching, Is.GreaterThan(Samples / 8), "lanes inside the stretch half");
        Assert.That(held, Is.GreaterThan(Samples / 8), "held lanes (before impact, after take-off)");
    }

    private static Vector256<float> Lane(ReadOnlySpan<float> values, int row) => Vector256.Create<float>(values.Slice(8 * row, 8));

    private static int Bits(float value) => BitConverter.SingleToInt32Bits(value);

    /// <summary>A component in [-1, 1], or one of 0, -0, 1, -1 a quarter of the time.</summary>
    private static float RandomComponent(Random random) => random.Next(4) == 0
        ? (random.Next(4) switch { 0 => 0f, 1 => -0f, 2 => 1f, _ => -1f })
        : (2f * random.NextSingle()) - 1f;

    /// <summary>A unit rotation: random, or a turn by a multiple of 45 degrees about a coordinate axis (exact zeros in it).</summary>
    private static Quaternion RandomRotation(Random random)
    {
        if (random.Next(3) == 0)
        {
            Vector3 axis = random.Next(3) switch { 0 => Vector3.UnitX, 1 => Vector3.UnitY, _ => Vector3.UnitZ };
            return Quaternion.CreateFromAxisAngle(random.Next(2) == 0 ? axis : -axis, random.Next(8) * MathF.PI / 4f);
        }

        var q = new Quaternion(RandomComponent(random), RandomComponent(random), RandomComponent(random), RandomComponent(random));
        return q.LengthSquared() > 1e-6f ? Quaternion.Normalize(q) : Quaternion.Identity;
    }
}
