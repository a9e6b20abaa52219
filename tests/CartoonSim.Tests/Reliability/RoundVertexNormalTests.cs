using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>fh2IgKL6RAk2</c>: a sphere (r 0.078 m) bouncing off a box met a diamond hull's vertex 5 ms
/// later. Its contact normal is the direction from the vertex to its centre, but GJK measured it (a centimetre apart,
/// to its tightest stop) only to the square root of its stop: at 30 Hz (-0.82405, 0.56652), at 144 Hz (-0.82400,
/// 0.56658), 8e-5 rad apart, which the poses at impact (4e-8 m apart) do not explain; the bounce sent the sphere off
/// 1.5 mm/s apart, 1.2 mm at t = 0.833 s. The normal of a round body on a collider's vertex is now the peak of the
/// separation, found from the support points. (Before: 8.6e-5 rad off the vertex's direction at 30, 60 and 240 Hz,
/// 7.0e-5 at 144 Hz, here; 3.5e-4 and 4.5e-4 rad in a volume world.)
/// </summary>
public class RoundVertexNormalTests
{
    // The soak world's diamond hull (planar: its points along z are 1 m out) at the origin, turned 155.3 degrees.
    private static readonly Vector3[] Diamond =
    [
        new(0.2663373f, 0f, 0f), new(-0.2663373f, 0f, 0f), new(0f, 0.1019718f, 0f), new(0f, -0.1019718f, 0f),
        new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.13316865f, 0.0509859f, 0.5f),
    ];

    private static readonly Quaternion Turn = new(0f, 0f, 0.97682136f, 0.21405604f);

    private const float Radius = 0.077922076f;

    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    // Thrown so that, in free flight, its centre would be one radius from the vertex along (-0.824, 0.567) at 11.7 ms,
    // moving at (8, 3.5) m/s: 4.6 m/s into the vertex. In a volume world, along (-0.824, 0.567, 0.15) (within the
    // vertex's cone of normals: its neighbours along z are 1 m out), moving at (8, 3.5, -1) m/s.
    private const double Arrival = 0.0117;

    private static Vector3 Vertex => Vector3.Transform(Diamond[0], Turn);

    private static Vector3 Start(bool planar, out Vector3 velocity)
    {
        Vector3 n = Vector3.Normalize(new Vector3(-0.824f, 0.567f, planar ? 0f : 0.15f));
        Vector3 arrival = Vertex + Radius * n;
        velocity = new Vector3(8f, 3.5f, planar ? 0f : -1f) - Gravity * (float)Arrival;
        return arrival - velocity * (float)Arrival - 0.5f * Gravity * (float)(Arrival * Arrival);
    }

    private static CartoonEvent FirstImpact(int rate, bool planar, out Vector3 start, out Vector3 velocity)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity, Deformation = planar ? DeformationMode.Planar : DeformationMode.Volume });
        world.AddCollider(ColliderDef.ConvexHull(Diamond, Vector3.Zero, Turn));
        start = Start(planar, out velocity);
        world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(Radius),
            Position = start,
            Velocity = velocity,
            // The soak body's style: it never stretches (s_max 1), so its free flight is the ballistic path of its centre.
            Style = new CartoonStyle(0.49044335f, 1f, 0.9195176f, 0.07150447f, 14.711498f, 0.009867f),
        });

        for (int f = 0; f < rate; f++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    return e;
                }
            }
        }

        throw new AssertionException($"no impact at {rate} Hz");
    }

    [TestCase(30, true)]
    [TestCase(60, true)]
    [TestCase(144, true)]
    [TestCase(240, true)]
    [TestCase(30, false)]
    [TestCase(144, false)]
    public void SphereOnHullVertex_TakesTheNormalFromTheVertexToItsCentre_AtEveryStepLength(int rate, bool planar)
    {
        CartoonEvent impact = FirstImpact(rate, planar, out Vector3 start, out Vector3 velocity);
        // The centre at the impact's instant, on its ballistic path (in double), and the direction from the vertex to it.
        double t = impact.Time;
        double cx = start.X + velocity.X * t + 0.5 * Gravity.X * t * t - Vertex.X;
        double cy = start.Y + velocity.Y * t + 0.5 * Gravity.Y * t * t - Vertex.Y;
        double cz = start.Z + velocity.Z * t - Vertex.Z;
        double length = Math.Sqrt(cx * cx + cy * cy + cz * cz);
        // Met at the vertex, one radius plus the contact skin (1e-5 m) from it, near 11.7 ms.
        Assert.That(length - Radius, Is.InRange(0.0, 1.1e-5), "gap at impact");
        Assert.That(t, Is.EqualTo(Arrival).Within(1e-5), "impact time");
        Assert.That((impact.Point - Vertex).Length(), Is.LessThan(1e-6f), "contact point");
        // The normal to the float round-off of the centre's offset over the radius (1e-7 rad), far under GJK's 1e-4 rad.
        Vector3 n = impact.Normal;
        double sx = n.Y * cz - n.Z * cy, sy = n.Z * cx - n.X * cz, sz = n.X * cy - n.Y * cx;
        double angle = Math.Atan2(Math.Sqrt(sx * sx + sy * sy + sz * sz), n.X * cx + n.Y * cy + n.Z * cz);
        Assert.That(angle, Is.LessThan(1e-6), $"normal {n} vs ({cx / length}, {cy / length}, {cz / length})");
    }
}
