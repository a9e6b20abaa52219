using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A take-off onto a steep path near its apex (docs/model.md, "the turn at a change of mode"): the path would stand the
/// body up onto the full window's lean at its first instant, and the take-off lift would hold that pose out of the plane
/// it left; the upright turn is kept out of that plane.
/// </summary>
public class SteepTakeOffTests
{
    [Test]
    public void BoxLeavingASlopeTopAlongIt_KeepsItsTakeOffEnergy_WhenItLeavesPastTheTopsEnd()
    {
        // Soak world fsT41Il1uRc2 cut down to its one body (the others pass through it): a closed 4 m box of box walls
        // with a box (0.27 x 0.66 m) turned -21.8 degrees about z in the middle. A rigid box body (0.8 x 0.62 m,
        // restitution 0, no stretch) lands on the turned box's top and its collision ends at 0.611 s with the body lying
        // along the contact plane (n = (0.3206, 0.9472)), its centre 0.51 m along it from the top's middle (the top is
        // 0.133 m to its end), leaving up the slope at 0.86 m/s: across gravity 0.814 m/s (under the steep speed,
        // 9.81 / 2 pi = 1.561 m/s), along it 0.277 m/s, within a quarter of the window W = sqrt(0.814 x 9.81 / 2 pi) =
        // 1.128 m/s (0.282 m/s), and its axis, along its velocity, shows a window of 0.277 m/s, under that quarter: no
        // usable window, so its path turned the axis onto the full window's lean (atan(0.814 x 0.277 / 1.128^2) = 10
        // degrees from upright) at its first instant, 61 degrees at once. Clear of the box (past the top's end) but
        // reaching 0.190 m into the top's plane (its half diagonal 0.505 m, the centre 0.3097 m above the plane), it was
        // held out of the plane by the take-off lift, which ended 0.108 ms later at the centre's apex along the normal
        // (it left at the bounce floor, 1 mm/s): the box no longer under it, it flew on from the lifted centre, 0.19 m
        // off its path along the normal: 0.190 x 0.9472 x 9.81 = 1.76 J/kg above its take-off energy. Before: +1.76 J/kg
        // at the end of the long step (t = 1.127 s); after: the upright turn is cut (the box is held along its velocity
        // and turns at the next 1/60 s grid time, clear of the plane's lift), and the energy stays at the take-off's.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(-2.10101f, 0f, 0f), new Vector3(0.1010101f, 2.2020202f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(2.10101f, 0f, 0f), new Vector3(0.1010101f, 2.2020202f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -2.10101f, 0f), new Vector3(2.2020202f, 0.1010101f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 2.10101f, 0f), new Vector3(2.2020202f, 0.1010101f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.13333334f, 0.3318052f, 1f), new Quaternion(0f, 0f, -0.18929109f, 0.981921f)));
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.4f, 0.30927834f, 0.0952381f)),
            Position = new Vector3(0.03979592f, 0.80033016f, 0f),
            Velocity = new Vector3(-1.0869565f, 0f, 0f),
            Style = new CartoonStyle(7.992001E-31f, 1f, 0.7979798f, 0f, 5.662743f, 3.5409998E-06f).WithFriction(0f),
        });

        // The soak world's steps: 35 of 1/240 s (it lands at 0.054 s), then one of 0.98136 s.
        for (int k = 0; k < 35; k++)
        {
            world.Step(1f / 240f);
        }

        world.Step(0.98136353f);
        double takeOffEnergy = double.NaN, takeOffTime = double.NaN;
        foreach (CartoonEvent e in world.Events)
        {
            if (e.Body == box && e.Kind == CartoonEventKind.TakeOff)
            {
                takeOffEnergy = 0.5 * e.Speed * e.Speed + 9.81 * e.Point.Y;
                takeOffTime = e.Time;
            }
        }

        BodyPose pose = world.GetPose(box);
        BodyMotion motion = world.GetMotion(box);
        double energy = 0.5 * motion.Velocity.LengthSquared() + 9.81 * pose.Center.Y;
        TestContext.Out.WriteLine($"take-off at {takeOffTime:F6} s, energy {takeOffEnergy:F5} J/kg; at {world.Time:F6} s ({pose.Mode}, lifted {world.IsLifted(box)}) {energy:F5} J/kg");
        Assert.That(takeOffTime, Is.EqualTo(0.61088).Within(1e-4), "the collision on the turned box's top ends in a take-off");
        Assert.That(pose.Mode, Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(world.IsLifted(box), Is.False);
        // Ballistic from the take-off: its energy stays that of the take-off (float round-off on the centre's height).
        Assert.That(energy, Is.EqualTo(takeOffEnergy).Within(1e-3), "energy gained after the take-off");
    }
}
