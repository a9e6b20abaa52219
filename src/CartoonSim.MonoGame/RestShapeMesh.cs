using System;
using System.Collections.Generic;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using Microsoft.Xna.Framework.Graphics;
using NVector3 = System.Numerics.Vector3;
using XnaVector2 = Microsoft.Xna.Framework.Vector2;

namespace CartoonSim.MonoGame;

/// <summary>
/// Triangles of a body's rest shape in its deformation frame (local +X is the principal axis), built from the core's
/// <see cref="ShapeDef"/>: spheres and round cylinders with smooth normals, boxes, prisms and hulls flat-shaded.
/// Triangles are clockwise seen from outside, XNA's front face under the default <c>RasterizerState.CullCounterClockwise</c>;
/// normals point outward. Pure data: needs no graphics device. Draw it with the pose's world matrix.
/// </summary>
public sealed class RestShapeMesh
{
    private RestShapeMesh(VertexPositionNormalTexture[] vertices, ushort[] indices)
    {
        Vertices = vertices;
        Indices = indices;
    }

    /// <summary>Smallest accepted tessellation (segments around a sphere or round cylinder).</summary>
    public const int MinSegments = 3;

    /// <summary>Largest accepted tessellation (keeps every mesh under 16-bit indices).</summary>
    public const int MaxSegments = 128;

    /// <summary>The vertices (texture coordinates are zero).</summary>
    public VertexPositionNormalTexture[] Vertices { get; }

    /// <summary>Three indices per triangle (16-bit, so the mesh works under the Reach profile).</summary>
    public ushort[] Indices { get; }

    /// <summary>Number of triangles.</summary>
    public int TriangleCount => Indices.Length / 3;

    /// <summary>
    /// The mesh of <paramref name="shape"/>: a sphere with <paramref name="segments"/> around and half as many rings, a round
    /// cylinder with <paramref name="segments"/> sides, a prism with its own side count, a box or a hull exactly.
    /// </summary>
    /// <exception cref="ArgumentException"><paramref name="shape"/> is the default (invalid) value, or a hull with more than 21,845 triangles.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="segments"/> is outside [<see cref="MinSegments"/>, <see cref="MaxSegments"/>].</exception>
    public static RestShapeMesh Build(in ShapeDef shape, int segments = 32)
    {
        if (!shape.IsValid)
        {
            throw new ArgumentException("shape is not a valid ShapeDef (use a ShapeDef factory).", nameof(shape));
        }

        if (segments < MinSegments || segments > MaxSegments)
        {
            throw new ArgumentOutOfRangeException(nameof(segments), segments, $"segments must be in [{MinSegments}, {MaxSegments}].");
        }

        var b = new Builder();
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
                Sphere(b, shape.Radius, segments);
                break;
            case ShapeKind.Box:
                Box(b, shape.HalfExtents);
                break;
            case ShapeKind.Cylinder:
                Cylinder(b, shape.Radius, shape.HalfLength, shape.Sides == 0 ? segments : shape.Sides, smooth: shape.Sides == 0);
                break;
            default:
                Hull(b, shape.Hull!);
                break;
        }

        if (b.Vertices.Count > ushort.MaxValue + 1)
        {
            throw new ArgumentException($"shape's hull has {b.Vertices.Count / 3} triangles; at most {(ushort.MaxValue + 1) / 3} fit 16-bit indices.", nameof(shape));
        }

        return new RestShapeMesh(b.Vertices.ToArray(), b.Indices.ToArray());
    }

    private static void Sphere(Builder b, float r, int segments)
    {
        int rings = Math.Max(2, segments / 2);
        int first = b.Vertices.Count;
        for (int i = 0; i <= rings; i++)
        {
            float theta = MathF.PI * i / rings; // 0 at +X, the principal axis: the poles sit on the stretch axis
            for (int k = 0; k <= segments; k++)
            {
                float phi = 2f * MathF.PI * k / segments;
                var n = new NVector3(MathF.Cos(theta), MathF.Sin(theta) * MathF.Cos(phi), MathF.Sin(theta) * MathF.Sin(phi));
                b.Vertex(n * r, n);
            }
        }

        int row = segments + 1;
        for (int i = 0; i < rings; i++)
        {
            for (int k = 0; k < segments; k++)
            {
                int a = first + (i * row) + k, c = a + row;
                if (i != 0)
                {
                    b.Triangle(a, c, a + 1);
                }

                if (i != rings - 1)
                {
                    b.Triangle(a + 1, c, c + 1);
                }
            }
        }
    }

    private static void Box(Builder b, NVector3 h)
    {
        ReadOnlySpan<NVector3> axes = [NVector3.UnitX, NVector3.UnitY, NVector3.UnitZ];
        for (int a = 0; a < 3; a++)
        {
            NVector3 u = axes[(a + 1) % 3] * Component(h, (a + 1) % 3), w = axes[(a + 2) % 3] * Component(h, (a + 2) % 3);
            for (int sign = -1; sign <= 1; sign += 2)
            {
                NVector3 n = axes[a] * sign, c = n * Component(h, a);
                b.Quad(c - u - w, c + u - w, c + u + w, c - u + w, n);
            }
        }
    }

    private static void Cylinder(Builder b, float r, float h, int sides, bool smooth)
    {
        // Ring k at angle 2πk/n, as the core's prism: vertices (±h, r cos, r sin).
        var axis = new NVector3(h, 0f, 0f);
        for (int k = 0; k < sides; k++)
        {
            NVector3 r0 = Ring(k, sides), r1 = Ring(k + 1, sides);
            if (smooth)
            {
                int p00 = b.Vertex(-axis + (r0 * r), r0), p01 = b.Vertex(axis + (r0 * r), r0);
                int p10 = b.Vertex(-axis + (r1 * r), r1), p11 = b.Vertex(axis + (r1 * r), r1);
                b.Triangle(p00, p10, p11);
                b.Triangle(p00, p11, p01);
            }
            else
            {
                b.Quad(-axis + (r0 * r), -axis + (r1 * r), axis + (r1 * r), axis + (r0 * r), NVector3.Normalize(r0 + r1));
            }
        }

        for (int sign = -1; sign <= 1; sign += 2)
        {
            NVector3 n = NVector3.UnitX * sign;
            int centre = b.Vertex(axis * sign, n);
            int ring = b.Vertices.Count;
            for (int k = 0; k < sides; k++)
            {
                b.Vertex((axis * sign) + (Ring(k, sides) * r), n);
            }

            for (int k = 0; k < sides; k++)
            {
                b.Triangle(centre, ring + k, ring + ((k + 1) % sides));
            }
        }
    }

    private static void Hull(Builder b, ConvexHull hull)
    {
        ReadOnlySpan<NVector3> v = hull.Vertices;
        ReadOnlySpan<int> t = hull.TriangleIndices;
        for (int i = 0; i + 2 < t.Length; i += 3)
        {
            NVector3 p0 = v[t[i]], p1 = v[t[i + 1]], p2 = v[t[i + 2]];
            NVector3 n = NVector3.Cross(p1 - p0, p2 - p0); // counter-clockwise from outside in the core: outward
            if (n.LengthSquared() < 1e-20f)
            {
                continue;
            }

            n = NVector3.Normalize(n);
            b.Triangle(b.Vertex(p0, n), b.Vertex(p1, n), b.Vertex(p2, n));
        }
    }

    private static NVector3 Ring(int k, int sides)
    {
        float a = 2f * MathF.PI * (k % sides) / sides;
        return new NVector3(0f, MathF.Cos(a), MathF.Sin(a));
    }

    private static float Component(NVector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

    /// <summary>Collects vertices and emits each triangle clockwise seen from outside, whatever order it is given in.</summary>
    private sealed class Builder
    {
        public List<VertexPositionNormalTexture> Vertices { get; } = new();

        public List<ushort> Indices { get; } = new();

        public int Vertex(NVector3 position, NVector3 normal)
        {
            Vertices.Add(new VertexPositionNormalTexture(position.ToXna(), normal.ToXna(), XnaVector2.Zero));
            return Vertices.Count - 1;
        }

        public void Triangle(int a, int b, int c)
        {
            NVector3 pa = Vertices[a].Position.ToNumerics(), pb = Vertices[b].Position.ToNumerics(), pc = Vertices[c].Position.ToNumerics();
            NVector3 geometric = NVector3.Cross(pb - pa, pc - pa);
            if (geometric.LengthSquared() < 1e-20f)
            {
                return; // degenerate (a sphere pole)
            }

            NVector3 outward = (Vertices[a].Normal + Vertices[b].Normal + Vertices[c].Normal).ToNumerics();
            if (NVector3.Dot(geometric, outward) > 0f)
            {
                (b, c) = (c, b); // counter-clockwise from outside: flip to XNA's clockwise front face
            }

            Indices.Add((ushort)a);
            Indices.Add((ushort)b);
            Indices.Add((ushort)c);
        }

        public void Quad(NVector3 p0, NVector3 p1, NVector3 p2, NVector3 p3, NVector3 normal)
        {
            int a = Vertex(p0, normal), b = Vertex(p1, normal), c = Vertex(p2, normal), d = Vertex(p3, normal);
            Triangle(a, b, c);
            Triangle(a, c, d);
        }
    }
}
