using Godot;

namespace CartoonSim.Godot;

/// <summary>
/// (body, <see cref="Node3D"/>) pairs: <see cref="CartoonBinding{TTarget}.Apply"/> sets each node's
/// <see cref="Node3D.Transform"/> (or <see cref="Node3D.GlobalTransform"/>) to its body's interpolated pose.
/// Call it from <c>_Process</c> with <c>(float)Engine.GetPhysicsInterpolationFraction()</c> after stepping in <c>_PhysicsProcess</c>.
/// </summary>
public sealed class CartoonNodes : CartoonBinding<Node3D>
{
    /// <summary>Creates an empty set; <paramref name="global"/> writes <see cref="Node3D.GlobalTransform"/> instead of the parent-relative transform.</summary>
    public CartoonNodes(CartoonWorld world, bool global = false)
        : base(world, global ? static (node, t) => node.GlobalTransform = t : static (node, t) => node.Transform = t)
    {
    }
}
