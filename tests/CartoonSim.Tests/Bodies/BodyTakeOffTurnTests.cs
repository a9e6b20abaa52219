using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// The take-off turn off a body: a body leaving another body's surface turns its axis onto its velocity, and off a
/// body carried by a moving platform that velocity is mostly the carry. The turn is kept out of the body it leaves
/// (docs/model.md, "Decision (the take-off turn)"); turned whole, the pair's search met the swing at once and its push
/// apart threw the body up.
/// </summary>
[TestFixture]
public sealed class BodyTakeOffTurnTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    /// <summary>
    /// A ball (r = 0.15 m) set 1 mm above a platform already moving at 1 m/s, a box (0.2 m tall, 0.4 m wide, upright)
    /// dropped 5 cm onto it. The box lands while the platform is still picking the ball up (0.91 m/s closing), bounces
    /// off it (restitution 0.5, so 0.5 times the closing speed along the normal, which is vertical under a flat face;
    /// friction stops its motion along the ball), and leaves from the ball's collision at t = 0.431 s, when the ball rests
    /// on the platform at (1, 0) m/s. Its velocity is then (1, 0.5 v_in) m/s, and by the end of that step gravity has
    /// taken 9.81 (t_end - t_takeoff) from its rise. Before, its axis turned 65 degrees onto that velocity at once, its
    /// lower corner swung into the ball, and the pair contact that followed read the swing as a closing and pushed the
    /// box off along the tilted normal: (1.194, 1.097) m/s at the step's end, where (1, 0.436) is due.
    /// </summary>
    [Test]
    public void Box_LeavesACarriedBallAtItsBounceSpeed_WhenItsTakeOffTurnWouldSwingItIntoTheBall()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.15f), Position = new Vector3(0f, 0.151f, 0f), Style = CartoonStyle.Figure1 });
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.1f, 0.2f, 0.2f)), Position = new Vector3(0f, 0.451f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        float closing = float.NaN;
        double takeOff = double.NaN;
        int k = 1;
        for (; k <= 120 && double.IsNaN(takeOff); k++)
        {
            w.MoveKinematic(platform, new Vector3(k * Dt, -0.25f, 0f));
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == box && e.OtherBody == ball && e.Kind == CartoonEventKind.Impact && float.IsNaN(closing))
                {
                    closing = e.Speed;
                }
                else if (e.Body == box && e.OtherBody == ball && e.Kind == CartoonEventKind.TakeOff && double.IsNaN(takeOff))
                {
                    takeOff = e.Time;
                }
            }
        }

        Assert.That(closing, Is.EqualTo(0.9144f).Within(1e-3f), "the landing on the ball");
        Assert.That(takeOff, Is.EqualTo(0.4312).Within(1e-3), "the take-off from the ball");
        Assert.That(w.GetMode(ball), Is.EqualTo(BodyMode.Rest), "the ball, carried");
        double end = (k - 1) * Dt;
        Vector3 v = w.GetMotion(box).Velocity;
        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(v.X, Is.EqualTo(1f).Within(1e-3f), "along the platform: the ball's speed");
        Assert.That(v.Y, Is.EqualTo(0.5f * closing - 9.81f * (float)(end - takeOff)).Within(1e-3f), "up: the bounce, less gravity since");
    }
}
