using System;
using System.Collections.Generic;

namespace CartoonSim.Breakout.Game;

/// <summary>
/// A block layout: rows top first, one character per column: '#' block, '*' block that drops a multi-ball
/// capsule, '.' empty. Rows may be shorter than <see cref="Field.Columns"/> (the rest is empty).
/// </summary>
public sealed class Level
{
    public Level(string name, float ballSpeed, params string[] rows)
    {
        ArgumentNullException.ThrowIfNull(rows);
        if (rows.Length == 0 || rows.Length > Field.MaxRows)
        {
            throw new ArgumentException($"a level has 1..{Field.MaxRows} rows, got {rows.Length}", nameof(rows));
        }

        foreach (string row in rows)
        {
            if (row.Length > Field.Columns || row.AsSpan().IndexOfAnyExcept("#*.") >= 0)
            {
                throw new ArgumentException($"row \"{row}\": at most {Field.Columns} of '#', '*', '.'", nameof(rows));
            }
        }

        Name = name;
        BallSpeed = ballSpeed;
        Rows = rows;
    }

    public string Name { get; }

    /// <summary>Speed every ball keeps in this level (m/s).</summary>
    public float BallSpeed { get; }

    public IReadOnlyList<string> Rows { get; }

    /// <summary>The three levels of the game, each a little faster.</summary>
    public static IReadOnlyList<Level> Campaign { get; } =
    [
        new Level("Warm-up", 10f,
            "##########",
            "###*##*###",
            "##########",
            "#*######*#"),
        new Level("Pyramid", 11f,
            "....##....",
            "...####...",
            "..##*###..",
            ".########.",
            "###*##*###",
            "##########"),
        new Level("Checkers", 12f,
            "#.#.#*#.#.",
            ".#.#.#.#.#",
            "#*#.#.#.*#",
            ".#.#*#.#.#",
            "#.#.#.#.#.",
            "##########"),
    ];
}
