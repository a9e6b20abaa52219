namespace CartoonSim.Model;

/// <summary>Which half of a collision interpolation a body is in (paper §3.4, Figure 4).</summary>
public enum SquashPhase : byte
{
    /// <summary>Not in a collision.</summary>
    None = 0,
    /// <summary><c>0 &lt;= t &lt;= t_mid</c>: <c>s = s_in - (s_in - s_mid) sin(w_in t)</c>.</summary>
    Squash = 1,
    /// <summary><c>t_mid &lt; t &lt;= t_out</c>: <c>s = s_out - (s_out - s_mid) cos(w_out (t - t_mid))</c>.</summary>
    Stretch = 2,
}
