using System;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>One body of a scene: what <see cref="BodyDef"/> holds, with the shape kept as written (<see cref="SceneShape"/>). Immutable; validated on creation.</summary>
public sealed class SceneBody : IEquatable<SceneBody>
{
    /// <summary>Creates a scene body, validating every value.</summary>
    /// <param name="shape">Rest shape (local x = principal axis).</param>
    /// <param name="position">Initial centre (m).</param>
    /// <param name="velocity">Initial velocity (m/s).</param>
    /// <param name="orientation">Initial orientation, a unit quaternion (length 1 +/- 1e-3; normalised when the body is created).</param>
    /// <param name="style">Style parameters (a constructed <see cref="CartoonStyle"/> or preset).</param>
    /// <param name="userTag">The game's tag for the body.</param>
    /// <exception cref="ArgumentException">A value is invalid; the parameter name is the scene-file field name.</exception>
    public SceneBody(SceneShape shape, Vector3 position, Vector3 velocity, Quaternion orientation, CartoonStyle style, int userTag = 0)
    {
        ArgumentNullException.ThrowIfNull(shape);
        Validate.Finite(position, nameof(position));
        Validate.Finite(velocity, nameof(velocity));
        Validate.UnitQuaternion(orientation, nameof(orientation));
        CartoonStyle.ThrowIfInvalid(style, nameof(style));
        Shape = shape;
        Position = position;
        Velocity = velocity;
        Orientation = orientation;
        Style = style;
        UserTag = userTag;
    }

    /// <summary>Creates a scene body with identity orientation.</summary>
    public SceneBody(SceneShape shape, Vector3 position, Vector3 velocity, CartoonStyle style, int userTag = 0)
        : this(shape, position, velocity, Quaternion.Identity, style, userTag)
    {
    }

    /// <summary>Rest shape.</summary>
    public SceneShape Shape { get; }

    /// <summary>Initial centre (m).</summary>
    public Vector3 Position { get; }

    /// <summary>Initial velocity (m/s).</summary>
    public Vector3 Velocity { get; }

    /// <summary>Initial orientation (as given; the world normalises it).</summary>
    public Quaternion Orientation { get; }

    /// <summary>Style parameters.</summary>
    public CartoonStyle Style { get; }

    /// <summary>The game's tag for the body.</summary>
    public int UserTag { get; }

    /// <summary>Which bodies and colliders the body touches (default <see cref="CollisionFilter.Default"/>: everything).</summary>
    public CollisionFilter Filter { get; init; } = CollisionFilter.Default;

    /// <summary>Mass (kg) for body-body impacts, finite and &gt;= 0; 0 (the default) takes <see cref="Density"/> times the shape's volume.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is negative or not finite.</exception>
    public float Mass
    {
        get => _mass;
        init
        {
            if (!(value >= 0f) || !float.IsFinite(value))
            {
                throw new ArgumentOutOfRangeException("mass", value, $"mass must be finite and >= 0 (0: from the density); got {value}.");
            }

            _mass = value;
        }
    }

    /// <summary>Density (kg/m^3) used when <see cref="Mass"/> is 0, finite and &gt; 0. Default 1.</summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not finite or not positive.</exception>
    public float Density
    {
        get => _density;
        init
        {
            if (!(value > 0f) || !float.IsFinite(value))
            {
                throw new ArgumentOutOfRangeException("density", value, $"density must be finite and > 0; got {value}.");
            }

            _density = value;
        }
    }

    private readonly float _mass;
    private readonly float _density = 1f;

    /// <summary>The core def; builds the hull for hull shapes.</summary>
    public BodyDef ToBodyDef() => new()
    {
        Shape = Shape.ToShapeDef(),
        Position = Position,
        Velocity = Velocity,
        Orientation = Orientation,
        Style = Style,
        Filter = Filter,
        Mass = Mass,
        Density = Density,
        UserTag = UserTag,
    };

    /// <inheritdoc />
    public bool Equals(SceneBody? other) =>
        other is not null && Shape.Equals(other.Shape) && Position == other.Position && Velocity == other.Velocity &&
        Orientation == other.Orientation && Style == other.Style && UserTag == other.UserTag && Filter == other.Filter &&
        Mass.Equals(other.Mass) && Density.Equals(other.Density);

    /// <inheritdoc />
    public override bool Equals(object? obj) => Equals(obj as SceneBody);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Shape, Position, Velocity, Orientation, Style, UserTag);
}
