using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (soak world <c>2oj7jDO2dx-1</c>): a collision lengthened for its turn about the contact point (the turn is
/// never faster than the body moves) slowed the turn but not the squash, so a body hitting at a glancing angle reached its
/// maximum squash with its axis still near the surface. Squashed across the normal, a body widens along it: a 0.125 x
/// 0.38 m box with s_min 0.1 stood ten times taller, and its centre rose 2.9 m, through the ceiling. The squash and the
/// stretch are now played over the collision's whole length, so the axis lies on the normal at maximum squash.
/// </summary>
public class TurningSquashTests
{
    [Test]
    public void GlancingBox_LiesOnTheNormal_AtMaximumSquash()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        // The seed's style: no restitution, rigid in flight (s_max 1), squashing to 0.1 at rate 2, resting below 2 m/s.
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.125f, 0.38f, 0.25f)),
            Position = new Vector3(0f, 1f, 0f),
            Velocity = new Vector3(5.7f, -1.6f, 0f),
            Style = new CartoonStyle(0f, 1f, 0.1f, 0f, 2f, 2f),
        });

        double maxSquashTime = FirstEvent.StepUntil(world, box, CartoonEventKind.MaxSquash, 1f / 240f, 480);

        Assert.That(maxSquashTime, Is.Not.NaN, "the box reaches its maximum squash within 2 s");
        BodyPose mid = world.GetPose(box, maxSquashTime);
        Vector3 axis = Alignment.PrincipalAxis(mid.Orientation);
        TestContext.Out.WriteLine($"at max squash s = {mid.Stretch}, axis {axis}, centre {mid.Center}");
        // The turn puts the principal axis on the normal line when the squash is deepest (float rounding of the turn).
        Assert.That(MathF.Abs(axis.Y), Is.EqualTo(1f).Within(1e-4f));
        // Squashed along the normal, the box stands on its narrow end: its centre lies its squashed half-length above the
        // floor (before the fix, axis 60 degrees off the normal at s = 0.1, about 3.3 m up).
        Assert.That(mid.Center.Y, Is.EqualTo(0.125f * mid.Stretch).Within(1e-4f));
    }
}
