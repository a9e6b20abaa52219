using System.Numerics;
using CartoonSim.Model;

namespace CartoonSim;

/// <summary>What a renderer needs for one body at one instant.</summary>
public readonly struct BodyPose
{
    internal BodyPose(Vector3 center, Quaternion orientation, float stretch, BodyMode mode, DeformationMode deformation)
    {
        Center = center;
        Orientation = orientation;
        Stretch = stretch;
        Mode = mode;
        Deformation = deformation;
        ShapeRotation = Quaternion.Identity;
    }

    internal BodyPose(Vector3 center, Quaternion orientation, float stretch, BodyMode mode, DeformationMode deformation, Quaternion shapeRotation)
        : this(center, orientation, stretch, mode, deformation)
    {
        ShapeRotation = shapeRotation;
    }

    /// <summary>Centre (m).</summary>
    public Vector3 Center { get; }

    /// <summary>Orientation of the deformation frame (local x = principal axis).</summary>
    public Quaternion Orientation { get; }

    /// <summary>Scalar stretch <c>s</c> along the principal axis (&gt; 1 stretched, &lt; 1 squashed).</summary>
    public float Stretch { get; }

    /// <summary>Mode at this instant.</summary>
    public BodyMode Mode { get; }

    /// <summary>How <see cref="Stretch"/> maps to a scale.</summary>
    public DeformationMode Deformation { get; }

    /// <summary>The scale along the deformation axes.</summary>
    public Vector3 Scale => Model.Stretch.Scale(Stretch, Deformation);

    /// <summary>
    /// Rotation of the rest shape inside the deformation frame, applied before the scale: identity for every body except
    /// a driven body that follows its host's orientation (<see cref="DrivenBodyDef.FollowOrientation"/>), whose rest shape
    /// keeps the host's rotation while the stretch runs along the deformation frame.
    /// </summary>
    public Quaternion ShapeRotation { get; }

    /// <summary>The principal axis in world space (local x).</summary>
    public Vector3 PrincipalAxis => Vector3.Transform(Vector3.UnitX, Orientation);

    /// <summary>
    /// The render transform for rest-shape vertices: (shape rotation,) scale, then rotate, then translate. System.Numerics is
    /// row-vector, so this is <c>CreateScale(scale) * CreateFromQuaternion(q) * CreateTranslation(c)</c>, preceded by
    /// <c>CreateFromQuaternion(ShapeRotation)</c> when that is not the identity; use <c>Vector3.Transform(v, m)</c>.
    /// </summary>
    public Matrix4x4 Matrix => ShapeRotation.IsIdentity
        ? Matrix4x4.CreateScale(Scale) * Matrix4x4.CreateFromQuaternion(Orientation) * Matrix4x4.CreateTranslation(Center)
        : Matrix4x4.CreateFromQuaternion(ShapeRotation) * Matrix4x4.CreateScale(Scale) * Matrix4x4.CreateFromQuaternion(Orientation) * Matrix4x4.CreateTranslation(Center);
}
