using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body settling on an edge or a corner while a collider touches it on the far side (pinched between the two, which
/// hold nothing up) leaves along the surface, not at the bounce floor into the far collider. Soak world 4wOYEkkkDDj1
/// (traced on 73ba270): a never-rest box (0.096 x 0.70 m) thrown between a diamond hull's right tip and a box's lower left
/// corner came to lie across the gap between them, which along its normal n = (0.923, 0.385) is exactly its width.
/// Skimmed off the tip at the bounce floor, it was handed at once to the corner (queued), left from it at the bounce
/// floor into the tip again, and so on: every collision held it still for 0.727 ms and gravity never acted, so it hung
/// there, 3 events a collision, 69 every 1/60 s against a budget of 64: it lagged every other step, and was still behind
/// world time when the run ended (CatchesUp).
/// </summary>
public class PinchTests
{
    // The soak world cut down to its colliders and the one body (the world's bodies pass through each other, so the
    // others never touched it): a closed 4.64 m box of half-spaces, the diamond hull (tip at x = -0.71003836), a thin
    // turned hull and the box (lower left corner at (-0.51719415, -0.21350586)); a small box added inside the box at step 8.
    private static readonly float[] Steps =
    [
        1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 0.87234044f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f,
        1f / 60f, 0.11778781f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f, 1f / 60f,
    ];

    private static readonly Vector3 Tip = new(-0.71003836f, 0f, 0f);
    private static readonly Vector3 Corner = new(-0.51719415f, -0.21350586f, 0f);
    private const float HalfWidth = 0.04787896f;

    [Test]
    public void Gap_IsTheBoxWidth_AlongThePinchNormal()
    {
        // Corner - tip = (0.19284421, -0.21350586); along n = (0.9228848, 0.3850761): 0.177973 - 0.082216 = 0.095758 m,
        // the box's width 2 x 0.04787896 = 0.095758 m: it fits the gap only lying across it, touching both.
        var n = new Vector3(0.9228848f, 0.3850761f, 0f);
        Assert.That(Vector3.Dot(Corner - Tip, n), Is.EqualTo(2f * HalfWidth).Within(2e-6f));
    }

    [Test]
    public void NeverRestBox_FallsOutOfThePinch_InsteadOfHangingThere()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        const float w = 2.3184566f;
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-w, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(w, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -w, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, w, 0f)));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.39568716f, 0.45557192f), new Vector3(-1.1057255f, 1.2248407E-11f, 0f), Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.0725963f, 0.39987755f), new Vector3(-0.08482158f, 0f, 0f), new Quaternion(0f, 0f, -0.5016798f, 0.8650534f)));
        ColliderId box = world.AddCollider(ColliderDef.Box(new Vector3(8.114598E-12f, -8.893599E-16f, 0f), new Vector3(0.51719415f, 0.21350586f, 1f), new Quaternion(0f, 0f, 5.515431E-11f, 1f)));
        // The soak world's body: restitution 0.55, s_max 1, s_min 0.573, k_st 0.293, k_sq 9, rest speed 0.178, never rests,
        // friction 1e-25.
        CartoonStyle style = new CartoonStyle(0.5503471f, 1f, 0.5731707f, 0.2934625f, 9f, 0.17777778f).WithNeverRest(true).WithFriction(9.9E-26f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(HalfWidth, 0.3478261f, 0.09689124f)),
            Position = new Vector3(-0.9829979f, -0.106323496f, 0f),
            Velocity = new Vector3(-9.283279f, 0.16106226f, 0f),
            Orientation = new Quaternion(0f, 0f, -0.109759256f, 0.9939582f),
            Style = style,
        });

        int most = 0, lagged = 0;
        for (int k = 0; k < Steps.Length + 10; k++)
        {
            if (k == 8)
            {
                world.AddCollider(ColliderDef.Box(new Vector3(0f, 5.3950484E-20f, 0f), new Vector3(0.1f, 0.1f, 1f), Quaternion.Identity));
            }

            world.Step(k < Steps.Length ? Steps[k] : 1f / 60f);
            int events = 0;
            foreach (CartoonEvent e in world.Events)
            {
                events += e.Body == body ? 1 : 0;
            }

            // The box reaches the pinch in the long step (k = 6, t = 0.87 s); count from the step after it.
            if (k > 6)
            {
                most = Math.Max(most, events);
                lagged += world.IsLagging(body) ? 1 : 0;
            }
        }

        Vector3 c = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"at most {most} events a step, lagging after {lagged} steps; {world.GetMode(body)} at {c} at t = {world.Time}, clock {world.BodyClock(body)}, gap to the box {world.SignedDistance(body, box, out _)}");
        // Before: hung in the pinch at (-0.690, 0.076) to the end, 86-98 events every 1/60 s step (604 in the 0.118 s one),
        // lagging after 14 of the 27 steps, the last included.
        Assert.That(lagged, Is.EqualTo(0), "steps after the pinch that ended with the box behind world time");
        Assert.That(most, Is.LessThanOrEqualTo(12), "events in one step");
        Assert.That(c.Y, Is.LessThan(Corner.Y - 0.1f), "fallen below the corner it was pinched under");
    }

    /// <summary>The generated planar hulls: a diamond of half width <paramref name="a"/> and half height <paramref name="b"/>, its apexes at z = ±1.</summary>
    private static Vector3[] Diamond(float a, float b) =>
        [new(a, 0f, 0f), new(-a, 0f, 0f), new(0f, b, 0f), new(0f, -b, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(a / 2f, b / 2f, 0.5f)];
}
