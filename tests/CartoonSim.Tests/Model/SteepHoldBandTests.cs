using System;
using System.Numerics;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// A steep path whose speed across gravity is under the hold speed (1 mm/s here) has a band round its apex where the
/// velocity itself is slower than the hold speed. A stretch of flight that starts faster follows the path's lean through
/// that band, so a stretch cut inside it starts on the lean and reads the path's own window from its axis; held there,
/// the axis kept the lean of wherever the stretch started, and the stretch after the cut took a narrower window from it
/// (steady soak world 0ssUZrP0SrU2: a box thrown up beside a box collider, held out of it by the take-off lift, leaned
/// 0.031 rad at 240 Hz and 0.0205 rad at 30 Hz 3 ms past its apex, 2.5 mm apart).
/// </summary>
public sealed class SteepHoldBandTests
{
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    // 1 mm/s across, so the full window is W = sqrt(0.001 x 9.81 / 2 pi) = 0.0395134 m/s.
    // Rising at 0.04475 m/s: outside the window, the axis along the velocity (lean atan(0.001 / 0.04475) = 0.022346 rad).
    private static readonly Vector3 Outside = new(-0.001f, 0.04475f, 0f);

    // Rising at 3.875 mm/s: 4.0 mm/s in all, inside the hold band.
    private static readonly Vector3 InBand = new(-0.001f, 0.003875f, 0f);

    // Falling at 0.037 m/s: inside the window, k = 0.037 / W = 0.936390, the lean atan(0.001 k² / 0.037) = 0.0236980 rad.
    private static readonly Vector3 Falling = new(-0.001f, -0.037f, 0f);

    /// <summary>The angle (rad) of the axis line of <paramref name="q"/> from the vertical.</summary>
    private static float Lean(Quaternion q)
    {
        Vector3 axis = Alignment.PrincipalAxis(q);
        return MathF.Atan(MathF.Abs(axis.X) / MathF.Abs(axis.Y));
    }

    /// <summary>An orientation whose axis lies along <paramref name="v"/> (turned from the identity's x axis).</summary>
    private static Quaternion Along(Vector3 v) => Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.Atan2(v.Y, v.X));

    [Test]
    public void SteepPath_FollowsItsLean_WhenItsVelocityIsUnderTheHoldSpeed()
    {
        // In the band the lean is down x along + across x k²: k = 0.003875 / W = 0.098068, tan = 0.001 k² / 0.003875 =
        // 0.0024819 rad. Held, the axis stayed on its start line, 0.022346 rad.
        Quaternion q = Along(Outside);
        float sign = 1f;
        Alignment.AlignAlongPath(ref q, ref sign, Outside, InBand, Gravity);
        Assert.That(Lean(q), Is.EqualTo(0.0024819f).Within(2e-6f));
    }

    [Test]
    public void SteepPath_EndsAsUncut_WhenCutWhereItsVelocityIsUnderTheHoldSpeed()
    {
        Quaternion uncut = Along(Outside);
        float uncutSign = 1f;
        Alignment.AlignAlongPath(ref uncut, ref uncutSign, Outside, Falling, Gravity);

        // Cut in the band: held there on its start line, the axis showed the window sqrt(0.001 x 0.003875 / 0.022346) =
        // 0.01317 m/s (over a quarter of W, so kept), outside which the axis is the velocity's: 0.027027 rad at the end.
        Quaternion cut = Along(Outside);
        float cutSign = 1f;
        Alignment.AlignAlongPath(ref cut, ref cutSign, Outside, InBand, Gravity);
        Alignment.AlignAlongPath(ref cut, ref cutSign, InBand, Falling, Gravity);

        Assert.That(Lean(uncut), Is.EqualTo(0.0236980f).Within(1e-5f));
        Assert.That(Lean(cut), Is.EqualTo(0.0236980f).Within(1e-5f));
    }

    [Test]
    public void SteepBox_LeansTheSameAt30And240Hz_WhenAStepEndsWhereItsVelocityIsUnderTheHoldSpeed()
    {
        // Thrown up at 4.868 m/s, 1 mm/s across: the apex is at 4.868 / 9.81 = 0.496228 s. At 240 Hz the step ending at
        // 119/240 s (0.495833 s, rising at 3.9 mm/s) ends in the hold band, the one before it (0.491667 s, rising at
        // 0.0448 m/s) outside the window. At 0.5 s both rates fall at 0.037 m/s, inside the window: the lean there is
        // 0.0236980 rad (the path's window); held in the band, the 240 Hz axis read the window 0.0132 m/s from its held
        // lean and leaned 0.027027 rad (the velocity's own).
        float lean30 = LeanAtHalfSecond(30);
        float lean240 = LeanAtHalfSecond(240);
        Assert.That(lean30, Is.EqualTo(0.0236980f).Within(1e-5f));
        Assert.That(lean240, Is.EqualTo(lean30).Within(1e-6f));
    }

    private static float LeanAtHalfSecond(int rate)
    {
        var world = new CartoonWorld(new WorldDef());
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.2f, 0.25f, 0.3f)),
            Velocity = new Vector3(-0.001f, 4.868f, 0f),
            Style = CartoonStyle.Soft,
        });
        for (int f = 1; f <= rate / 2; f++)
        {
            world.Step(1f / rate);
        }

        return Lean(world.GetPose(body).Orientation);
    }
}
