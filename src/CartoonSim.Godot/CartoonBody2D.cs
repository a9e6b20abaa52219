using System;
using System.Collections.Generic;
using CartoonSim.Shapes;
using Godot;

namespace CartoonSim.Godot;

/// <summary>
/// A cartoon body in the nearest <see cref="CartoonWorld2D"/> ancestor, authored in canvas pixels: created from the
/// node's global position and rotation when it enters the tree, destroyed when it leaves. Its global transform follows
/// the pose (rotation, scale (s, 1/s) along the principal axis, which is the node's local +X), so a child sprite drawn
/// at the body's rest size squashes and stretches with it. Events arrive as signals, in canvas units.
/// Declare <c>[GlobalClass] public partial class MyBody : CartoonBody2D { }</c> in the game.
/// With <see cref="DrivenBy"/> set, Godot's 2D physics moves the body and the node draws the cartoon pose on top of it.
/// </summary>
public partial class CartoonBody2D : Node2D, ICartoonBodyNode
{
    /// <summary>The body hit a collider: contact point (px), unit normal away from the collider (canvas, Y down), normal approach speed (px/s).</summary>
    [Signal]
    public delegate void ImpactEventHandler(Vector2 point, Vector2 normal, float speed);

    /// <summary>The body reached its deepest squash: contact point (px) and normal.</summary>
    [Signal]
    public delegate void MaxSquashEventHandler(Vector2 point, Vector2 normal);

    /// <summary>The body left a collision at <paramref name="speed"/> (px/s).</summary>
    [Signal]
    public delegate void TakeOffEventHandler(float speed);

    /// <summary>The body came to rest.</summary>
    [Signal]
    public delegate void RestEventHandler();

    /// <summary>The body left rest because it was pushed.</summary>
    [Signal]
    public delegate void WakeEventHandler();

    /// <summary>Rest shape kind: a circle (Sphere), a box, a cylinder along local X, or the hull of a polygon.</summary>
    [Export]
    public ShapeKind Shape { get; set; } = ShapeKind.Sphere;

    /// <summary>Circle or cylinder radius (px).</summary>
    [Export(PropertyHint.Range, "0.1,1000,0.1,or_greater")]
    public float Radius { get; set; } = 32f;

    /// <summary>Box half width and half height (px).</summary>
    [Export]
    public Vector2 HalfExtents { get; set; } = new(32f, 32f);

    /// <summary>Cylinder half length along local X (px).</summary>
    [Export(PropertyHint.Range, "0.1,1000,0.1,or_greater")]
    public float HalfLength { get; set; } = 32f;

    /// <summary>Cylinder sides: 0 round, 3..256 an n-sided prism.</summary>
    [Export(PropertyHint.Range, "0,256,1")]
    public int Sides { get; set; }

    /// <summary>Convex polygon points, node-local (px); extruded along the world's Z.</summary>
    [Export]
    public Vector2[] HullPoints { get; set; } = Array.Empty<Vector2>();

    /// <summary>Style; null uses <see cref="CartoonStyle.Default"/>.</summary>
    [Export]
    public CartoonStyleResource? Style { get; set; }

    /// <summary>Velocity the body starts with (px/s, canvas).</summary>
    [Export]
    public Vector2 InitialVelocity { get; set; }

    /// <summary>Stored with the body (<see cref="CartoonWorld.GetUserTag"/>).</summary>
    [Export]
    public int UserTag { get; set; }

    /// <summary>
    /// Driven mode: the Godot physics body this node follows (a <see cref="RigidBody2D"/> elsewhere in the scene, not an
    /// ancestor of this node, with the same collision shape and no sprite of its own). Set before the node enters the
    /// tree, it makes the body a driven body: before every cartoon step the node reports the rigid body's contacts (a new
    /// one is an impact, see <see cref="HostContacts"/>; contact monitoring is switched on) and drives the body with its
    /// global position, linear velocity and rotation (converted with <see cref="PlanarCanvas"/>), and the node draws the
    /// cartoon pose on top. Null (the default): CartoonSim moves the body itself from <see cref="InitialVelocity"/>.
    /// </summary>
    [Export]
    public RigidBody2D? DrivenBy { get; set; }

    /// <summary>Driven mode: the rest shape turns with the rigid body's rotation (<see cref="DrivenBodyDef.FollowOrientation"/>).</summary>
    [Export]
    public bool FollowsHostRotation { get; set; } = true;

    /// <summary>What feeds the driven body from <see cref="DrivenBy"/> (driven mode, while in the tree).</summary>
    public HostContacts? Host { get; private set; }

    /// <summary>The body while the node is in the tree (the null handle otherwise).</summary>
    public BodyId Body { get; private set; }

    /// <summary>The world node the body lives in, while in the tree.</summary>
    public CartoonWorld2D? WorldNode { get; private set; }

    /// <summary>The exported shape fields in world metres, at <paramref name="pixelsPerMetre"/>.</summary>
    public RestShapeParameters ShapeParameters(float pixelsPerMetre) => RestShapeParameters.FromCanvas(
        Shape, Radius, new System.Numerics.Vector2(HalfExtents.X, HalfExtents.Y), HalfLength, Sides,
        Array.ConvertAll(HullPoints, p => new System.Numerics.Vector2(p.X, p.Y)), pixelsPerMetre);

    /// <summary>Creates the body in the nearest <see cref="CartoonWorld2D"/> ancestor.</summary>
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
            GD.PushError($"{Name}: a CartoonBody2D must be a descendant of a CartoonWorld2D.");
            return;
        }

        float ppm = WorldNode.PixelsPerMetre;
        try
        {
            if (DrivenBy is { } host)
            {
                EnterDriven(WorldNode, host, ppm);
            }
            else
            {
                Body = WorldNode.World.CreateBody(new BodyDef
                {
                    Shape = ShapeParameters(ppm).ToShapeDef(),
                    Style = Style?.ToStyle() ?? CartoonStyle.Default,
                    Position = PlanarCanvas.ToWorld(GlobalPosition, ppm),
                    Orientation = PlanarCanvas.ToWorldOrientation(GlobalRotation),
                    Velocity = PlanarCanvas.ToWorld(InitialVelocity, ppm),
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
        CartoonWorld2D? world = FindWorld();
        var warnings = new List<string>(ShapeParameters(world?.PixelsPerMetre ?? 100f).Problems());
        if (Style is not null)
        {
            warnings.AddRange(Style.Parameters.Problems());
        }

        if (world is null)
        {
            warnings.Add("A CartoonBody2D must be a descendant of a CartoonWorld2D.");
        }

        return warnings.ToArray();
    }

    /// <inheritdoc />
    void ICartoonBodyNode.ApplyPose(in BodyPose pose) => GlobalTransform = pose.ToGodotTransform2D(WorldNode?.PixelsPerMetre ?? 100f);

    /// <inheritdoc />
    void ICartoonBodyNode.EmitCartoonSignal(CartoonSignal signal, in CartoonEvent e)
    {
        float ppm = WorldNode?.PixelsPerMetre ?? 100f;
        switch (signal)
        {
            case CartoonSignal.Impact: EmitSignalImpact(PlanarCanvas.ToCanvas(e.Point, ppm), PlanarCanvas.ToCanvas(e.Normal, 1f), e.Speed * ppm); break;
            case CartoonSignal.MaxSquash: EmitSignalMaxSquash(PlanarCanvas.ToCanvas(e.Point, ppm), PlanarCanvas.ToCanvas(e.Normal, 1f)); break;
            case CartoonSignal.TakeOff: EmitSignalTakeOff(e.Speed * ppm); break;
            case CartoonSignal.Rest: EmitSignalRest(); break;
            case CartoonSignal.Wake: EmitSignalWake(); break;
        }
    }

    /// <summary>Creates the driven body from <paramref name="host"/>'s state and hooks the node in before every cartoon step.</summary>
    private void EnterDriven(CartoonWorld2D worldNode, RigidBody2D host, float ppm)
    {
        // A host later in the tree may not have entered it yet: its local transform then stands in until the first step.
        Transform2D pose = host.IsInsideTree() ? host.GlobalTransform : host.Transform;
        host.ContactMonitor = true;
        host.MaxContactsReported = Math.Max(host.MaxContactsReported, 4);
        Body = worldNode.World.CreateDrivenBody(new DrivenBodyDef
        {
            Shape = ShapeParameters(ppm).ToShapeDef(),
            Style = Style?.ToStyle() ?? CartoonStyle.Default,
            Position = PlanarCanvas.ToWorld(pose.Origin, ppm),
            Orientation = PlanarCanvas.ToWorldOrientation(pose.Rotation),
            Velocity = PlanarCanvas.ToWorld(host.LinearVelocity, ppm),
            FollowOrientation = FollowsHostRotation,
            UserTag = UserTag,
        });
        Host = new HostContacts(worldNode.World, Body);
        worldNode.Stage.Stepper.BeforeStep += DriveFromHost;
    }

    /// <summary>Before a cartoon step: the rigid body's contacts, then its motion (Godot has stepped it in the tick before).</summary>
    private void DriveFromHost(CartoonWorld world)
    {
        RigidBody2D? host = DrivenBy;
        if (Host is null || WorldNode is null || host is null || !IsInstanceValid(host) || !host.IsInsideTree())
        {
            return;
        }

        float ppm = WorldNode.PixelsPerMetre;
        try
        {
            PhysicsDirectBodyState2D state = PhysicsServer2D.BodyGetDirectState(host.GetRid());
            for (int k = 0; k < state.GetContactCount(); k++)
            {
                Vector2 normal = state.GetContactLocalNormal(k);                    // away from the other body, canvas axes
                if (!(normal.LengthSquared() > 0.5f))
                {
                    continue; // a degenerate contact has no surface to squash against
                }

                Host.Touch(
                    state.GetContactColliderId(k),
                    PlanarCanvas.ToWorld(state.GetContactLocalPosition(k), ppm),    // global, despite the name
                    PlanarCanvas.ToWorld(normal.Normalized(), 1f),
                    PlanarCanvas.ToWorld(state.GetContactColliderVelocityAtPosition(k), ppm));
            }

            Host.Drive(PlanarCanvas.ToWorld(host.GlobalPosition, ppm), PlanarCanvas.ToWorld(host.LinearVelocity, ppm), PlanarCanvas.ToWorldOrientation(host.GlobalRotation));
        }
        catch (ArgumentException e)
        {
            GD.PushError($"{Name}: {e.Message}");
        }
    }

    private CartoonWorld2D? FindWorld()
    {
        for (Node? n = GetParent(); n is not null; n = n.GetParent())
        {
            if (n is CartoonWorld2D world)
            {
                return world;
            }
        }

        return null;
    }
}
