using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using CartoonSim.Shapes;
using CsCheck;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// CsCheck generators of random worlds over every shape kind, every preset and random styles over their valid ranges,
/// volume and planar mode, half-spaces, boxes and hulls (closed rooms of half-spaces or thin box walls down to 1 cm,
/// wedges at random angles), kinematic colliders that move and turn, hitches up to 10 s, coordinates up to 1e5 m, and
/// API calls between steps. Kinematic colliders keep a clearance from the walls larger than any body, so no body is
/// ever crushed between a moving collider and a wall (which no choice could resolve).
/// </summary>
public static class WorldGen
{
    private static readonly float[] BaseSteps = [1f / 30f, 1f / 60f, 1f / 144f, 1f / 240f];

    /// <summary>Largest body reach the generator makes (m): half-size up to 0.4 times a stretch up to 3.</summary>
    public const float MaxBodyReach = 0.4f * 1.8f * 3f;

    public static readonly Gen<Vector3> UnitVector =
        from x in Gen.Float[-1f, 1f]
        from y in Gen.Float[-1f, 1f]
        from z in Gen.Float[-1f, 1f]
        select Normalized(new Vector3(x, y, z));

    public static readonly Gen<Quaternion> Rotation =
        from axis in UnitVector
        from angle in Gen.Float[-MathF.PI, MathF.PI]
        select Quaternion.CreateFromAxisAngle(axis, angle);

    public static readonly Gen<CartoonStyle> Style = Gen.Frequency(
        (3, Gen.OneOf(CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid)),
        (4, from r in Gen.Float[0f, 1f]
            from smax in Gen.Float[1f, 3f]
            from smin in Gen.Float[0.05f, 1f]
            from kstr in Gen.Float[0f, 1f]
            from ksq in Gen.Float[0.05f, 20f]
            from rest in Gen.Float[0f, 2f]
            from friction in Gen.Float[0f, 2f]
            from never in Gen.Int[0, 9]
            select new CartoonStyle(r, smax, smin, kstr, ksq, rest).WithFriction(friction).WithNeverRest(never == 0)));

    /// <summary>A sphere, box or 8-sided cylinder with every dimension in [<paramref name="min"/>, <paramref name="max"/>] (the body–body properties' shapes).</summary>
    public static Gen<ShapeDef> BodyShape(float min, float max) =>
        from kind in Gen.Int[0, 2]
        from a in Gen.Float[min, max]
        from b in Gen.Float[min, max]
        from c in Gen.Float[min, max]
        select kind switch
        {
            0 => ShapeDef.Sphere(a),
            1 => ShapeDef.Box(new Vector3(a, b, c)),
            _ => ShapeDef.Cylinder(a, b, 8),
        };

    /// <summary>The undeformed distance from the centre to the furthest point of a <see cref="BodyShape"/> shape.</summary>
    public static float Reach(ShapeDef s) => s.Kind switch
    {
        ShapeKind.Sphere => s.Radius,
        ShapeKind.Box => s.HalfExtents.Length(),
        _ => MathF.Sqrt(s.Radius * s.Radius + s.HalfLength * s.HalfLength),
    };

    private static Gen<ShapeDef> Shape(bool small) =>
        from kind in Gen.Int[0, 4]
        from a in small ? Gen.Float[0.005f, 0.05f] : Gen.Float[0.02f, 0.4f]
        from b in small ? Gen.Float[0.005f, 0.05f] : Gen.Float[0.02f, 0.4f]
        from c in small ? Gen.Float[0.005f, 0.05f] : Gen.Float[0.02f, 0.4f]
        from sides in Gen.Int[3, 12]
        select kind switch
        {
            0 => ShapeDef.Sphere(a),
            1 => ShapeDef.Box(new Vector3(a, b, c)),
            2 => ShapeDef.Cylinder(a, b),
            3 => ShapeDef.Cylinder(a, b, sides),
            _ => ShapeDef.ConvexHull(HullPoints(a, b, c, sides)),
        };

    private static Vector3[] HullPoints(float a, float b, float c, int seed)
    {
        // A squashed octahedron-like cloud with a few extra points: always a valid 3D hull.
        var points = new List<Vector3>
        {
            new(a, 0f, 0f), new(-a, 0f, 0f), new(0f, b, 0f), new(0f, -b, 0f), new(0f, 0f, c), new(0f, 0f, -c),
        };
        var rng = new Random(seed);
        for (int k = 0; k < 4; k++)
        {
            points.Add(new Vector3((rng.NextSingle() - 0.5f) * a, (rng.NextSingle() - 0.5f) * b, (rng.NextSingle() - 0.5f) * c));
        }

        return points.ToArray();
    }

    /// <summary>A whole random world; <paramref name="maxSteps"/> bounds its length.</summary>
    public static Gen<WorldSpec> World(int maxSteps = 240) =>
        from planar in Gen.Int[0, 4]
        from gravityKind in Gen.Int[0, 9]
        from gravityDir in UnitVector
        from gravityMagnitude in Gen.Float[1f, 20f]
        from offsetKind in Gen.Int[0, 9]
        from offsetDir in UnitVector
        from offsetScale in Gen.Float[0.5f, 1f]
        from container in Gen.Int[0, 3]
        from half in Gen.Float[1.5f, 6f]
        from thickness in Gen.Float[0.01f, 0.4f]
        from wedges in WedgeGen.Array[0, 3]
        from obstacles in ObstacleGen.Array[0, 3]
        from kinematics in KinematicGen.Array[0, 2]
        from bodies in BodyGen.Array[1, 6]
        from stepCount in Gen.Int[20, maxSteps]
        from baseStep in Gen.Int[0, 3]
        from hitches in HitchGen.Array[0, 2]
        from actions in ActionGen.Array[0, 5]
        select Assemble(planar == 0, gravityKind, gravityDir, gravityMagnitude, offsetKind, offsetDir, offsetScale, container, half, thickness,
            wedges, obstacles, kinematics, bodies, stepCount, BaseSteps[baseStep], hitches, actions);

    /// <summary>A world for the step-length comparison: no hitches, no calls, no moving colliders.</summary>
    public static Gen<WorldSpec> Steady(int steps = 120) =>
        World(steps).Select(w => w with
        {
            Actions = [],
            Steps = Enumerable.Repeat(1f / 60f, steps).ToArray(),
            Colliders = w.Colliders.Where(c => !c.Kinematic).ToArray(),
        });

    // Unit-interval parameters; Assemble turns them into geometry that fits the chosen container.
    private static readonly Gen<(Vector3 At, Vector3 Tilt, float Size)> WedgeGen =
        from x in Gen.Float[-0.7f, 0.7f]
        from z in Gen.Float[-0.7f, 0.7f]
        from tilt in UnitVector
        from size in Gen.Float[0.3f, 1f]
        select (new Vector3(x, 0f, z), tilt, size);

    private static readonly Gen<(Vector3 At, Quaternion Rotation, Vector3 Extents, bool Hull)> ObstacleGen =
        from x in Gen.Float[-0.6f, 0.6f]
        from y in Gen.Float[-0.6f, 0.6f]
        from z in Gen.Float[-0.6f, 0.6f]
        from rotation in Rotation
        from ex in Gen.Float[0.005f, 0.6f]
        from ey in Gen.Float[0.05f, 0.6f]
        from ez in Gen.Float[0.05f, 0.6f]
        from hull in Gen.Bool
        select (new Vector3(x, y, z), rotation, new Vector3(ex, ey, ez), hull);

    private static readonly Gen<(Vector3 At, Vector3 Linear, Vector3 Angular, Vector3 Extents)> KinematicGen =
        from x in Gen.Float[-0.3f, 0.3f]
        from y in Gen.Float[-0.3f, 0.3f]
        from z in Gen.Float[-0.3f, 0.3f]
        from linear in UnitVector
        from speed in Gen.Float[0f, 4f]
        from angular in UnitVector
        from spin in Gen.Float[0f, 3f]
        from ex in Gen.Float[0.05f, 0.4f]
        from ey in Gen.Float[0.05f, 0.4f]
        from ez in Gen.Float[0.05f, 0.4f]
        select (new Vector3(x, y, z), linear * speed, angular * spin, new Vector3(ex, ey, ez));

    private static readonly Gen<BodySpec> BodyGen =
        from small in Gen.Int[0, 5]
        from shape in Shape(small == 0)
        from x in Gen.Float[-0.8f, 0.8f]
        from y in Gen.Float[-0.8f, 0.8f]
        from z in Gen.Float[-0.8f, 0.8f]
        from direction in UnitVector
        from speed in Gen.Float[0f, 20f]
        from fast in Gen.Int[0, 9]
        from orientation in Rotation
        from style in Style
        // Positions are unit-box fractions, rescaled into the container by Assemble; fast bodies are small.
        select new BodySpec(shape, new Vector3(x, y, z), direction * (small == 0 && fast == 0 ? speed * 50f : speed), orientation, style);

    private static readonly Gen<(int At, float Dt)> HitchGen =
        from at in Gen.Int[0, 1000]
        from dt in Gen.Frequency((3, Gen.Float[0.05f, 1f]), (1, Gen.Float[1f, 10f]))
        select (at, dt);

    private static readonly Gen<(int At, int Kind, int Target, Vector3 Vector, CartoonStyle Style, BodySpec Body)> ActionGen =
        from at in Gen.Int[0, 1000]
        from kind in Gen.Int[0, 8]
        from target in Gen.Int[0, 7]
        from direction in UnitVector
        from size in Gen.Float[0f, 10f]
        from style in Style
        from body in BodyGen
        select (at, kind, target, direction * size, style, body);

    private static WorldSpec Assemble(
        bool planar, int gravityKind, Vector3 gravityDir, float gravityMagnitude, int offsetKind, Vector3 offsetDir, float offsetScale,
        int container, float half, float thickness,
        (Vector3 At, Vector3 Tilt, float Size)[] wedges,
        (Vector3 At, Quaternion Rotation, Vector3 Extents, bool Hull)[] obstacles,
        (Vector3 At, Vector3 Linear, Vector3 Angular, Vector3 Extents)[] kinematics,
        BodySpec[] bodies, int stepCount, float baseStep, (int At, float Dt)[] hitches,
        (int At, int Kind, int Target, Vector3 Vector, CartoonStyle Style, BodySpec Body)[] actions)
    {
        Vector3 Flat(Vector3 v) => planar ? new Vector3(v.X, v.Y, 0f) : v;
        Quaternion FlatRotation(Quaternion q) => planar ? Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 2f * MathF.Atan2(q.Z, q.W)) : q;

        Vector3 gravity = gravityKind switch
        {
            < 6 => new Vector3(0f, -9.81f, 0f),
            6 => Vector3.Zero,
            _ => Flat(gravityDir) == Vector3.Zero ? new Vector3(0f, -9.81f, 0f) : Normalized(Flat(gravityDir)) * gravityMagnitude,
        };
        Vector3 offset = offsetKind switch
        {
            < 6 => Vector3.Zero,
            6 => offsetDir * (1e3f * offsetScale),
            7 => offsetDir * (1e4f * offsetScale),
            _ => offsetDir * (1e5f * offsetScale),
        };
        offset = Flat(offset);

        var colliders = new List<ColliderSpec>();
        Vector3 boxHalf = planar ? new Vector3(half, half, 0.5f) : new Vector3(half);
        bool closed = container != 2;
        int axes = planar ? 2 : 3;
        for (int axis = 0; axis < axes; axis++)
        {
            for (int side = -1; side <= 1; side += 2)
            {
                Vector3 n = Vector3.Zero;
                n[axis] = -side;
                if (!closed && !(axis == 1 && side == -1))
                {
                    continue;
                }

                Vector3 face = Vector3.Zero;
                face[axis] = side * half;
                if (container == 1)
                {
                    // A room of thin walls: boxes whose inner faces lie on the room's planes.
                    Vector3 extents = new(half + thickness, half + thickness, planar ? 1f : half + thickness);
                    extents[axis] = 0.5f * thickness;
                    Vector3 center = face;
                    center[axis] += side * 0.5f * thickness;
                    colliders.Add(new ColliderSpec(ColliderSpecKind.Box, center, Quaternion.Identity, Vector3.Zero, extents, null, false, Vector3.Zero, Vector3.Zero, true));
                }
                else
                {
                    colliders.Add(new ColliderSpec(ColliderSpecKind.HalfSpace, face, Quaternion.Identity, n, Vector3.Zero, null, false, Vector3.Zero, Vector3.Zero, true));
                }
            }
        }

        if (container == 3)
        {
            foreach (var (at, tilt, size) in wedges)
            {
                // A wedge on the floor: a hull with a sloped top at a random angle.
                float s = size * half * 0.5f;
                Vector3 slope = Flat(tilt);
                Vector3[] points =
                [
                    new(-s, 0f, -s), new(s, 0f, -s), new(-s, 0f, s), new(s, 0f, s),
                    new(-s, s * MathF.Abs(slope.X + 0.3f), -s), new(-s, s * MathF.Abs(slope.Y + 0.3f), s),
                ];
                if (planar)
                {
                    points = [new(-s, 0f, -1f), new(s, 0f, -1f), new(-s, 0f, 1f), new(s, 0f, 1f), new(-s, s * MathF.Abs(slope.X + 0.3f), -1f), new(-s, s * MathF.Abs(slope.X + 0.3f), 1f)];
                }

                Vector3 position = new(at.X * half * 0.6f, -half, planar ? 0f : at.Z * half * 0.6f);
                colliders.Add(new ColliderSpec(ColliderSpecKind.Hull, position, Quaternion.Identity, Vector3.Zero, Vector3.Zero, points, false, Vector3.Zero, Vector3.Zero, false));
            }
        }

        foreach (var (at, rotation, extents, hull) in obstacles)
        {
            Vector3 e = extents * (0.4f * half);
            e.X = MathF.Max(e.X, 0.005f);
            if (planar)
            {
                e.Z = 1f;
            }

            Vector3 position = Flat(at * half);
            Quaternion q = FlatRotation(rotation);
            if (hull)
            {
                Vector3[] points = [new(e.X, 0f, 0f), new(-e.X, 0f, 0f), new(0f, e.Y, 0f), new(0f, -e.Y, 0f), new(0f, 0f, e.Z), new(0f, 0f, -e.Z), new(0.5f * e.X, 0.5f * e.Y, 0.5f * e.Z)];
                colliders.Add(new ColliderSpec(ColliderSpecKind.Hull, position, q, Vector3.Zero, Vector3.Zero, points, false, Vector3.Zero, Vector3.Zero, false));
            }
            else
            {
                colliders.Add(new ColliderSpec(ColliderSpecKind.Box, position, q, Vector3.Zero, e, null, false, Vector3.Zero, Vector3.Zero, false));
            }
        }

        // Kinematic colliders stay clear of every wall by more than any body's reach: they turn in place, or drift
        // slowly toward the middle, for the whole run.
        float total = stepCount * baseStep;
        foreach (var (at, linear, angular, extents) in kinematics)
        {
            Vector3 e = extents * (0.25f * half);
            float radius = e.Length();
            float room = half - radius - (2.5f * MaxBodyReach) - 0.1f;
            if (room <= 0.05f)
            {
                continue;
            }

            Vector3 position = Flat(at * room);
            Vector3 v = Flat(linear);
            // Never further than the room allows over the whole run, hitches included (they add at most 20 s).
            float maxTravel = room - position.Length();
            float limit = maxTravel > 0f ? maxTravel / (total + 20f) : 0f;
            if (v.Length() > limit)
            {
                v = v.Length() > 0f ? v / v.Length() * limit : Vector3.Zero;
            }

            Vector3 w = planar ? new Vector3(0f, 0f, angular.Z) : angular;
            if (planar)
            {
                e.Z = 1f;
            }

            colliders.Add(new ColliderSpec(ColliderSpecKind.Box, position, Quaternion.Identity, Vector3.Zero, e, null, true, v, w, false));
        }

        float inner = half - 0.05f;
        BodySpec[] placed = bodies.Select(b => b with
        {
            Position = Flat(b.Position * inner),
            Velocity = Flat(b.Velocity),
            Orientation = FlatRotation(b.Orientation),
        }).ToArray();

        var steps = Enumerable.Repeat(baseStep, stepCount).ToArray();
        foreach (var (at, dt) in hitches)
        {
            steps[at % stepCount] = dt;
        }

        var actionSpecs = new List<ActionSpec>();
        foreach (var a in actions)
        {
            var kind = (ActionKind)a.Kind;
            BodySpec body = a.Body with { Position = Flat(a.Body.Position * inner), Velocity = Flat(a.Body.Velocity), Orientation = FlatRotation(a.Body.Orientation) };
            ColliderSpec? collider = null;
            if (kind == ActionKind.AddCollider)
            {
                // A small static obstacle somewhere inside.
                Vector3 e = new(0.1f + 0.2f * MathF.Abs(a.Vector.X) / 10f, 0.1f + 0.2f * MathF.Abs(a.Vector.Y) / 10f, planar ? 1f : 0.15f);
                collider = new ColliderSpec(ColliderSpecKind.Box, Flat(a.Body.Position * (0.5f * half)), Quaternion.Identity, Vector3.Zero, e, null, false, Vector3.Zero, Vector3.Zero, false);
            }

            Vector3 vector = kind == ActionKind.SetPosition ? Flat(a.Body.Position * inner) : Flat(a.Vector);
            if (kind == ActionKind.SetGravity && gravity != Vector3.Zero)
            {
                vector = Flat(a.Vector) == Vector3.Zero ? gravity : Normalized(Flat(a.Vector)) * gravity.Length();
            }

            actionSpecs.Add(new ActionSpec(a.At % stepCount, kind, a.Target, vector, a.Style, body, collider));
        }

        actionSpecs.Sort((x, y) => x.Step.CompareTo(y.Step));
        return new WorldSpec(planar ? DeformationMode.Planar : DeformationMode.Volume, gravity, offset, colliders.ToArray(), placed, steps,
            actionSpecs.ToArray(), -boxHalf, boxHalf, closed);
    }

    private static Vector3 Normalized(Vector3 v)
    {
        float length = v.Length();
        return length > 1e-6f ? v / length : Vector3.UnitY;
    }
}
