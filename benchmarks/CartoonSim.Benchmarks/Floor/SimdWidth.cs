namespace CartoonSim.Benchmarks.Floor;

/// <summary>Which vector width <see cref="FreeFlightSoA"/> steps with.</summary>
public enum SimdWidth
{
    /// <summary><see cref="Vector512"/> when <c>Vector512.IsHardwareAccelerated</c>, else <see cref="Vector256"/> (the benchmark's choice).</summary>
    Auto,

    /// <summary>16 floats / 8 doubles per vector, then a scalar tail.</summary>
    Vector512,

    /// <summary>8 floats / 4 doubles per vector, then a scalar tail.</summary>
    Vector256,

    /// <summary>No vectors: every body through the scalar code (the tail path on its own).</summary>
    Scalar,
}
