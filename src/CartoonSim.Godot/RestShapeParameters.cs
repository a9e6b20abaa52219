using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Godot;

/// <summary>
/// A body's rest shape as the inspector edits it (metres, in the deformation frame: local +X is the principal axis),
/// with readable problems and the conversion to the core's <see cref="ShapeDef"/>. Pure: runs without the engine.
/// </summary>
/// <param name="Kind">Which shape.</param>
/// <param name="Radius">Sphere or cylinder radius (m, &gt; 0).</param>
/// <param name="HalfExtents">Box half extents (m, each &gt; 0).</param>
/// <param name="HalfLength">Cylinder half length along local X (m, &gt; 0).</param>
/// <param name="Sides">Cylinder sides: 0 for a round cylinder, 3..256 for an n-sided prism.</param>
/// <param name="HullPoints">Convex hull point cloud (body-local, m; at least 4 points, not all coplanar).</param>
public readonly record struct RestShapeParameters(ShapeKind Kind, float Radius, Vector3 HalfExtents, float HalfLength, int Sides, Vector3[]? HullPoints)
{
    /// <summary>
    /// The parameters of a 2D body authored in canvas pixels (Y down) for a planar world at <paramref name="pixelsPerMetre"/>.
    /// Sizes are divided by the scale; hull points are flipped to Y up and extruded along Z, as are boxes, by the smaller
    /// of the shape's half width and half height (a planar body's depth only matters against colliders that are not
    /// uniform along Z).
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="pixelsPerMetre"/> is not finite and &gt; 0.</exception>
    public static RestShapeParameters FromCanvas(ShapeKind kind, float radius, Vector2 halfExtents, float halfLength, int sides, Vector2[]? hullPoints, float pixelsPerMetre)
    {
        PlanarCanvas.CheckScale(pixelsPerMetre);
        float k = pixelsPerMetre;
        Vector2 h = halfExtents / k;
        Vector3[]? points = null;
        if (hullPoints is not null)
        {
            Vector2 min = new(float.MaxValue), max = new(float.MinValue);
            foreach (Vector2 p in hullPoints)
            {
                min = Vector2.Min(min, p);
                max = Vector2.Max(max, p);
            }

            float depth = hullPoints.Length == 0 ? 0f : 0.5f * MathF.Min(max.X - min.X, max.Y - min.Y) / k;
            points = new Vector3[hullPoints.Length * 2];
            for (int i = 0; i < hullPoints.Length; i++)
            {
                var p = new Vector3(hullPoints[i].X / k, -hullPoints[i].Y / k, 0f);
                points[2 * i] = p with { Z = depth };
                points[(2 * i) + 1] = p with { Z = -depth };
            }
        }

        return new RestShapeParameters(kind, radius / k, new Vector3(h.X, h.Y, MathF.Min(h.X, h.Y)), halfLength / k, sides, points);
    }

    /// <summary>One line per problem with the fields this <see cref="Kind"/> uses (empty when the shape can be built), each naming the field.</summary>
    public IReadOnlyList<string> Problems()
    {
        var problems = new List<string>();
        switch (Kind)
        {
            case ShapeKind.Sphere:
                Positive(problems, nameof(Radius), Radius);
                break;
            case ShapeKind.Box:
                Positive(problems, nameof(HalfExtents) + ".X", HalfExtents.X);
                Positive(problems, nameof(HalfExtents) + ".Y", HalfExtents.Y);
                Positive(problems, nameof(HalfExtents) + ".Z", HalfExtents.Z);
                break;
            case ShapeKind.Cylinder:
                Positive(problems, nameof(Radius), Radius);
                Positive(problems, nameof(HalfLength), HalfLength);
                if (Sides != 0 && (Sides < 3 || Sides > 256))
                {
                    problems.Add(string.Create(CultureInfo.InvariantCulture, $"Sides must be 0 (round) or in [3, 256]; got {Sides}."));
                }

                break;
            case ShapeKind.Hull:
                if (HullPoints is null || HullPoints.Length < 4)
                {
                    problems.Add($"HullPoints needs at least 4 points; got {HullPoints?.Length ?? 0}.");
                }
                else
                {
                    try
                    {
                        _ = Geometry.ConvexHull.Build(HullPoints);
                    }
                    catch (ArgumentException e)
                    {
                        problems.Add("HullPoints: " + e.Message);
                    }
                }

                break;
            default:
                problems.Add($"Kind must be Sphere, Box, Cylinder or Hull; got {(int)Kind}.");
                break;
        }

        return problems;
    }

    /// <summary>The core shape.</summary>
    /// <exception cref="ArgumentException">The fields <see cref="Kind"/> uses are invalid; the parameter name is the first bad field and the message lists every problem.</exception>
    public ShapeDef ToShapeDef()
    {
        IReadOnlyList<string> problems = Problems();
        if (problems.Count > 0)
        {
            string first = problems[0];
            int end = first.IndexOfAny([' ', ':', '.']);
            throw new ArgumentException("Invalid rest shape: " + string.Join(" ", problems), first[..end]);
        }

        return Kind switch
        {
            ShapeKind.Sphere => ShapeDef.Sphere(Radius),
            ShapeKind.Box => ShapeDef.Box(HalfExtents),
            ShapeKind.Cylinder => ShapeDef.Cylinder(Radius, HalfLength, Sides),
            _ => ShapeDef.ConvexHull(HullPoints),
        };
    }

    private static void Positive(List<string> problems, string name, float value)
    {
        if (!(value > 0f) || !float.IsFinite(value))
        {
            problems.Add(string.Create(CultureInfo.InvariantCulture, $"{name} must be finite and > 0; got {value}."));
        }
    }
}
