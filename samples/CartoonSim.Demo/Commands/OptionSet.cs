using System;
using System.Collections.Generic;
using System.Globalization;

namespace CartoonSim.Demo.Commands;

/// <summary>A bad command line; the message says what was wrong.</summary>
public sealed class UsageException(string message) : Exception(message);

/// <summary>Parses <c>--name value</c> options against an allow-list: unknown, repeated and value-less options are errors.</summary>
public sealed class OptionSet
{
    private readonly Dictionary<string, string> _values = new(StringComparer.Ordinal);
    private readonly HashSet<string> _flagsSeen = new(StringComparer.Ordinal);

    /// <summary>Parses <paramref name="args"/>; every option takes exactly one value.</summary>
    /// <exception cref="UsageException">The command line is malformed.</exception>
    public OptionSet(string[] args, params string[] allowed)
        : this(args, Array.Empty<string>(), allowed)
    {
    }

    /// <summary>Parses <paramref name="args"/>: <paramref name="flags"/> take no value, every other option exactly one.</summary>
    /// <exception cref="UsageException">The command line is malformed.</exception>
    public OptionSet(string[] args, string[] flags, params string[] allowed)
    {
        ArgumentNullException.ThrowIfNull(args);
        ArgumentNullException.ThrowIfNull(flags);
        for (int i = 0; i < args.Length; i++)
        {
            string arg = args[i];
            if (!arg.StartsWith("--", StringComparison.Ordinal))
            {
                throw new UsageException($"unexpected argument '{arg}' (options are {string.Join(", ", allowed)}).");
            }

            if (Array.IndexOf(flags, arg) >= 0)
            {
                if (!_flagsSeen.Add(arg))
                {
                    throw new UsageException($"option '{arg}' given twice.");
                }

                continue;
            }

            if (Array.IndexOf(allowed, arg) < 0)
            {
                throw new UsageException($"unknown option '{arg}' (options are {string.Join(", ", allowed)}).");
            }

            if (i + 1 >= args.Length || args[i + 1].StartsWith("--", StringComparison.Ordinal))
            {
                throw new UsageException($"option '{arg}' needs a value.");
            }

            if (!_values.TryAdd(arg, args[++i]))
            {
                throw new UsageException($"option '{arg}' given twice.");
            }
        }
    }

    /// <summary>True when the flag <paramref name="name"/> was given.</summary>
    public bool Flag(string name) => _flagsSeen.Contains(name);

    /// <summary>The value of an optional option, or null.</summary>
    public string? Optional(string name) => _values.TryGetValue(name, out string? v) ? v : null;

    /// <summary>The value of a required option.</summary>
    public string Required(string name) => Optional(name) ?? throw new UsageException($"missing required option '{name}'.");

    /// <summary>A finite number in [min, max], or <paramref name="fallback"/> when absent.</summary>
    public double Number(string name, double fallback, double min, double max)
    {
        string? text = Optional(name);
        if (text is null)
        {
            return fallback;
        }

        if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || !double.IsFinite(value) || value < min || value > max)
        {
            throw new UsageException($"option '{name}' must be a number in [{min.ToString(CultureInfo.InvariantCulture)}, {max.ToString(CultureInfo.InvariantCulture)}]; got '{text}'.");
        }

        return value;
    }

    /// <summary>An integer in [min, max], or <paramref name="fallback"/> when absent.</summary>
    public int Integer(string name, int fallback, int min, int max)
    {
        string? text = Optional(name);
        if (text is null)
        {
            return fallback;
        }

        if (!int.TryParse(text, NumberStyles.Integer, CultureInfo.InvariantCulture, out int value) || value < min || value > max)
        {
            throw new UsageException($"option '{name}' must be an integer in [{min}, {max}]; got '{text}'.");
        }

        return value;
    }
}
