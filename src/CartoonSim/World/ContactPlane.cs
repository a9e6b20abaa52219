using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>
/// A surface a driven body touches, as the plane it presents: a point on it and the unit normal away from it. The drawn
/// shape is kept on the normal's side of every plane that is active in a step.
/// </summary>
internal struct ContactPlane
{
    /// <summary>A point of the plane (absolute, m).</summary>
    public Double3 Point;

    /// <summary>Unit normal away from the surface.</summary>
    public Vector3 Normal;

    /// <summary>The collider it belongs to (null for a host-reported plane).</summary>
    public ColliderId Collider;
}

/// <summary>Inline storage for a driven body's active planes.</summary>
[InlineArray(ContactPlanes.Capacity)]
internal struct ContactPlaneBuffer
{
    private ContactPlane _element;
}

/// <summary>
/// The planes a driven body's drawn shape must stay out of in the current step: those the host reported for it and
/// those of the world's colliders near the host body. At most <see cref="Capacity"/>; a plane nearly equal to one
/// already held (normal within 1°, point within 1 mm of it) is merged, and a full set keeps its first planes.
/// </summary>
internal struct ContactPlanes
{
    public const int Capacity = 4;

    private byte _count;
    private ContactPlaneBuffer _items;

    public readonly int Count => _count;

    public readonly ContactPlane this[int index] => _items[index];

    /// <summary>Adds a plane unless the set is full or holds the same plane; false when it was dropped for lack of room.</summary>
    public bool Add(in ContactPlane plane)
    {
        for (int k = 0; k < _count; k++)
        {
            ref readonly ContactPlane p = ref _items[k];
            if (Vector3.Dot(p.Normal, plane.Normal) > 0.99985f && System.Math.Abs(Double3.Dot(plane.Point - p.Point, p.Normal)) < 1e-3)
            {
                if (p.Collider.IsNull && !plane.Collider.IsNull)
                {
                    _items[k] = plane;
                }

                return true;
            }
        }

        if (_count >= Capacity)
        {
            return false;
        }

        _items[_count++] = plane;
        return true;
    }

    public void Clear() => _count = 0;
}
