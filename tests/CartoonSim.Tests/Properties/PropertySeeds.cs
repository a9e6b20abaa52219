using System;
using System.Threading.Tasks;
using CsCheck;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Runs a property over a fixed, reproducible sequence of CsCheck seeds, so a CI run checks the same worlds every time
/// (a red build names a defect, never a lucky draw). Set <c>CARTOONSIM_EXPLORE=1</c> to draw fresh random seeds instead;
/// the soak console (<c>tests/CartoonSim.Soak</c>) explores for as long as it is given. A failing seed shrinks as usual.
/// </summary>
internal static class PropertySeeds
{
    /// <summary>The seed stream CI walks (changing it changes which worlds are checked).</summary>
    private const ulong Base = 0xC0FFEE_2002UL;

    /// <summary>True when fresh random seeds are wanted (<c>CARTOONSIM_EXPLORE=1</c>).</summary>
    public static bool Explore => Environment.GetEnvironmentVariable("CARTOONSIM_EXPLORE") == "1";

    /// <summary>The k-th fixed seed.</summary>
    public static string Seed(int k) => new PCG((uint)(k + 1), Base).ToString();

    /// <summary>
    /// Fixed seeds that still find an open defect, each listed in docs/reliability.md ("Open defects") with what it shows;
    /// CI skips them (and says so) until the defect is fixed. Exploring runs and the soak still draw such worlds.
    /// </summary>
    public static readonly (string Seed, string Defect)[] OpenDefects =
    [
    ];

    /// <summary>Checks <paramref name="check"/> on <paramref name="count"/> values of <paramref name="gen"/>.</summary>
    public static void Sample<T>(Gen<T> gen, Action<T> check, int count, Func<T, string> print) => Sample(gen, check, count, print, []);

    /// <summary>
    /// Checks <paramref name="check"/> on <paramref name="count"/> values of <paramref name="gen"/>, skipping the fixed seeds
    /// <paramref name="open"/> (this property's own open defects, each listed in docs/reliability.md and replayed by an
    /// explicit test) as well as <see cref="OpenDefects"/>.
    /// </summary>
    public static void Sample<T>(Gen<T> gen, Action<T> check, int count, Func<T, string> print, string[] open)
    {
        if (Explore)
        {
            gen.Sample(check, iter: count, print: print);
            return;
        }

        Parallel.For(0, count, new ParallelOptions { MaxDegreeOfParallelism = Environment.ProcessorCount }, k =>
        {
            string seed = Seed(k);
            if (Array.FindIndex(OpenDefects, d => d.Seed == seed) < 0 && Array.IndexOf(open, seed) < 0)
            {
                gen.Sample(check, seed: seed, iter: 1, threads: 1, print: print);
            }
        });
    }
}
