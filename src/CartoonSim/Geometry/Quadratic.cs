using System;

namespace CartoonSim.Geometry;

/// <summary>Roots of a u² + b u + c = 0, computed without cancellation (a tiny a beside b keeps the linear root exact).</summary>
internal static class Quadratic
{
    /// <summary>The smallest root u &gt; 0 of a u² + b u + c = 0, or +inf when there is none.</summary>
    public static double FirstPositiveRoot(double a, double b, double c)
    {
        if (a == 0.0)
        {
            double linear = b != 0.0 ? -c / b : double.PositiveInfinity;
            return linear > 0.0 ? linear : double.PositiveInfinity;
        }

        double disc = b * b - 4.0 * a * c;
        if (disc < 0.0)
        {
            return double.PositiveInfinity;
        }

        // q = -(b + sign(b) sqrt(disc)) / 2 never subtracts nearly equal numbers; the roots are q / a and c / q.
        double sq = Math.Sqrt(disc);
        double q = -0.5 * (b + (b < 0.0 ? -sq : sq));
        double r1 = q / a;
        double r2 = q != 0.0 ? c / q : double.PositiveInfinity;
        double first = double.PositiveInfinity;
        if (r1 > 0.0)
        {
            first = r1;
        }

        if (r2 > 0.0 && r2 < first)
        {
            first = r2;
        }

        return first;
    }
}
