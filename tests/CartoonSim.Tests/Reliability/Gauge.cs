using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Measures the signed distance between a body's deformed shape (its published pose) and a collider, independently of
/// the core's narrow phase: support functions of the rest shapes written here from the documented conventions, in
/// double, and for boxes and hulls the separating-direction maximum max_d d·(s_A(-d) - s_B(d)), which is the distance
/// when apart and minus the penetration depth when overlapping.
/// </summary>
internal static class Gauge
{
    /// <summary>Signed distance (m) from the body to the collider made from <paramref name="def"/>, placed at <paramref name="pose"/>: negative is penetration.</summary>
    public static double Gap(in BodyPose body, in ShapeDef shape, in ColliderDef def, ColliderPose pose)
    {
        var frame = new BodyFrame(body, shape);
        if (def.Kind == ColliderKind.HalfSpace)
        {
            Vector3D n = new(def.Normal);
            Vector3D deepest = frame.Support(-n);
            return Vector3D.Dot(deepest - new Vector3D(pose.Position), n);
        }

        var solid = new SolidFrame(def, pose);
        return MaxSeparation(frame, solid);
    }

    /// <summary>The largest extent of the body along <paramref name="direction"/> from its centre (m), from its published pose.</summary>
    public static double Reach(in BodyPose body, in ShapeDef shape, Vector3 direction)
    {
        var frame = new BodyFrame(body, shape);
        Vector3D d = new Vector3D(direction).Normalized();
        return Vector3D.Dot(frame.Support(d) - frame.Center, d);
    }

    private static double Separation(in BodyFrame a, in SolidFrame b, Vector3D d) => Vector3D.Dot(a.Support(-d) - b.Support(d), d);

    private static double MaxSeparation(in BodyFrame a, in SolidFrame b)
    {
        Vector3D best = (a.Center - b.Center).Normalized();
        double bestValue = Separation(a, b, best);
        void Try(Vector3D d, ref Vector3D bestD, ref double bestV, in BodyFrame a2, in SolidFrame b2)
        {
            double v = Separation(a2, b2, d);
            if (v > bestV)
            {
                bestV = v;
                bestD = d;
            }
        }

        for (int k = 0; k < b.FaceNormalCount; k++)
        {
            Try(b.FaceNormal(k), ref best, ref bestValue, a, b);
        }

        for (int k = 0; k < 3; k++)
        {
            Vector3D axis = a.Axis(k);
            Try(axis, ref best, ref bestValue, a, b);
            Try(-axis, ref best, ref bestValue, a, b);
        }

        // A Fibonacci sphere of directions, then a shrinking pattern search around the best one.
        const int samples = 256;
        double golden = Math.PI * (3.0 - Math.Sqrt(5.0));
        for (int k = 0; k < samples; k++)
        {
            double y = 1.0 - (2.0 * k + 1.0) / samples;
            double r = Math.Sqrt(1.0 - y * y);
            double phi = golden * k;
            Try(new Vector3D(r * Math.Cos(phi), y, r * Math.Sin(phi)), ref best, ref bestValue, a, b);
        }

        for (double step = 0.2; step > 1e-9; step *= 0.5)
        {
            bool improved = true;
            while (improved)
            {
                improved = false;
                Vector3D u = best.AnyPerpendicular();
                Vector3D w = Vector3D.Cross(best, u);
                for (int k = 0; k < 8; k++)
                {
                    double angle = k * Math.PI / 4.0;
                    Vector3D d = (best + (u * Math.Cos(angle) + w * Math.Sin(angle)) * step).Normalized();
                    double v = Separation(a, b, d);
                    if (v > bestValue + 1e-15)
                    {
                        bestValue = v;
                        best = d;
                        improved = true;
                    }
                }
            }
        }

        return bestValue;
    }

    /// <summary>A body's deformed shape: x = c + R S p for p in the rest shape.</summary>
    private readonly struct BodyFrame
    {
        private readonly ShapeDef _shape;
        private readonly Vector3D _x;
        private readonly Vector3D _y;
        private readonly Vector3D _z;
        private readonly Vector3D _scale;

        public BodyFrame(in BodyPose pose, in ShapeDef shape)
        {
            _shape = shape;
            Center = new Vector3D(pose.Center);
            Quaternion q = pose.Orientation;
            _x = new Vector3D(Vector3.Transform(Vector3.UnitX, q));
            _y = new Vector3D(Vector3.Transform(Vector3.UnitY, q));
            _z = new Vector3D(Vector3.Transform(Vector3.UnitZ, q));
            _scale = new Vector3D(pose.Scale);
        }

        public Vector3D Center { get; }

        public Vector3D Axis(int k) => k == 0 ? _x : k == 1 ? _y : _z;

        public Vector3D Support(Vector3D d)
        {
            // Local direction of the rest shape: S R^T d.
            var local = new Vector3D(Vector3D.Dot(_x, d) * _scale.X, Vector3D.Dot(_y, d) * _scale.Y, Vector3D.Dot(_z, d) * _scale.Z);
            Vector3D p = RestSupport(_shape, local);
            var scaled = new Vector3D(p.X * _scale.X, p.Y * _scale.Y, p.Z * _scale.Z);
            return Center + _x * scaled.X + _y * scaled.Y + _z * scaled.Z;
        }
    }

    /// <summary>A rigid collider (box or hull) at a pose.</summary>
    private readonly struct SolidFrame
    {
        private readonly ColliderDef _def;
        private readonly Vector3D _x;
        private readonly Vector3D _y;
        private readonly Vector3D _z;

        public SolidFrame(in ColliderDef def, ColliderPose pose)
        {
            _def = def;
            Center = new Vector3D(pose.Position);
            _x = new Vector3D(Vector3.Transform(Vector3.UnitX, pose.Orientation));
            _y = new Vector3D(Vector3.Transform(Vector3.UnitY, pose.Orientation));
            _z = new Vector3D(Vector3.Transform(Vector3.UnitZ, pose.Orientation));
        }

        public Vector3D Center { get; }

        public int FaceNormalCount => _def.Kind == ColliderKind.Box ? 6 : _def.Hull!.FacePlanes.Length;

        public Vector3D FaceNormal(int k)
        {
            if (_def.Kind == ColliderKind.Box)
            {
                Vector3D axis = k % 3 == 0 ? _x : k % 3 == 1 ? _y : _z;
                return k < 3 ? axis : -axis;
            }

            Vector3 n = _def.Hull!.FacePlanes[k].Normal;
            return _x * n.X + _y * n.Y + _z * n.Z;
        }

        public Vector3D Support(Vector3D d)
        {
            var local = new Vector3D(Vector3D.Dot(_x, d), Vector3D.Dot(_y, d), Vector3D.Dot(_z, d));
            Vector3D p;
            if (_def.Kind == ColliderKind.Box)
            {
                Vector3 h = _def.HalfExtents;
                p = new Vector3D(local.X >= 0 ? h.X : -h.X, local.Y >= 0 ? h.Y : -h.Y, local.Z >= 0 ? h.Z : -h.Z);
            }
            else
            {
                p = VertexSupport(_def.Hull!.Vertices, local);
            }

            return Center + _x * p.X + _y * p.Y + _z * p.Z;
        }
    }

    private static Vector3D RestSupport(in ShapeDef shape, Vector3D d)
    {
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
            {
                double length = d.Length();
                return length > 0 ? d * (shape.Radius / length) : new Vector3D(shape.Radius, 0, 0);
            }

            case ShapeKind.Box:
            {
                Vector3 h = shape.HalfExtents;
                return new Vector3D(d.X >= 0 ? h.X : -h.X, d.Y >= 0 ? h.Y : -h.Y, d.Z >= 0 ? h.Z : -h.Z);
            }

            case ShapeKind.Cylinder when shape.Sides == 0:
            {
                double x = d.X >= 0 ? shape.HalfLength : -shape.HalfLength;
                double radial = Math.Sqrt(d.Y * d.Y + d.Z * d.Z);
                return radial > 0 ? new Vector3D(x, d.Y * shape.Radius / radial, d.Z * shape.Radius / radial) : new Vector3D(x, 0, 0);
            }

            case ShapeKind.Cylinder:
            {
                // Prism: vertices at (±h, r cos(2πk/n), r sin(2πk/n)) (ShapeDef.Cylinder's documented circumradius).
                double x = d.X >= 0 ? shape.HalfLength : -shape.HalfLength;
                double best = double.NegativeInfinity;
                Vector3D point = default;
                for (int k = 0; k < shape.Sides; k++)
                {
                    double theta = 2.0 * Math.PI * k / shape.Sides;
                    double y = shape.Radius * Math.Cos(theta);
                    double z = shape.Radius * Math.Sin(theta);
                    double v = d.Y * y + d.Z * z;
                    if (v > best)
                    {
                        best = v;
                        point = new Vector3D(x, y, z);
                    }
                }

                return point;
            }

            default:
                return VertexSupport(shape.Hull!.Vertices, d);
        }
    }

    private static Vector3D VertexSupport(ReadOnlySpan<Vector3> vertices, Vector3D d)
    {
        double best = double.NegativeInfinity;
        Vector3D point = default;
        foreach (Vector3 v in vertices)
        {
            var p = new Vector3D(v);
            double dot = Vector3D.Dot(p, d);
            if (dot > best)
            {
                best = dot;
                point = p;
            }
        }

        return point;
    }
}
