using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>addFTQKUBsb2</c>: in a planar world a hull's sides are where the plane cuts it; a hull whose apexes lie
/// off the plane (a double pyramid) has edges there, between faces tilted out of the plane. The collision's level rule
/// (and the slide's face test) asked for a face whose own normal is the contact normal, found none, and treated the side
/// as an edge: a cylinder thrown up into the underside of such a hull slid 0.21 m up it with gravity off and flew off
/// 0.83 m of energy height above what it had. A side is now a face when a face's in-plane normal is the contact normal.
/// </summary>
public class PlanarHullSideTests
{
    // A diamond 0.75 m wide and 0.9 m tall in the plane z = 0.
    private const float A = 0.37583336f;
    private const float B = 0.45286041f;

    /// <summary>The diamond as a double pyramid (apexes at z = ±1: its in-plane sides are edges) or as a prism (faces).</summary>
    private static ColliderDef Diamond(bool pyramid)
    {
        Vector3[] points = pyramid
            ? new[] { new Vector3(A, 0f, 0f), new Vector3(-A, 0f, 0f), new Vector3(0f, B, 0f), new Vector3(0f, -B, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f) }
            : new[]
            {
                new Vector3(A, 0f, 1f), new Vector3(-A, 0f, 1f), new Vector3(0f, B, 1f), new Vector3(0f, -B, 1f),
                new Vector3(A, 0f, -1f), new Vector3(-A, 0f, -1f), new Vector3(0f, B, -1f), new Vector3(0f, -B, -1f),
            };
        return ColliderDef.ConvexHull(points, Vector3.Zero, Quaternion.Identity);
    }

    private static (double Before, double After, double TakeOffHeight) Bounce(bool pyramid)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(Diamond(pyramid));
        var style = new CartoonStyle(0f, 2.5128205f, 0.8068182f, 0.32526445f, 7f, 0.01724138f).WithNeverRest(true);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.06451613f, 0.11046411f),
            Position = new Vector3(0.13604653f, -0.38898543f, 0f),
            Velocity = new Vector3(0.73718417f, 0.84819037f, 0f),
            Style = style,
        });

        double Energy()
        {
            BodyPose pose = world.GetPose(body);
            return 0.5 * world.GetMotion(body).Velocity.LengthSquared() + 9.81 * pose.Center.Y;
        }

        double takeOff = double.NaN;
        for (int k = 0; k < 60 && double.IsNaN(takeOff); k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    takeOff = world.GetPose(body, e.Time).Center.Y;
                }
            }
        }

        Assert.That(takeOff, Is.Not.NaN, "the cylinder leaves the hull within a second");
        // 0.1 s after the take-off it is in free flight, below the hull.
        for (int k = 0; k < 6; k++)
        {
            world.Step(1f / 60f);
        }

        Assert.That(world.GetPose(body).Mode, Is.EqualTo(BodyMode.FreeSpace));
        // Before: |v|² / 2 + g y at creation = (0.73718² + 0.84819²) / 2 - 9.81 · 0.388985 = 0.631437 - 3.815943.
        return (-3.184506, Energy(), takeOff);
    }

    [Test]
    public void CylinderUnderAHull_KeepsItsEnergy_WhenTheHullsSidesAreEdgesInThePlane()
    {
        (double before, double after, _) = Bounce(pyramid: true);

        // Restitution 0: the bounce may only lose energy (a little float slack on 3 J/kg).
        Assert.That(after, Is.LessThanOrEqualTo(before + 1e-3), "energy per unit mass after the bounce");
    }

    [Test]
    public void CylinderUnderAHull_BouncesAsUnderAPrism_WhenTheHullsSidesAreEdgesInThePlane()
    {
        // The plane cuts both hulls in the same diamond: the planar body cannot tell them apart.
        (_, double pyramid, double pyramidHeight) = Bounce(pyramid: true);
        (_, double prism, double prismHeight) = Bounce(pyramid: false);

        Assert.That(pyramidHeight, Is.EqualTo(prismHeight).Within(1e-4), "centre height at take-off");
        Assert.That(pyramid, Is.EqualTo(prism).Within(1e-3), "energy after the bounce");
    }

    // Soak world 6wqJFTfa2u51: a double pyramid 2 cm wide and 1.2 m tall (in-plane vertices (±a, 0), (0, ±b) with
    // a = 0.01, b = 0.6, apexes at z = ±1). Its faces beside an in-plane side tilt out of the plane by
    // asin(ab / sqrt(b² + a² + a²b²)) = asin(0.0099986) = 0.573°, within the 0.81° at which a contact snaps onto a face's
    // exact normal. A box face parallel to the side, 1e-4 m from it, was measured along the tilted face normal, where the
    // box's 0.05 m half depth counts: 1e-4 - 0.05 · 0.0099986 = -4.0e-4 m, a penetration of a body that is clear.
    [Test]
    public void BoxBesideADoublePyramidsSide_IsMeasuredAtItsGap_WhenTheSidesFacesTiltBelowTheSnapAngle()
    {
        const float a = 0.01f, b = 0.6f, gap = 1e-4f;
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar });
        ColliderId hull = world.AddCollider(ColliderDef.ConvexHull(
            new[] { new Vector3(a, 0f, 0f), new Vector3(-a, 0f, 0f), new Vector3(0f, b, 0f), new Vector3(0f, -b, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f) },
            Vector3.Zero,
            Quaternion.Identity));
        // The lower right side runs from (a, 0) to (0, -b): outward normal (b, -a) / |(b, -a)|, midpoint (a / 2, -b / 2).
        Vector3 n = Vector3.Normalize(new Vector3(b, -a, 0f));
        Vector3 center = new Vector3(a / 2f, -b / 2f, 0f) + (gap + 0.3f) * n;
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.3f, 0.05f, 0.05f)),
            Position = center,
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.Atan2(n.Y, n.X)),
            Style = CartoonStyle.Figure1,
        });

        float d = world.SignedDistance(box, hull, out Vector3 normal);

        Assert.That(d, Is.EqualTo(gap).Within(2e-6), "the box's distance from the hull (its gap)");
        Assert.That(Vector3.Dot(normal, n), Is.GreaterThan(0.99999f), "the normal: the side's in-plane normal");
    }
}
