namespace CartoonSim.Godot;

/// <summary>What a <see cref="CartoonStage"/> drives: a body node that takes its pose each frame and its events as signals.</summary>
public interface ICartoonBodyNode
{
    /// <summary>Sets the node's transform from the body's interpolated pose.</summary>
    void ApplyPose(in BodyPose pose);

    /// <summary>Emits <paramref name="signal"/> for the world event <paramref name="e"/>.</summary>
    void EmitCartoonSignal(CartoonSignal signal, in CartoonEvent e);
}
