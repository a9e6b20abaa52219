using System;
using System.Collections.Generic;
using CartoonSim.Shapes;
using Godot;

namespace CartoonSim.Godot;

/// <summary>
/// A cartoon body in the nearest <see cref="CartoonWorld3D"/> ancestor: created from the node's global position and
/// rotation when it enters the tree, destroyed when it leaves. Its global transform follows the body's pose
/// (basis = rotation · scale), so children author the rest shape with local +X as the principal (stretch) axis.
/// Events arrive as signals. Declare <c>[GlobalClass] public partial class MyBody : CartoonBody3D { }</c> in the game.
/// With <see cref="DrivenBy"/> set, Godot's physics moves the body and the node draws the cartoon pose on top of it.
/// </summary>
public partial class CartoonBody3D : Node3D, ICartoonBodyNode
{
    /// <summary>The body hit a collider: contact point (m), normal away from the collider, normal approach speed (m/s).</summary>
    [Signal]
    public delegate void ImpactEventHandler(Vector3 point, Vector3 normal, float speed);

    /// <summary>The body reached its deepest squash: contact point and normal.</summary>
    [Signal]
    public delegate void MaxSquashEventHandler(Vector3 point, Vector3 normal);

    /// <summary>The body left a collision at <paramref name="speed"/> (m/s).</summary>
    [Signal]
    public delegate void TakeOffEventHandler(float speed);

    /// <summary>The body came to rest.</summary>
    [Signal]
    public delegate void RestEventHandler();

    /// <summary>The body left rest because it was pushed.</summary>
    [Signal]
    public delegate void WakeEventHandler();

    /// <summary>Rest shape kind (the fields below that it uses are checked in the editor's warnings).</summary>
    [Export]
    public ShapeKind Shape { get; set; } = ShapeKind.Sphere;

    /// <summary>Sphere or cylinder radius (m).</summary>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")]
    public float Radius { get; set; } = 0.5f;

    /// <summary>Box half extents (m).</summary>
    [Export]
    public Vector3 HalfExtents { get; set; } = new(0.5f, 0.5f, 0.5f);

    /// <summary>Cylinder half length along local X (m).</summary>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")]
    public float HalfLength { get; set; } = 0.5f;

    /// <summary>Cylinder sides: 0 round, 3..256 an n-sided prism.</summary>
    [Export(PropertyHint.Range, "0,256,1")]
    public int Sides { get; set; }

    /// <summary>Convex hull points, body-local (m).</summary>
    [Export]
    public Vector3[] HullPoints { get; set; } = Array.Empty<Vector3>();

    /// <summary>Style; null uses <see cref="CartoonStyle.Default"/>.</summary>
    [Export]
    public CartoonStyleResource? Style { get; set; }

    /// <summary>Velocity (m/s) the body starts with.</summary>
    [Export]
    public Vector3 InitialVelocity { get; set; }

    /// <summary>Stored with the body (<see cref="CartoonWorld.GetUserTag"/>).</summary>
    [Export]
    public int UserTag { get; set; }

    /// <summary>
    /// Driven mode: the Godot physics body this node follows (a <see cref="RigidBody3D"/> elsewhere in the scene, not an
    /// ancestor of this node, with the same collision shape and no mesh of its own). Set before the node enters the tree,
    /// it makes the body a driven body: before every cartoon step the node reports the rigid body's contacts (a new one is
    /// an impact, see <see cref="HostContacts"/>; contact monitoring is switched on) and drives the body with its global
    /// position, linear velocity and rotation, and the node draws the cartoon pose on top. Null (the default): CartoonSim
    /// moves the body itself from <see cref="InitialVelocity"/>.
    /// </summary>
    [Export]
    public RigidBody3D? DrivenBy { get; set; }

    /// <summary>Driven mode: the rest shape turns with the rigid body's rotation (<see cref="DrivenBodyDef.FollowOrientation"/>).</summary>
    [Export]
    public bool FollowsHostRotation { get; set; } = true;

    /// <summary>What feeds the driven body from <see cref="DrivenBy"/> (driven mode, while in the tree).</summary>
    public HostContacts? Host { get; private set; }

    /// <summary>The body while the node is in the tree (the null handle otherwise).</summary>
    public BodyId Body { get; private set; }

    /// <summary>The world node the body lives in, while in the tree.</summary>
    public CartoonWorld3D? WorldNode { get; private set; }

    /// <summary>The exported shape fields as core-side parameters (metres).</summary>
    public RestShapeParameters ShapeParameters =>
        new(Shape, Radius, HalfExtents.ToNumerics(), HalfLength, Sides, Array.ConvertAll(HullPoints, p => p.ToNumerics()));

    /// <summary>Creates the body in the nearest <see cref="CartoonWorld3D"/> ancestor.</summary>
    public override void _EnterTree()
    {
        if (Engine.IsEditorHint())
        {
            return; // a [Tool] subclass runs in the editor for its configuration warnings; it never simulates there
        }

        PhysicsInterpolationMode = PhysicsInterpolationModeEnum.Off; // the stage interpolates exactly; Godot must not blend again
        WorldNode = FindWorld();
        if (WorldNode is null)
        {
            GD.PushError($"{Name}: a CartoonBody3D must be a descendant of a CartoonWorld3D.");
            return;
        }

        try
        {
            if (DrivenBy is { } host)
            {
                EnterDriven(WorldNode, host);
            }
            else
            {
                Body = WorldNode.World.CreateBody(new BodyDef
                {
                    Shape = ShapeParameters.ToShapeDef(),
                    Style = Style?.ToStyle() ?? CartoonStyle.Default,
                    Position = GlobalPosition.ToNumerics(),
                    Orientation = GlobalBasis.GetRotationQuaternion().ToNumerics(),
                    Velocity = InitialVelocity.ToNumerics(),
                    UserTag = UserTag,
                });
            }

            WorldNode.Stage.Add(Body, this);
        }
        catch (ArgumentException e)
        {
            GD.PushError($"{Name}: {e.Message}");
            WorldNode = null;
        }
    }

    /// <summary>Destroys the body.</summary>
    public override void _ExitTree()
    {
        if (WorldNode is not null && Host is not null)
        {
            WorldNode.Stage.Stepper.BeforeStep -= DriveFromHost;
            Host = null;
        }

        if (WorldNode is not null && WorldNode.World.IsValid(Body))
        {
            WorldNode.Stage.Remove(Body);
            WorldNode.World.DestroyBody(Body);
        }

        WorldNode = null;
        Body = default;
    }

    /// <summary>The editor's warnings (shown for a <c>[Tool]</c> subclass): shape and style problems, and a missing world ancestor.</summary>
    public override string[] _GetConfigurationWarnings()
    {
        var warnings = new List<string>(ShapeParameters.Problems());
        if (Style is not null)
        {
            warnings.AddRange(Style.Parameters.Problems());
        }

        if (FindWorld() is null)
        {
            warnings.Add("A CartoonBody3D must be a descendant of a CartoonWorld3D.");
        }

        return warnings.ToArray();
    }

    /// <inheritdoc />
    void ICartoonBodyNode.ApplyPose(in BodyPose pose) => GlobalTransform = pose.ToGodotTransform();

    /// <inheritdoc />
    void ICartoonBodyNode.EmitCartoonSignal(CartoonSignal signal, in CartoonEvent e)
    {
        switch (signal)
        {
            case CartoonSignal.Impact: EmitSignalImpact(e.Point.ToGodot(), e.Normal.ToGodot(), e.Speed); break;
            case CartoonSignal.MaxSquash: EmitSignalMaxSquash(e.Point.ToGodot(), e.Normal.ToGodot()); break;
            case CartoonSignal.TakeOff: EmitSignalTakeOff(e.Speed); break;
            case CartoonSignal.Rest: EmitSignalRest(); break;
            case CartoonSignal.Wake: EmitSignalWake(); break;
        }
    }

    /// <summary>Creates the driven body from <paramref name="host"/>'s state and hooks the node in before every cartoon step.</summary>
    private void EnterDriven(CartoonWorld3D worldNode, RigidBody3D host)
    {
        // A host later in the tree may not have entered it yet: its local transform then stands in until the first step.
        Transform3D pose = host.IsInsideTree() ? host.GlobalTransform : host.Transform;
        host.ContactMonitor = true;
        host.MaxContactsReported = Math.Max(host.MaxContactsReported, 4);
        Body = worldNode.World.CreateDrivenBody(new DrivenBodyDef
        {
            Shape = ShapeParameters.ToShapeDef(),
            Style = Style?.ToStyle() ?? CartoonStyle.Default,
            Position = pose.Origin.ToNumerics(),
            Orientation = pose.Basis.GetRotationQuaternion().ToNumerics(),
            Velocity = host.LinearVelocity.ToNumerics(),
            FollowOrientation = FollowsHostRotation,
            UserTag = UserTag,
        });
        Host = new HostContacts(worldNode.World, Body);
        worldNode.Stage.Stepper.BeforeStep += DriveFromHost;
    }

    /// <summary>Before a cartoon step: the rigid body's contacts, then its motion (Godot has stepped it in the tick before).</summary>
    private void DriveFromHost(CartoonWorld world)
    {
        RigidBody3D? host = DrivenBy;
        if (Host is null || host is null || !IsInstanceValid(host) || !host.IsInsideTree())
        {
            return;
        }

        try
        {
            PhysicsDirectBodyState3D state = PhysicsServer3D.BodyGetDirectState(host.GetRid());
            for (int k = 0; k < state.GetContactCount(); k++)
            {
                Vector3 normal = state.GetContactLocalNormal(k);                    // away from the other body
                if (!(normal.LengthSquared() > 0.5f))
                {
                    continue; // a degenerate contact has no surface to squash against
                }

                Host.Touch(
                    state.GetContactColliderId(k),
                    state.GetContactLocalPosition(k).ToNumerics(),                  // global, despite the name
                    normal.Normalized().ToNumerics(),
                    state.GetContactColliderVelocityAtPosition(k).ToNumerics());
            }

            Host.Drive(host.GlobalPosition.ToNumerics(), host.LinearVelocity.ToNumerics(), host.GlobalBasis.GetRotationQuaternion().ToNumerics());
        }
        catch (ArgumentException e)
        {
            GD.PushError($"{Name}: {e.Message}");
        }
    }

    private CartoonWorld3D? FindWorld()
    {
        for (Node? n = GetParent(); n is not null; n = n.GetParent())
        {
            if (n is CartoonWorld3D world)
            {
                return world;
            }
        }

        return null;
    }
}
