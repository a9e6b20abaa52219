using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Breakout.Game;

/// <summary>
/// Rewind (Backspace): a ring of moments, one every <see cref="MomentInterval"/> s of play, each the world's snapshot
/// (docs/snapshot-format.md) beside the game's own state — what the world does not know: balls, blocks, capsules, pops,
/// the paddle, score, lives, state, clocks, counters and how many random numbers were drawn. Rewinding restores the moment
/// <see cref="RewindSeconds"/> back (or the oldest kept) into the same world, so the game goes on exactly as it went from
/// there. Moments are kept within a level: a new level (a new world) starts the ring anew. Once the ring is full nothing
/// is allocated.
/// </summary>
public sealed partial class BreakoutGame
{
    /// <summary>How far back one rewind goes (s of play).</summary>
    public const double RewindSeconds = 3.0;

    /// <summary>Game time between two kept moments (s).</summary>
    public const double MomentInterval = 0.1;

    private const int MomentCount = (int)(RewindSeconds / MomentInterval) + 2;

    private readonly Moment[] _moments = CreateMoments();
    private int _momentNext;
    private int _momentCount;
    private double _nextMomentTime;

    /// <summary>Moments kept for rewinding (tests).</summary>
    public int MomentsKept => _momentCount;

    /// <summary>Game time of the oldest kept moment (NaN when none).</summary>
    public double OldestMomentTime => _momentCount == 0 ? double.NaN : _moments[(_momentNext - _momentCount + MomentCount) % MomentCount].Time;

    /// <summary>
    /// Goes back to the newest kept moment at least <paramref name="seconds"/> before now, or to the oldest kept; false
    /// (nothing changes) when no moment is kept. The later moments are dropped.
    /// </summary>
    public bool Rewind(double seconds)
    {
        if (_momentCount == 0)
        {
            return false;
        }

        int steps = 1;
        int index = (_momentNext - 1 + MomentCount) % MomentCount;
        while (steps < _momentCount && _moments[index].Time > Time - seconds)
        {
            index = (index - 1 + MomentCount) % MomentCount;
            steps++;
        }

        Moment m = _moments[index];
        World.Restore(m.World.AsSpan(0, m.WorldLength));
        State = m.State;
        Paused = false;
        Score = m.Score;
        Lives = m.Lives;
        Time = m.Time;
        StateTime = m.StateTime;
        _paddle = m.Paddle;
        _paddleX = m.PaddleX;
        PaddleVelocityX = m.PaddleVelocityX;
        ServingAfterLostBall = m.ServingAfterLostBall;
        Stats.BlocksBroken = m.BlocksBroken;
        Stats.PaddleHits = m.PaddleHits;
        Stats.BallsLost = m.BallsLost;
        Stats.CapsulesCaught = m.CapsulesCaught;
        Stats.BallsAdded = m.BallsAdded;
        Stats.BallHits = m.BallHits;
        Copy(m.Balls, _balls);
        Copy(m.Blocks, _blocks);
        Copy(m.Capsules, _capsules);
        Copy(m.Pops, _pops);
        _random = new Random(Settings.Seed);
        _randomDraws = 0;
        while (_randomDraws < m.RandomDraws)
        {
            NextRandom(2);
        }

        // The restored moment is the newest kept; it is captured again by the next tick.
        _momentCount -= steps;
        _momentNext = index;
        _nextMomentTime = Time;
        return true;
    }

    private int NextRandom(int max)
    {
        _randomDraws++;
        return _random.Next(max);
    }

    private float NextRandomSingle()
    {
        _randomDraws++;
        return _random.NextSingle();
    }

    /// <summary>Keeps the state at the start of a tick when a moment is due.</summary>
    private void CaptureMoment()
    {
        if (Time < _nextMomentTime)
        {
            return;
        }

        _nextMomentTime = Time + MomentInterval;
        Moment m = _moments[_momentNext];
        int size = World.GetSnapshotSize();
        if (m.World.Length < size)
        {
            m.World = new byte[size * 2];
        }

        m.WorldLength = World.WriteSnapshot(m.World);
        m.State = State;
        m.Score = Score;
        m.Lives = Lives;
        m.Time = Time;
        m.StateTime = StateTime;
        m.Paddle = _paddle;
        m.PaddleX = _paddleX;
        m.PaddleVelocityX = PaddleVelocityX;
        m.ServingAfterLostBall = ServingAfterLostBall;
        m.BlocksBroken = Stats.BlocksBroken;
        m.PaddleHits = Stats.PaddleHits;
        m.BallsLost = Stats.BallsLost;
        m.CapsulesCaught = Stats.CapsulesCaught;
        m.BallsAdded = Stats.BallsAdded;
        m.BallHits = Stats.BallHits;
        m.RandomDraws = _randomDraws;
        Copy(_balls, m.Balls);
        Copy(_blocks, m.Blocks);
        Copy(_capsules, m.Capsules);
        Copy(_pops, m.Pops);
        _momentNext = (_momentNext + 1) % MomentCount;
        _momentCount = Math.Min(_momentCount + 1, MomentCount);
    }

    private void ClearMoments()
    {
        _momentCount = 0;
        _momentNext = 0;
        _nextMomentTime = double.NegativeInfinity;
    }

    private static void Copy<T>(List<T> from, List<T> to)
    {
        to.Clear();
        to.AddRange(from);
    }

    private static Moment[] CreateMoments()
    {
        var moments = new Moment[MomentCount];
        for (int k = 0; k < moments.Length; k++)
        {
            moments[k] = new Moment();
        }

        return moments;
    }

    /// <summary>One kept moment: the world's snapshot and the game's state beside it.</summary>
    private sealed class Moment
    {
        public byte[] World = Array.Empty<byte>();
        public int WorldLength;
        public GameState State;
        public int Score;
        public int Lives;
        public double Time;
        public float StateTime;
        public ColliderId Paddle;
        public float PaddleX;
        public float PaddleVelocityX;
        public bool ServingAfterLostBall;
        public int BlocksBroken;
        public int PaddleHits;
        public int BallsLost;
        public int CapsulesCaught;
        public int BallsAdded;
        public int BallHits;
        public int RandomDraws;
        public readonly List<BodyId> Balls = new();
        public readonly List<Block> Blocks = new();
        public readonly List<Capsule> Capsules = new();
        public readonly List<BlockPop> Pops = new();
    }
}
