using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using System.Text;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Tests.Properties;

/// <summary>What a generated collider is.</summary>
public enum ColliderSpecKind
{
    HalfSpace,
    Box,
    Hull,
}

/// <summary>A generated collider: its shape and pose (relative to the scene offset), and an optional kinematic drive.</summary>
public sealed record ColliderSpec(
    ColliderSpecKind Kind,
    Vector3 Position,
    Quaternion Orientation,
    Vector3 Normal,
    Vector3 HalfExtents,
    Vector3[]? Points,
    bool Kinematic,
    Vector3 LinearVelocity,
    Vector3 AngularVelocity,
    bool Container)
{
    public ColliderDef ToDef(Vector3 offset)
    {
        ColliderDef def = Kind switch
        {
            ColliderSpecKind.HalfSpace => ColliderDef.HalfSpace(Normal, Position + offset),
            ColliderSpecKind.Box => ColliderDef.Box(Position + offset, HalfExtents, Orientation),
            _ => ColliderDef.ConvexHull(Points!, Position + offset, Orientation),
        };
        def.IsKinematic = Kinematic;
        return def;
    }

    public override string ToString() => string.Create(CultureInfo.InvariantCulture,
        $"{Kind}{(Kinematic ? " kinematic" : "")} p={Position} n={Normal} h={HalfExtents} v={LinearVelocity} w={AngularVelocity}");
}

/// <summary>A generated body.</summary>
public sealed record BodySpec(ShapeDef Shape, Vector3 Position, Vector3 Velocity, Quaternion Orientation, CartoonStyle Style)
{
    /// <summary>
    /// The generated worlds check each body against the colliders, and place their bodies independently (they may start
    /// overlapping): the bodies share a negative group, so they pass through each other. Body–body contact has its own
    /// random worlds (BodyPairProperties).
    /// </summary>
    public static readonly CollisionFilter Filter = new(1u, uint.MaxValue, -1);

    public BodyDef ToDef(Vector3 offset) => new()
    {
        Shape = Shape,
        Position = Position + offset,
        Velocity = Velocity,
        Orientation = Orientation,
        Style = Style,
        Filter = Filter,
    };

    public override string ToString() => string.Create(CultureInfo.InvariantCulture,
        $"{Shape.Kind} r={Shape.Radius} h={Shape.HalfExtents} l={Shape.HalfLength} p={Position} v={Velocity} style=(r {Style.Restitution}, smax {Style.MaxStretch}, smin {Style.MinSquash}, kstr {Style.StretchRate}, ksq {Style.SquashRate}, rest {Style.RestSpeed}{(Style.NeverRest ? ", never rest" : "")})");
}

/// <summary>A call the game makes between two steps.</summary>
public enum ActionKind
{
    SetVelocity,
    AddVelocity,
    SetPosition,
    SetStyle,
    SetGravity,
    CreateBody,
    DestroyBody,
    AddCollider,
    RemoveCollider,
}

/// <summary>One API call between steps: which body or collider (index into the live list, modulo its length) and the values.</summary>
public sealed record ActionSpec(int Step, ActionKind Kind, int Target, Vector3 Vector, CartoonStyle Style, BodySpec? Body, ColliderSpec? Collider)
{
    // Only CreateBody uses Body (drawn for every call) and only SetStyle uses Style: a trace reads what the call applies.
    public override string ToString() => string.Create(CultureInfo.InvariantCulture, $"step {Step}: {Kind} #{Target} {Vector}{(Kind == ActionKind.SetStyle ? $" style=(r {Style.Restitution}, smax {Style.MaxStretch}, smin {Style.MinSquash}, kstr {Style.StretchRate}, ksq {Style.SquashRate}, rest {Style.RestSpeed}{(Style.NeverRest ? ", never rest" : "")})" : "")}{(Body is null || Kind != ActionKind.CreateBody ? "" : " " + Body)}{(Collider is null ? "" : " " + Collider)}");
}

/// <summary>
/// A random world for the property tests: gravity, deformation mode, a container (closed or not), colliders (static and
/// kinematic), bodies, a step plan (a base dt with hitches) and API calls between steps; all placed relative to an offset
/// far from the origin when <see cref="Offset"/> is large.
/// </summary>
public sealed record WorldSpec(
    DeformationMode Deformation,
    Vector3 Gravity,
    Vector3 Offset,
    ColliderSpec[] Colliders,
    BodySpec[] Bodies,
    float[] Steps,
    ActionSpec[] Actions,
    Vector3 ContainerMin,
    Vector3 ContainerMax,
    bool Closed)
{
    /// <summary>True when nothing the game does adds energy (restitution at most 1 everywhere, no kinematic motion, no calls).</summary>
    public bool Conservative
    {
        get
        {
            foreach (ColliderSpec c in Colliders)
            {
                if (c.Kinematic)
                {
                    return false;
                }
            }

            return Actions.Length == 0;
        }
    }

    public override string ToString()
    {
        var s = new StringBuilder();
        s.Append(CultureInfo.InvariantCulture, $"{Deformation} g={Gravity} offset={Offset} closed={Closed} box=[{ContainerMin}..{ContainerMax}] steps={Steps.Length}");
        s.AppendLine();
        foreach (ColliderSpec c in Colliders)
        {
            s.Append("  collider ").Append(c).AppendLine();
        }

        foreach (BodySpec b in Bodies)
        {
            s.Append("  body ").Append(b).AppendLine();
        }

        float total = 0f, longest = 0f;
        foreach (float dt in Steps)
        {
            total += dt;
            longest = MathF.Max(longest, dt);
        }

        s.Append(CultureInfo.InvariantCulture, $"  steps: {Steps.Length}, total {total} s, longest {longest} s").AppendLine();
        foreach (ActionSpec a in Actions)
        {
            s.Append("  ").Append(a).AppendLine();
        }

        return s.ToString();
    }
}
