using System;

namespace CartoonSim.Rendering;

/// <summary>How <see cref="GlHost"/> should create its window and render target.</summary>
public sealed record GlHostOptions
{
    public string Title { get; init; } = "CartoonSim";

    /// <summary>Size of the window (windowed) or of the offscreen render target (headless).</summary>
    public int Width { get; init; } = 960;

    public int Height { get; init; } = 540;

    /// <summary>
    /// true forces headless (SDL offscreen video driver, hidden window, FBO only);
    /// false forces windowed; null (default) = headless when there is no display.
    /// </summary>
    public bool? Headless { get; init; }

    /// <summary>MSAA samples of the render target; 0 or 1 disables multisampling.</summary>
    public int Samples { get; init; } = 4;

    public bool VSync { get; init; } = true;

    public bool Resizable { get; init; } = true;

    /// <summary>
    /// Builds options from command-line arguments: <c>--headless</c>, <c>--windowed</c>,
    /// <c>--size WxH</c>, <c>--msaa N</c>. Unknown arguments are ignored.
    /// </summary>
    public static GlHostOptions FromArgs(string[] args, GlHostOptions? defaults = null)
    {
        ArgumentNullException.ThrowIfNull(args);
        GlHostOptions o = defaults ?? new GlHostOptions();
        for (int i = 0; i < args.Length; i++)
        {
            string a = args[i];
            if (a == "--headless")
            {
                o = o with { Headless = true };
            }
            else if (a == "--windowed")
            {
                o = o with { Headless = false };
            }
            else if (a == "--size" && i + 1 < args.Length)
            {
                string[] parts = args[++i].Split('x', 'X');
                if (parts.Length == 2
                    && int.TryParse(parts[0], System.Globalization.NumberStyles.Integer, System.Globalization.CultureInfo.InvariantCulture, out int w)
                    && int.TryParse(parts[1], System.Globalization.NumberStyles.Integer, System.Globalization.CultureInfo.InvariantCulture, out int h))
                {
                    o = o with { Width = w, Height = h };
                }
            }
            else if (a == "--msaa" && i + 1 < args.Length
                && int.TryParse(args[++i], System.Globalization.NumberStyles.Integer, System.Globalization.CultureInfo.InvariantCulture, out int s))
            {
                o = o with { Samples = s };
            }
        }

        return o;
    }
}
