namespace CartoonSim.Demo.Commands;

/// <summary>One abnormal step of a <see cref="StepPlan"/>: a step of <paramref name="Dt"/> seconds at simulated time <paramref name="At"/>.</summary>
/// <param name="At">Simulated time (s) the hitch starts at, on the steady step grid nearest to it.</param>
/// <param name="Dt">Length of the hitch step (s).</param>
public readonly record struct Hitch(double At, float Dt);
