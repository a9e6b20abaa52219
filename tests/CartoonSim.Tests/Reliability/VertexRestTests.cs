using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>a0ctMhNtXOW1</c> (found on the ridge branch; main no longer reaches the event, so it is built here by
/// hand): a planar diamond hull body (restitution 0.8, s 0.85-1.2) lands slowly with one face nearly level on the top
/// vertex of a thin diamond collider, the vertex 3.4 cm from the face's far end and 0.23 m beside the centre. The
/// collision is built as a rest, and a rest turns the axis onto the normal line about the contact point; but the push
/// along the normal puts the body's deepest point on the contact plane, and that plane is no face of the collider: past
/// the vertex nothing is under it. Turned 31 degrees, the body stood on its own short tip on the plane 0.27 m from the
/// vertex, its touching point lifted off the collider (13.7 cm clear by the end), its centre 2.24 cm above its height at
/// impact where the impact speed reached 1.46 cm; the rest was not kept, and it fell from still 0.077 J/kg above its
/// energy. A rest on an edge or a corner turns only as far as keeps it on the collider and within its impact's reach.
/// </summary>
public class VertexRestTests
{
    private const float G = 9.81f;

    /// <summary>Energy per unit mass (J/kg): the centre's height times g plus v^2 / 2.</summary>
    private static double Energy(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return G * (double)m.Center.Y + 0.5 * m.Velocity.LengthSquared();
    }

    // The soak world's collider: a diamond 0.21 m wide and 1.03 m tall (apexes off the plane), turned -47.9 degrees about
    // z, its top vertex at (0.3812, 0.3445).
    private static readonly Quaternion Turned = new(0f, 0f, -0.4058876f, 0.913923f);

    private static readonly Vector3 Vertex = Vector3.Transform(new Vector3(0f, 0.51384795f, 0f), Turned);

    [Test]
    public void HullBody_RestsOnTheVertexWithoutGainingEnergy_WhenItsFaceLandsNearlyLevelOnIt() => LandOnCorner(ColliderDef.ConvexHull(new[]
    {
        new Vector3(0.104980476f, 0f, 0f), new Vector3(-0.104980476f, 0f, 0f), new Vector3(0f, 0.51384795f, 0f), new Vector3(0f, -0.51384795f, 0f),
        new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.052490238f, 0.25692397f, 0.5f),
    }, Vector3.Zero, Turned));

    // The same landing on a box's corner: a 0.2 m box turned 45 degrees, its top corner where the diamond's vertex was (the
    // body's face meets it first, the box's faces falling away at 45 degrees on either side). Before: 4.97480 J/kg, as on
    // the diamond.
    [Test]
    public void HullBody_RestsOnTheBoxCornerWithoutGainingEnergy_WhenItsFaceLandsNearlyLevelOnIt() => LandOnCorner(ColliderDef.Box(
        Vertex - new Vector3(0f, 0.1f * MathF.Sqrt(2f), 0f), new Vector3(0.1f, 0.1f, 1f), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 4f)));

    /// <summary>Throws the soak world's diamond body onto the top corner (at <see cref="Vertex"/>) of <paramref name="collider"/>; it must rest there, touching it, no higher in energy than it met it with.</summary>
    private static void LandOnCorner(ColliderDef collider)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        ColliderId hull = world.AddCollider(collider);
        Vector3 vertex = Vertex;
        // The soak world's body: a diamond 0.33 m along its axis (local x) and 0.56 m across, thrown from (0.577, 0.478)
        // at (0.485, 0.436) m/s, where it left the same vertex 68 ms before. Its steep path leans the axis to 30 degrees
        // off upright by the impact, the face from its short tip to its long tip 0.86 degrees off level.
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(new[]
            {
                new Vector3(0f, 0.28f, 0f), new Vector3(0f, 0f, 0.05263158f), new Vector3(0.16666667f, 0f, 0f), new Vector3(0f, -0.28f, 0f),
                new Vector3(0f, 0f, -0.05263158f), new Vector3(-0.16666667f, 0f, 0f), new Vector3(-0.014677848f, -0.13664669f, -0.023448631f),
            }),
            Position = new Vector3(0.57742f, 0.47763f, 0f),
            Velocity = new Vector3(0.4854146f, 0.4359f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.7316f),
            Style = new CartoonStyle(0.8f, 1.2f, 0.85f, 0.05f, 3f, 0.3f),
        });

        double before = Energy(world, body);
        CartoonEvent? impact = null;
        double highest = double.NegativeInfinity;
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && impact is null)
                {
                    impact = e;
                }
            }

            if (impact is not null && world.GetMode(body) != BodyMode.Collision)
            {
                highest = Math.Max(highest, Energy(world, body));
            }
        }

        // The event the soak world met: the vertex, a normal 0.86 degrees from up, 0.22 m/s in, i.e. a reach of 2.5 mm
        // along the normal and |v|^2 / 2g = 1.46 cm in all (the collision is built as a rest: under the 0.3 m/s rest speed).
        Assert.That(impact, Is.Not.Null, "the body meets the vertex");
        CartoonEvent hit = impact!.Value;
        Assert.That(hit.Collider, Is.EqualTo(hull));
        Assert.That(Vector3.Distance(hit.Point, vertex), Is.LessThan(1e-4f), "on the collider's vertex");
        Assert.That(MathF.Acos(hit.Normal.Y) * 180f / MathF.PI, Is.EqualTo(0.865f).Within(0.01f), "the normal's angle from up (degrees)");
        Assert.That(hit.Speed, Is.EqualTo(0.2201f).Within(1e-3f), "normal speed in (m/s)");
        TestContext.Out.WriteLine($"energy {before:F5} J/kg before the impact, highest after it {highest:F5} J/kg ({world.GetMode(body)})");
        // Before: 4.97475 J/kg after the fall from still, 0.0767 J/kg (7.8 mm) above the 4.89810 before the impact.
        Assert.That(highest, Is.LessThanOrEqualTo(before + 1e-4), "energy after the rest");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "rests on the vertex");
        Assert.That(world.SignedDistance(body, hull, out _), Is.LessThanOrEqualTo(1e-4f), "touching the collider it rests on");
    }
}
