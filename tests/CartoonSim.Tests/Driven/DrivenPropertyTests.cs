using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Driven;

/// <summary>
/// The driven-body invariants (docs/model.md, "Driven bodies") over random host motions (CsCheck): spheres and boxes of
/// random sizes, random styles, step lengths from 1/30 to 1/240 s, drops with sideways speed and spin between a floor
/// and two walls, hosts that rest up to 1 cm inside the surfaces, impacts and touching contacts reported as a host
/// engine would. After every step: everything finite, unit frame and shape rotation, stretch in [s_min, s_max], the drawn
/// shape no deeper than 1e-3 m below any plane active in the step, and an offset that only shrinks once nothing holds it.
/// </summary>
public class DrivenPropertyTests
{
    internal sealed record HostSpec(
        bool Box, Vector3 Size, CartoonStyle Style, float Dt, float Height, Vector3 Velocity, Vector3 Spin,
        float Restitution, float Penetration, float Walls, bool Follow, int Steps)
    {
        public ShapeDef Shape => Box ? ShapeDef.Box(Size) : ShapeDef.Sphere(Size.X);
    }

    private static readonly Gen<CartoonStyle> StyleGen = Gen.Frequency(
        (2, Gen.OneOf(CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid)),
        (3, from smax in Gen.Float[1f, 3f]
            from smin in Gen.Float[0.05f, 1f]
            from kstr in Gen.Float[0f, 1f]
            from ksq in Gen.Float[0.2f, 10f]
            select new CartoonStyle(0.5f, smax, smin, kstr, ksq, 0.5f)));

    private static readonly Gen<HostSpec> Spec =
        from box in Gen.Bool
        from sx in Gen.Float[0.05f, 0.8f]
        from sy in Gen.Float[0.05f, 0.8f]
        from sz in Gen.Float[0.05f, 0.8f]
        from style in StyleGen
        from dt in Gen.OneOf(1f / 30f, 1f / 60f, 1f / 144f, 1f / 240f)
        from height in Gen.Float[0.5f, 12f]
        from vx in Gen.Float[-6f, 6f]
        from vy in Gen.Float[-8f, 8f]
        from vz in Gen.Float[-2f, 2f]
        from wx in Gen.Float[-8f, 8f]
        from wy in Gen.Float[-8f, 8f]
        from wz in Gen.Float[-8f, 8f]
        from restitution in Gen.Float[0f, 0.9f]
        from penetration in Gen.Float[0f, 0.01f]
        from walls in Gen.Float[2f, 6f]
        from follow in Gen.Bool
        from seconds in Gen.Float[1f, 5f]
        select new HostSpec(box, new Vector3(sx, sy, sz), style, dt, height, new Vector3(vx, vy, vz), new Vector3(wx, wy, wz),
            restitution, penetration, walls, follow, (int)(seconds / dt));

    [Test]
    [CancelAfter(240_000)]
    public void RandomHostMotions_KeepEveryDrivenInvariant_AfterEveryStep()
    {
        int checkedPlanes = 0, impacts = 0;
        var gate = new object();
        Spec.Sample(spec =>
        {
            var (planes, hits) = Run(spec);
            lock (gate)
            {
                checkedPlanes += planes;
                impacts += hits;
            }
        }, iter: 300, print: spec => spec.ToString());
        TestContext.Out.WriteLine($"{checkedPlanes} plane checks, {impacts} impacts");
        Assert.That(impacts, Is.GreaterThan(200), "the motions exercise the collision phases");
        Assert.That(checkedPlanes, Is.GreaterThan(10_000), "the motions exercise contact");
    }

    /// <summary>Runs one host motion; throws on the first broken invariant. Returns the plane checks and impacts made.</summary>
    private static (int Planes, int Impacts) Run(HostSpec spec)
    {
        var gravity = new Vector3(0f, -9.81f, 0f);
        var world = new CartoonWorld(new WorldDef { Gravity = gravity });
        ShapeDef shape = spec.Shape;
        var host = new Vector3(0f, spec.Height, 0f);
        Vector3 velocity = spec.Velocity;
        Quaternion orientation = Quaternion.Identity;
        BodyId body = world.CreateDrivenBody(new DrivenBodyDef { Shape = shape, Style = spec.Style, Position = host, Velocity = velocity, FollowOrientation = spec.Follow });
        // The surfaces: the floor y = 0 and walls x = ±W (point, normal away from the surface).
        var surfaces = new (Vector3 Point, Vector3 Normal)[] { (Vector3.Zero, Vector3.UnitY), (new Vector3(-spec.Walls, 0f, 0f), Vector3.UnitX), (new Vector3(spec.Walls, 0f, 0f), -Vector3.UnitX) };
        var active = new List<(Vector3 Point, Vector3 Normal)>();
        (Vector3 Point, Vector3 Normal)? collisionPlane = null;
        Vector3 offset = Vector3.Zero;
        int planeChecks = 0, impacts = 0;
        float dt = spec.Dt;
        for (int step = 0; step < spec.Steps; step++)
        {
            // The host's own physics: ballistic, spinning, bouncing off each surface with restitution, resting inside it by
            // up to Penetration (as engines do), reporting impacts and, every step it touches, the contact.
            velocity += gravity * dt;
            host += velocity * dt;
            if (spec.Spin.Length() > 1e-3f)
            {
                orientation = Quaternion.Normalize(Quaternion.CreateFromAxisAngle(Vector3.Normalize(spec.Spin), spec.Spin.Length() * dt) * orientation);
            }

            active.Clear();
            foreach (var (point, normal) in surfaces)
            {
                float gap = RigidLowest(shape, spec.Follow ? orientation : world.GetPose(body).Orientation, host, normal) - Vector3.Dot(point, normal);
                if (gap > 1e-3f)
                {
                    continue;
                }

                float vn = Vector3.Dot(velocity, normal);
                Vector3 contact = host - Vector3.Dot(host - point, normal) * normal;
                if (vn < 0f)
                {
                    world.ReportImpact(body, contact, normal, velocity);
                    velocity -= (1f + spec.Restitution) * vn * normal;
                }

                host += (spec.Penetration * 0.5f - gap - spec.Penetration) * normal; // rests Penetration/2 deep
                world.ReportContact(body, contact, normal);
                active.Add((contact, normal));
            }

            world.Drive(body, host, velocity, orientation);
            BodyMode before = world.GetMode(body);
            world.Step(dt);
            BodyPose pose = world.GetPose(body);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impacts++;
                    collisionPlane = (e.Point, e.Normal);
                }
            }

            BodyMode mode = pose.Mode;
            string at = $"step {step} (t = {world.Time:F4}), mode {before} -> {mode}, pose c={pose.Center} q={pose.Orientation} s={pose.Stretch}";
            Require(Finite(pose.Center) && Finite(pose.Orientation) && Finite(pose.ShapeRotation) && float.IsFinite(pose.Stretch), "finite", at);
            Require(MathF.Abs(pose.Orientation.Length() - 1f) < 1e-3f && MathF.Abs(pose.ShapeRotation.Length() - 1f) < 1e-3f, "unit orientation", at);
            CartoonStyle style = spec.Style;
            Require(pose.Stretch >= style.MinSquash * (1f - 1e-4f) - 1e-5f && pose.Stretch <= MathF.Max(style.MaxStretch, 1f) * (1f + 1e-4f) + 1e-5f, $"stretch in [{style.MinSquash}, {style.MaxStretch}]", at);
            if (mode == BodyMode.Collision && collisionPlane is { } plane)
            {
                active.Add(plane);
            }

            foreach (var (point, normal) in active)
            {
                float depth = DrawnShape.Lowest(pose, shape, normal) - Vector3.Dot(point, normal);
                Require(depth >= -1e-3f, $"no deeper than 1e-3 m below the plane {point} n={normal} (depth {depth})", at);
                planeChecks++;
            }

            Vector3 newOffset = pose.Center - host;
            if (active.Count == 0 && before != BodyMode.Collision && mode != BodyMode.Collision)
            {
                float limit = offset.Length() * MathF.Exp(-dt / CartoonWorld.DrivenBlendTime) + 1e-5f;
                Require(newOffset.Length() <= limit, $"offset only shrinks once nothing holds it ({offset.Length()} -> {newOffset.Length()}, limit {limit})", at);
            }

            offset = newOffset;
        }

        return (planeChecks, impacts);
    }

    /// <summary>The host's rigid shape's lowest extent along <paramref name="n"/> at <paramref name="center"/> turned by <paramref name="q"/>.</summary>
    private static float RigidLowest(in ShapeDef shape, Quaternion q, Vector3 center, Vector3 n)
    {
        if (shape.Kind == ShapeKind.Sphere)
        {
            return Vector3.Dot(center, n) - shape.Radius;
        }

        Vector3 local = Vector3.Transform(n, Quaternion.Conjugate(q));
        Vector3 h = shape.HalfExtents;
        return Vector3.Dot(center, n) - (MathF.Abs(local.X) * h.X + MathF.Abs(local.Y) * h.Y + MathF.Abs(local.Z) * h.Z);
    }

    private static void Require(bool holds, string invariant, string at)
    {
        if (!holds)
        {
            throw new InvalidOperationException($"{invariant} broken at {at}");
        }
    }

    private static bool Finite(Vector3 v) => float.IsFinite(v.X) && float.IsFinite(v.Y) && float.IsFinite(v.Z);

    private static bool Finite(Quaternion q) => float.IsFinite(q.X) && float.IsFinite(q.Y) && float.IsFinite(q.Z) && float.IsFinite(q.W);
}
