namespace CartoonSim;

/// <summary>Where a driven body's impacts come from (see <see cref="DrivenBodyDef.ContactSource"/>).</summary>
public enum ContactSource : byte
{
    /// <summary>
    /// The host engine reports them (<see cref="CartoonWorld.ReportImpact(BodyId, System.Numerics.Vector3, System.Numerics.Vector3, System.Numerics.Vector3)"/>,
    /// <see cref="CartoonWorld.ReportContact"/>), typically from its contact callback.
    /// </summary>
    Host = 0,

    /// <summary>
    /// CartoonSim finds them against its own static and kinematic colliders: an impact is a collider the host body
    /// touches while the host turns its velocity away from it. Host reports are rejected for such a body.
    /// </summary>
    Colliders = 1,
}
