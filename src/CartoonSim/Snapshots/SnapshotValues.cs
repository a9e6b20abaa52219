using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim.Snapshots;

/// <summary>
/// The value checks of a validating pass (docs/snapshot-format.md, "What Restore rejects"): the floats a snapshot holds
/// for its live bodies and colliders are finite and in the range the world itself keeps them in, its styles are valid,
/// and its slots and free lists are consistent. A checksum only proves the bytes were not changed after writing; these
/// checks keep a forged or badly written buffer from putting NaN or an impossible state into a world. Each throws a
/// <see cref="SnapshotFault.Malformed"/> fault naming the field, the slot, the value and the accepted range.
/// </summary>
internal static class SnapshotValues
{
    /// <summary>Largest accepted deviation of an orientation's length from 1 (ten times what a step ever leaves).</summary>
    public const float UnitTolerance = 1e-3f;

    /// <summary>Every live slot's value is finite.</summary>
    public static void Finite(ReadOnlySpan<double> values, ReadOnlySpan<Slot> slots, string name)
    {
        int n = Math.Min(values.Length, slots.Length);
        for (int k = 0; k < n; k++)
        {
            if (slots[k].Alive && !double.IsFinite(values[k]))
            {
                throw Rejected(name, "body", k, values[k].ToString("R", System.Globalization.CultureInfo.InvariantCulture), "finite");
            }
        }
    }

    /// <summary>Every live slot's value is finite.</summary>
    public static void Finite(ReadOnlySpan<float> values, ReadOnlySpan<Slot> slots, string name) =>
        InRange(values, slots, float.MinValue, float.MaxValue, name);

    /// <summary>Every live slot's value lies in [<paramref name="min"/>, <paramref name="max"/>] (NaN never does).</summary>
    public static void InRange(ReadOnlySpan<float> values, ReadOnlySpan<Slot> slots, float min, float max, string name)
    {
        int n = Math.Min(values.Length, slots.Length);
        for (int k = 0; k < n; k++)
        {
            if (slots[k].Alive)
            {
                Check(values[k], min, max, name, "body", k);
            }
        }
    }

    /// <summary>Every live slot's forward sign is +1 or -1.</summary>
    public static void Signs(ReadOnlySpan<float> signs, ReadOnlySpan<Slot> slots, string name)
    {
        int n = Math.Min(signs.Length, slots.Length);
        for (int k = 0; k < n; k++)
        {
            if (slots[k].Alive && signs[k] != 1f && signs[k] != -1f)
            {
                throw Rejected(name, "body", k, Text(signs[k]), "+1 or -1");
            }
        }
    }

    /// <summary>Every live slot's orientation (four component arrays) is a unit quaternion.</summary>
    public static void Unit(ReadOnlySpan<float> qx, ReadOnlySpan<float> qy, ReadOnlySpan<float> qz, ReadOnlySpan<float> qw, ReadOnlySpan<Slot> slots, string name)
    {
        int n = Math.Min(Math.Min(Math.Min(qx.Length, qy.Length), Math.Min(qz.Length, qw.Length)), slots.Length);
        for (int k = 0; k < n; k++)
        {
            if (slots[k].Alive)
            {
                CheckUnit(new Quaternion(qx[k], qy[k], qz[k], qw[k]), name, "body", k);
            }
        }
    }

    /// <summary>Every live body's cold state: its style valid, its mass, extents and clock finite and non-negative.</summary>
    public static void Bodies(ReadOnlySpan<BodyState> bodies, ReadOnlySpan<Slot> slots) => EachLive(bodies, slots, Body);

    /// <summary>Every live collider: a known kind and drive, a finite pose with unit orientations, finite velocities and bounds.</summary>
    public static void Colliders(ReadOnlySpan<ColliderState> colliders, ReadOnlySpan<Slot> slots) => EachLive(colliders, slots, Collider);

    /// <summary>
    /// A slot array and its free list: 0/1 alive bytes, non-negative generations, free links inside the slots (a live slot
    /// links nowhere), a head that names a free slot, and as many live slots as the count says.
    /// </summary>
    public static void Slots(ReadOnlySpan<Slot> slots, int free, int count, string name, string what)
    {
        int alive = 0;
        for (int k = 0; k < slots.Length; k++)
        {
            Slot s = slots[k];
            int aliveByte = Byte(s.Alive);
            if (aliveByte > 1 || s.Generation < 0 || s.NextFree < -1 || s.NextFree >= slots.Length || (aliveByte == 1 && s.NextFree != -1))
            {
                throw Rejected(name, what, k, $"alive byte {aliveByte}, generation {s.Generation}, next free {s.NextFree}",
                    $"alive 0 or 1, generation >= 0, next free in [-1, {slots.Length - 1}] (-1 for a live slot)");
            }

            alive += aliveByte;
        }

        if (free < -1 || free >= slots.Length || (free >= 0 && slots[free].Alive))
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"Snapshot field {name}'s free list starts at {free}; accepted: -1 or a free {what} slot in [0, {slots.Length - 1}].");
        }

        if (alive != count)
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"Snapshot field {name} holds {alive} live {what} slots; the {what} count is {count}.");
        }
    }

    /// <summary>A world scalar lies in [<paramref name="min"/>, <paramref name="max"/>] (NaN never does).</summary>
    public static void Scalar(double value, double min, double max, string name)
    {
        if (!(value >= min && value <= max))
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"Snapshot field {name} is {Text(value)}; accepted: [{Text(min)}, {(max >= double.MaxValue ? "finite" : Text(max))}].");
        }
    }

    /// <summary>A world vector is finite.</summary>
    public static void Scalar(Vector3 value, string name)
    {
        if (!float.IsFinite(value.X) || !float.IsFinite(value.Y) || !float.IsFinite(value.Z))
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"Snapshot field {name} is {value}; accepted: finite.");
        }
    }

    /// <summary>A check of the entry in one live slot.</summary>
    private delegate void SlotCheck<T>(in T entry, int slot);

    /// <summary>Runs <paramref name="check"/> on the entry of every live slot (the shorter span's length of them).</summary>
    private static void EachLive<T>(ReadOnlySpan<T> entries, ReadOnlySpan<Slot> slots, SlotCheck<T> check)
    {
        int n = Math.Min(entries.Length, slots.Length);
        for (int k = 0; k < n; k++)
        {
            if (slots[k].Alive)
            {
                check(in entries[k], k);
            }
        }
    }

    /// <summary>Body slot <paramref name="k"/>'s cold state (<see cref="Bodies"/>).</summary>
    private static void Body(in BodyState b, int k)
    {
        Style(b.Style, k);
        Check(b.Mass, 0f, float.MaxValue, "_body.Mass", "body", k);
        Check(b.InverseMass, 0f, float.MaxValue, "_body.InverseMass", "body", k);
        Check(b.Extent, 0f, float.MaxValue, "_body.Extent", "body", k);
        Check(b.BoundingRadius, 0f, float.MaxValue, "_body.BoundingRadius", "body", k);
        if (!double.IsFinite(b.Clock))
        {
            throw Rejected("_body.Clock", "body", k, Text(b.Clock), "finite");
        }
    }

    /// <summary>Collider slot <paramref name="k"/> (<see cref="Colliders"/>).</summary>
    private static void Collider(in ColliderState c, int k)
    {
        if (c.Kind > ColliderKind.Hull || c.Drive > KinematicDrive.Velocity || Byte(c.IsKinematic) > 1)
        {
            throw Rejected("_colliders", "collider", k, $"kind {(int)c.Kind}, drive {(int)c.Drive}, kinematic byte {Byte(c.IsKinematic)}", "a known kind (0-2), drive (0-2) and a 0/1 kinematic byte");
        }

        Finite(c.Position, "_colliders.Position", k);
        Finite(c.PreviousPosition, "_colliders.PreviousPosition", k);
        Finite(c.TargetPosition, "_colliders.TargetPosition", k);
        CheckUnit(c.Orientation, "_colliders.Orientation", "collider", k);
        CheckUnit(c.PreviousOrientation, "_colliders.PreviousOrientation", "collider", k);
        CheckUnit(c.TargetOrientation, "_colliders.TargetOrientation", "collider", k);
        Finite(c.LinearVelocity, "_colliders.LinearVelocity", k);
        Finite(c.AngularVelocity, "_colliders.AngularVelocity", k);
        Finite(c.PreviousLinearVelocity, "_colliders.PreviousLinearVelocity", k);
        Finite(c.DriveLinearVelocity, "_colliders.DriveLinearVelocity", k);
        Finite(c.DriveAngularVelocity, "_colliders.DriveAngularVelocity", k);
        Check(c.BoundingRadius, 0f, float.MaxValue, "_colliders.BoundingRadius", "collider", k);
        if (c.Kind == ColliderKind.HalfSpace)
        {
            // A half-space's normal is a direction; its bounds are unused (half-spaces are always tested).
            CheckUnit(new Quaternion(c.Normal, 0f), "_colliders.Normal", "collider", k);
        }
        else
        {
            Finite(c.Bounds.Min, "_colliders.Bounds.Min", k);
            Finite(c.Bounds.Max, "_colliders.Bounds.Max", k);
        }
    }

    // The style's own constructor and setters give these ranges (CartoonStyle.cs).
    private static void Style(in CartoonStyle style, int k)
    {
        Check(style.Restitution, 0f, 1f, "_body.Style.Restitution", "body", k);
        Check(style.MaxStretch, 1f, CartoonStyle.MaxStretchLimit, "_body.Style.MaxStretch", "body", k);
        Check(style.MinSquash, CartoonStyle.MinSquashLimit, 1f, "_body.Style.MinSquash", "body", k);
        Check(style.StretchRate, 0f, 1000f, "_body.Style.StretchRate", "body", k);
        Check(style.SquashRate, CartoonStyle.MinSquashRate, 100f, "_body.Style.SquashRate", "body", k);
        Check(style.RestSpeed, 0f, 1000f, "_body.Style.RestSpeed", "body", k);
        Check(style.Friction, 0f, 10f, "_body.Style.Friction", "body", k);
        Check(style.RollingFriction, 0f, 10f, "_body.Style.RollingFriction", "body", k);
        if (!(style.MaxPhaseDuration > 0f))
        {
            throw Rejected("_body.Style.MaxPhaseDuration", "body", k, Text(style.MaxPhaseDuration), "(0, +inf]");
        }

        if (Byte(style.NeverRest) > 1 || Byte(style.Rolls) > 1)
        {
            throw Rejected("_body.Style", "body", k, $"NeverRest byte {Byte(style.NeverRest)}, Rolls byte {Byte(style.Rolls)}", "0 or 1");
        }
    }

    private static void Check(float value, float min, float max, string name, string what, int k)
    {
        if (!(value >= min && value <= max))
        {
            throw Rejected(name, what, k, Text(value), min == float.MinValue ? "finite" : $"[{Text(min)}, {(max == float.MaxValue ? "finite" : Text(max))}]");
        }
    }

    private static void CheckUnit(Quaternion q, string name, string what, int k)
    {
        float length = q.Length();
        if (!(MathF.Abs(length - 1f) <= UnitTolerance))
        {
            throw Rejected(name, what, k, $"{q} (length {Text(length)})", $"unit length (within {Text(UnitTolerance)})");
        }
    }

    private static void Finite(Double3 v, string name, int k)
    {
        if (!double.IsFinite(v.X) || !double.IsFinite(v.Y) || !double.IsFinite(v.Z))
        {
            throw Rejected(name, "collider", k, $"({Text(v.X)}, {Text(v.Y)}, {Text(v.Z)})", "finite");
        }
    }

    private static void Finite(Vector3 v, string name, int k)
    {
        if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z))
        {
            throw Rejected(name, "collider", k, v.ToString(), "finite");
        }
    }

    private static int Byte(bool b) => Unsafe.BitCast<bool, byte>(b);

    private static string Text(double x) => x.ToString("R", System.Globalization.CultureInfo.InvariantCulture);

    private static string Text(float x) => x.ToString("R", System.Globalization.CultureInfo.InvariantCulture);

    private static SnapshotFormatException Rejected(string name, string what, int slot, string value, string accepted) =>
        new(SnapshotFault.Malformed, $"Snapshot field {name} of {what} slot {slot} is {value}; accepted: {accepted}.");
}
