namespace CartoonSim;

/// <summary>What happened to a body during a step.</summary>
public enum CartoonEventKind : byte
{
    /// <summary>The body hit a collider and entered collision mode (trace name <c>impact</c>).</summary>
    Impact = 0,
    /// <summary>The body reached the maximum squash of a collision (<c>max_squash</c>).</summary>
    MaxSquash = 1,
    /// <summary>The body left a collision back into free space (<c>takeoff</c>).</summary>
    TakeOff = 2,
    /// <summary>The body finished a collision in rest mode (<c>rest</c>).</summary>
    CameToRest = 3,
    /// <summary>The body left rest mode because the game or a moving collider pushed it (<c>wake</c>).</summary>
    WokeUp = 4,
    /// <summary>A second surface was touched during a collision and queued as a pending contact (<c>pending</c>).</summary>
    ContactQueued = 5,
    /// <summary>The body started sliding (or rolling) along a surface (<c>slide</c>).</summary>
    SlideStarted = 6,
    /// <summary>The body stopped sliding: it came to rest, left the surface or hit something (<c>slide_end</c>).</summary>
    SlideEnded = 7,
}
