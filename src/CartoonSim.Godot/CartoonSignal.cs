namespace CartoonSim.Godot;

/// <summary>
/// The signals a CartoonSim body node emits. Each is named exactly as its <c>[Signal]</c> delegate on
/// <see cref="CartoonBody3D"/> and <see cref="CartoonBody2D"/> without the <c>EventHandler</c> suffix.
/// </summary>
public enum CartoonSignal
{
    /// <summary>The body hit a collider and started a collision (<see cref="CartoonEventKind.Impact"/>).</summary>
    Impact = 0,
    /// <summary>The body reached the deepest squash of a collision (<see cref="CartoonEventKind.MaxSquash"/>).</summary>
    MaxSquash = 1,
    /// <summary>The body left a collision back into free flight (<see cref="CartoonEventKind.TakeOff"/>).</summary>
    TakeOff = 2,
    /// <summary>The body came to rest at the end of a collision (<see cref="CartoonEventKind.CameToRest"/>).</summary>
    Rest = 3,
    /// <summary>The body left rest because it was pushed (<see cref="CartoonEventKind.WokeUp"/>).</summary>
    Wake = 4,
}
