using System;
using System.Numerics;

namespace CartoonSim.Demo.Drawing;

/// <summary>An axis-aligned box in world space; <see cref="Empty"/> until something is included.</summary>
public readonly record struct Bounds3(Vector3 Min, Vector3 Max)
{
    /// <summary>Contains nothing; including anything replaces it.</summary>
    public static Bounds3 Empty => new(new Vector3(float.PositiveInfinity), new Vector3(float.NegativeInfinity));

    /// <summary>True when nothing was included.</summary>
    public bool IsEmpty => !(Min.X <= Max.X && Min.Y <= Max.Y && Min.Z <= Max.Z);

    /// <summary>Centre.</summary>
    public Vector3 Center => (Min + Max) * 0.5f;

    /// <summary>Size along each axis.</summary>
    public Vector3 Size => IsEmpty ? Vector3.Zero : Max - Min;

    /// <summary>Grows to contain a sphere.</summary>
    public Bounds3 Include(Vector3 point, float radius = 0f) =>
        new(Vector3.Min(Min, point - new Vector3(radius)), Vector3.Max(Max, point + new Vector3(radius)));

    /// <summary>Grows to contain <paramref name="other"/>.</summary>
    public Bounds3 Union(Bounds3 other) => other.IsEmpty ? this : IsEmpty ? other : new(Vector3.Min(Min, other.Min), Vector3.Max(Max, other.Max));

    /// <summary>Moved by <paramref name="offset"/>.</summary>
    public Bounds3 Translate(Vector3 offset) => IsEmpty ? this : new(Min + offset, Max + offset);

    /// <summary>Grown by <paramref name="margin"/> on every side.</summary>
    public Bounds3 Expand(float margin) => IsEmpty ? this : new(Min - new Vector3(margin), Max + new Vector3(margin));

    /// <summary>Grown so that every axis is at least <paramref name="size"/> long.</summary>
    public Bounds3 AtLeast(float size)
    {
        if (IsEmpty)
        {
            return new Bounds3(new Vector3(-size / 2), new Vector3(size / 2));
        }

        Vector3 grow = Vector3.Max(Vector3.Zero, new Vector3(size) - Size) * 0.5f;
        return new Bounds3(Min - grow, Max + grow);
    }

    /// <summary>The eight corners.</summary>
    public Vector3 Corner(int i) => new((i & 1) == 0 ? Min.X : Max.X, (i & 2) == 0 ? Min.Y : Max.Y, (i & 4) == 0 ? Min.Z : Max.Z);

    /// <summary>Radius of the bounding sphere around <see cref="Center"/>.</summary>
    public float Radius => IsEmpty ? 0f : MathF.Max(1e-3f, Size.Length() * 0.5f);
}
