using System.Numerics;

namespace CartoonSim.Breakout.Game;

/// <summary>Playfield geometry (metres, XY plane, y up). The bottom is open: a ball below <see cref="LostY"/> is lost.</summary>
public static class Field
{
    /// <summary>Inner faces of the side walls are at x = ±HalfWidth.</summary>
    public const float HalfWidth = 6f;

    /// <summary>Inner face of the top wall.</summary>
    public const float Top = 17f;

    /// <summary>Visual thickness of the walls (they are half-spaces in the simulation).</summary>
    public const float WallThickness = 0.5f;

    public const float PaddleY = 1f;

    /// <summary>How far the paddle's centre may go from the middle: it stops a ball's width (and a little) short of the walls, so a ball between its end and a wall is never crushed.</summary>
    public static float PaddleMaxX => HalfWidth - PaddleHalfExtents.X - (2f * BallRadius) - 0.05f;
    public static readonly Vector3 PaddleHalfExtents = new(1.1f, 0.2f, 0.5f);

    /// <summary>Fastest the paddle can move (m/s), for mouse and keyboard alike.</summary>
    public const float PaddleMaxSpeed = 30f;

    /// <summary>Keyboard paddle speed (m/s).</summary>
    public const float PaddleKeySpeed = 15f;

    public const float BallRadius = 0.3f;

    /// <summary>A ball whose centre falls below this height is lost.</summary>
    public const float LostY = -0.6f;

    public const int Columns = 10;
    public const int MaxRows = 8;
    public const float BlockPitchX = 1.15f;
    public const float BlockPitchY = 0.6f;
    public static readonly Vector3 BlockHalfExtents = new(0.52f, 0.22f, 0.5f);

    /// <summary>Centre height of the top block row.</summary>
    public const float TopRowY = 15.2f;

    /// <summary>Largest angle (from straight up) a paddle hit sends the ball, at the paddle's edge.</summary>
    public const float MaxBounceAngleDegrees = 60f;

    /// <summary>Smallest |vy| / speed a ball may travel with: no endless wall-to-wall loops.</summary>
    public const float MinVerticalFraction = 0.3f;

    public const float CapsuleRadius = 0.22f;
    public const float CapsuleHalfLength = 0.35f;
    public const float CapsuleFallSpeed = 4.5f;

    /// <summary>Most balls in play at once; a caught capsule adds up to two.</summary>
    public const int MaxBalls = 8;

    public static float PaddleTop => PaddleY + PaddleHalfExtents.Y;

    public static Vector3 BlockCenter(int row, int column) =>
        new((column - (0.5f * (Columns - 1))) * BlockPitchX, TopRowY - (row * BlockPitchY), 0f);
}
