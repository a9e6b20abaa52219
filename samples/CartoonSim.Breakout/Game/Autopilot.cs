using System;
using System.Numerics;

namespace CartoonSim.Breakout.Game;

/// <summary>
/// Scripted player for headless runs and tests: the paddle goes to where the next ball will reach paddle height
/// (straight-line prediction folded at the side walls and the top wall), offset so the hit sends the ball towards
/// the remaining blocks; it fetches a falling capsule when no ball needs it first, serves after a short wait and
/// restarts a finished game.
/// </summary>
public sealed class Autopilot
{
    private readonly Random _random;
    private float _aim;
    private int _lastHits = -1;

    public Autopilot(int seed = 7) => _random = new Random(seed);

    /// <summary>Seconds the autopilot waits before serving or restarting.</summary>
    public float ServeDelay { get; init; } = 0.4f;

    public float RestartDelay { get; init; } = 2f;

    public BreakoutInput Decide(BreakoutGame game)
    {
        ArgumentNullException.ThrowIfNull(game);
        switch (game.State)
        {
            case GameState.Serving:
                return new BreakoutInput { PaddleTargetX = 0f, LaunchPressed = game.StateTime >= ServeDelay };
            case GameState.Won or GameState.Lost:
                return new BreakoutInput { RestartPressed = game.StateTime >= RestartDelay };
            case GameState.LevelCleared:
                return BreakoutInput.TrackX(0f);
        }

        if (game.Stats.PaddleHits != _lastHits)
        {
            // A new aim after every hit, so the ball does not retrace one path forever.
            _lastHits = game.Stats.PaddleHits;
            _aim = (_random.NextSingle() * 2f) - 1f;
        }

        float bestTime = float.PositiveInfinity, bestX = game.PaddlePosition.X;
        foreach (BodyId ball in game.Balls)
        {
            BodyMotion m = game.World.GetMotion(ball);
            (float t, float x) = PredictArrival(m.Center, m.Velocity);
            if (t < bestTime)
            {
                bestTime = t;
                bestX = x;
            }
        }

        float target = bestX - (AimOffset(game, bestX) * Field.PaddleHalfExtents.X);
        foreach (Capsule c in game.Capsules)
        {
            float t = (c.Position.Y - Field.PaddleTop) / Field.CapsuleFallSpeed;
            float travel = MathF.Abs(c.Position.X - game.PaddlePosition.X) / Field.PaddleMaxSpeed;
            float back = MathF.Abs(c.Position.X - bestX) / Field.PaddleMaxSpeed;
            if (t > 0f && t + back + 0.15f < bestTime && travel < t)
            {
                target = c.Position.X;
                break;
            }
        }

        return BreakoutInput.TrackX(target);
    }

    /// <summary>Time until the ball centre comes down to paddle height and its x then, ignoring blocks.</summary>
    internal static (float Time, float X) PredictArrival(Vector3 position, Vector3 velocity)
    {
        float y0 = Field.PaddleTop + Field.BallRadius;
        float ceiling = Field.Top - Field.BallRadius;
        float vy = velocity.Y;
        float path; // vertical distance travelled until arrival
        if (vy < -1e-3f)
        {
            path = MathF.Max(0f, position.Y - y0);
        }
        else if (vy > 1e-3f)
        {
            path = (ceiling - position.Y) + (ceiling - y0);
        }
        else
        {
            return (float.PositiveInfinity, position.X);
        }

        float t = path / MathF.Abs(vy);
        return (t, Fold(position.X + (velocity.X * t)));
    }

    /// <summary>Reflects an unbounded x into the strip the ball centre can reach between the side walls.</summary>
    internal static float Fold(float x)
    {
        float half = Field.HalfWidth - Field.BallRadius;
        float period = 4f * half;
        float u = ((x + half) % period + period) % period; // 0..period
        return u <= 2f * half ? u - half : (3f * half) - u;
    }

    /// <summary>Which part of the paddle (-1 left edge .. 1 right edge) should meet the ball.</summary>
    private float AimOffset(BreakoutGame game, float arrivalX)
    {
        if (game.Blocks.Count == 0)
        {
            return 0f;
        }

        // Towards the nearest standing block column, plus a random spread.
        float nearest = game.Blocks[0].Center.X;
        foreach (Block b in game.Blocks)
        {
            if (MathF.Abs(b.Center.X - arrivalX) < MathF.Abs(nearest - arrivalX))
            {
                nearest = b.Center.X;
            }
        }

        float towards = Math.Clamp((nearest - arrivalX) / 8f, -0.5f, 0.5f);
        return Math.Clamp(towards + (0.35f * _aim), -0.8f, 0.8f);
    }
}
