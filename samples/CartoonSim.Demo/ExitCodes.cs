namespace CartoonSim.Demo;

/// <summary>Process exit codes of every command.</summary>
public static class ExitCodes
{
    /// <summary>Success.</summary>
    public const int Ok = 0;

    /// <summary>The work failed (an I/O error, an output past its row limit, a failed simulation).</summary>
    public const int Failure = 1;

    /// <summary>Bad command line.</summary>
    public const int Usage = 2;

    /// <summary>The scene file is invalid.</summary>
    public const int BadScene = 3;
}
