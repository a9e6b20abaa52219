using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using Jitter2.Collision.Shapes;
using Jitter2.Dynamics;

namespace CartoonSim.Jitter2;

/// <summary>
/// The CartoonSim rest shape of a Jitter2 rigid body, and Jitter2's static boxes as CartoonSim colliders. A rest shape
/// comes with the rotation that lays it in the Jitter2 body's frame: CartoonSim's cylinder runs along its local x (the
/// principal axis), Jitter2's along its local y.
/// </summary>
public static class JitterShapes
{
    /// <summary>Turns CartoonSim's cylinder axis (local x) onto Jitter2's (local y): 90° about z.</summary>
    public static readonly Quaternion CylinderAxis = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    /// <summary>
    /// The rest shape of <paramref name="body"/>'s one shape (a <see cref="SphereShape"/>, <see cref="BoxShape"/> or
    /// <see cref="CylinderShape"/>) and the rotation from the rest shape's frame to the body's.
    /// </summary>
    /// <exception cref="ArgumentException">The body has no shape, several, or one of another kind: give its rest shape in a <see cref="DrivenBodyDef"/> instead.</exception>
    public static ShapeDef RestShapeOf(RigidBody body, out Quaternion shapeToBody)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (body.Shapes.Count != 1)
        {
            throw new ArgumentException($"body has {body.Shapes.Count} shapes; only a body of one sphere, box or cylinder gives its rest shape (pass a DrivenBodyDef with the shape otherwise).", nameof(body));
        }

        shapeToBody = Quaternion.Identity;
        switch (body.Shapes[0])
        {
            case SphereShape sphere:
                return ShapeDef.Sphere(sphere.Radius);
            case BoxShape box:
                return ShapeDef.Box(box.Size.ToNumerics() * 0.5f);
            case CylinderShape cylinder:
                shapeToBody = CylinderAxis;
                return ShapeDef.Cylinder(cylinder.Radius, cylinder.Height * 0.5f);
            default:
                throw new ArgumentException($"body's shape is a {body.Shapes[0].GetType().Name}; only SphereShape, BoxShape and CylinderShape give a rest shape (pass a DrivenBodyDef with the shape otherwise).", nameof(body));
        }
    }

    /// <summary>The box colliders of a static Jitter2 body made of <see cref="BoxShape"/>s, at its position and orientation.</summary>
    /// <exception cref="ArgumentException">The body is not static, or one of its shapes is not a box.</exception>
    public static ColliderDef[] CollidersOf(RigidBody body)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (body.MotionType != MotionType.Static)
        {
            throw new ArgumentException($"body is {body.MotionType}; only static bodies are mirrored as colliders.", nameof(body));
        }

        var colliders = new ColliderDef[body.Shapes.Count];
        for (int k = 0; k < colliders.Length; k++)
        {
            if (body.Shapes[k] is not BoxShape box)
            {
                throw new ArgumentException($"body's shape {k} is a {body.Shapes[k].GetType().Name}; only BoxShapes are mirrored as colliders.", nameof(body));
            }

            colliders[k] = ColliderDef.Box(body.Position.ToNumerics(), box.Size.ToNumerics() * 0.5f, body.Orientation.ToNumerics());
        }

        return colliders;
    }
}
