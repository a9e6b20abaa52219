namespace CartoonSim;

/// <summary>How the scalar stretch <c>s</c> maps to a scale along the deformation axes.</summary>
public enum DeformationMode : byte
{
    /// <summary>3D, volume preserving: diag(s, 1/sqrt(s), 1/sqrt(s)); det = 1.</summary>
    Volume = 0,
    /// <summary>
    /// 2D games in the world's XY plane, area preserving: diag(s, 1/s) in the plane, 1 along Z.
    /// Bodies should move in the XY plane (z velocity and gravity 0).
    /// </summary>
    Planar = 1,
}
