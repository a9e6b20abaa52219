using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Threading;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A world of cartoon bodies (paper §3): each body is in free space, in a collision, or at rest, and is stepped
/// against static and kinematic colliders with exact time of impact. Bodies and colliders are addressed by
/// generation-checked handles; their data lives in arrays and <see cref="Step(float)"/> allocates nothing.
/// Not thread-safe: call it from one thread.
/// </summary>
// No zeroing of locals on entry: the per-body methods carry hundreds of bytes of struct locals (trajectories, poses,
// pairs) that the JIT zeroed before every early return; C# assigns every local before it is read, the stackalloc'd
// spans (the pending push's) are read only up to what was written, and padding bytes never reach a snapshot or a
// hash unmasked (PaddingMask).
[SkipLocalsInit]
public sealed partial class CartoonWorld
{
    /// <summary>Largest accepted speed (m/s) of a body or a kinematic collider; larger values are rejected, never stored.</summary>
    public const float MaxSpeed = 1e5f;

    /// <summary>Largest accepted angular speed (rad/s) of a kinematic collider.</summary>
    public const float MaxAngularSpeed = 1e4f;

    /// <summary>Largest accepted gravity magnitude (m/s²).</summary>
    public const float MaxGravity = 1e4f;

    /// <summary>Largest accepted absolute coordinate (m) of a position given to the world; every guarantee holds within ±100 km.</summary>
    public const float MaxCoordinate = 1e7f;

    /// <summary>Largest capacity a <see cref="WorldDef"/> may reserve up front (the world still grows past it on demand).</summary>
    public const int MaxInitialCapacity = 1 << 20;

    private static int s_worldIds;

    private readonly DeformationMode _deformation;
    private readonly int _maxEventsPerBodyPerStep;

    // Whether cartoon bodies collide with each other (WorldDef.BodyContacts); state, so a snapshot carries it.
    private bool _bodyContacts;
    private int _worldId;
    private Vector3 _gravity;
    private double _time;
    private double _previousTime;
    private long _stepCount;

    /// <summary>Creates an empty world.</summary>
    /// <exception cref="ArgumentException">A def value is non-finite or out of range.</exception>
    public CartoonWorld(in WorldDef def)
    {
        ValidateGravity(def.Gravity, def.Deformation, "def.Gravity");
        if (def.Deformation != DeformationMode.Volume && def.Deformation != DeformationMode.Planar)
        {
            throw new ArgumentOutOfRangeException("def.Deformation", def.Deformation, "def.Deformation must be Volume or Planar.");
        }

        CheckCapacity(def.BodyCapacity, "def.BodyCapacity");
        CheckCapacity(def.ColliderCapacity, "def.ColliderCapacity");
        CheckCapacity(def.EventCapacity, "def.EventCapacity");
        if (def.MaxEventsPerBodyPerStep < 1 || def.MaxEventsPerBodyPerStep > 100_000)
        {
            throw new ArgumentOutOfRangeException("def.MaxEventsPerBodyPerStep", def.MaxEventsPerBodyPerStep, "def.MaxEventsPerBodyPerStep must be in [1, 100000].");
        }

        if (def.WorkerCount < 1 || def.WorkerCount > 64)
        {
            throw new ArgumentOutOfRangeException("def.WorkerCount", def.WorkerCount, "def.WorkerCount must be in [1, 64].");
        }

        _worldId = Interlocked.Increment(ref s_worldIds);
        _gravity = def.Gravity;
        _deformation = def.Deformation;
        _maxEventsPerBodyPerStep = def.MaxEventsPerBodyPerStep;
        _bodyContacts = def.BodyContacts;
        AllocateBodies(Math.Max(1, def.BodyCapacity));
        AllocateColliders(Math.Max(1, def.ColliderCapacity));
        _events = new CartoonEvent[Math.Max(1, def.EventCapacity)];
        _lanes = new StepLane[def.WorkerCount];
        for (int l = 0; l < _lanes.Length; l++)
        {
            _lanes[l] = new StepLane(l, l == 0 ? def.EventCapacity : def.EventCapacity / def.WorkerCount + 16);
        }

        if (_lanes.Length > 1)
        {
            // The stepping thread's wait for the other lanes creates the event's lock object the first time it really
            // blocks (a machine busy enough that spinning ran out), which would allocate inside a Step: create it now.
            _lanesDone.Reset(1);
            _lanesDone.Wait(1);
            _lanesDone.Reset(0);
        }
    }

    private readonly StepLane[] _lanes;
    private readonly CountdownEvent _lanesDone = new(0);

    /// <summary>Threads a step may use (from <see cref="WorldDef.WorkerCount"/>); small worlds use one whatever this is.</summary>
    public int WorkerCount => _lanes.Length;

    /// <summary>Creates an empty world with the default def (earth gravity along -Y, 3D).</summary>
    public CartoonWorld()
        : this(new WorldDef())
    {
    }

    /// <summary>Gravity (m/s², magnitude up to <see cref="MaxGravity"/>). Changing it re-bases every free-flying body at the current time; a running collision holds its centre level by the gravity of its impact until it ends.</summary>
    public Vector3 Gravity
    {
        get => _gravity;
        set
        {
            ThrowIfStepping(nameof(Gravity));
            NoteReachChange();
            ValidateGravity(value, _deformation, nameof(value));
            _gravity = value;
            for (int i = 0; i < _bodyHighWater; i++)
            {
                if (_bodySlots[i].Alive && _body[i].Mode == BodyMode.FreeSpace && !IsDrivenIndex(i))
                {
                    // A slow body now falls along another line: it turns onto it now, not in mid-flight.
                    RebaseFree(i, _time);
                    AlignForStart(i);
                    _body[i].Flags |= BodyFlags.Depenetrate;
                }
            }
        }
    }

    /// <summary>Optional hook called at each bounce inside <see cref="Step(float)"/> to change its outgoing velocity (null: none).</summary>
    public IImpactResponse? ImpactResponse { get; set; }

    /// <summary>How stretch maps to scale in this world (3D volume or 2D area preserving).</summary>
    public DeformationMode Deformation => _deformation;

    /// <summary>True when cartoon bodies collide with each other (<see cref="WorldDef.BodyContacts"/>).</summary>
    public bool BodyContacts => _bodyContacts;

    /// <summary>World time (s): the sum of every step's dt, kept in double so hours of play lose nothing.</summary>
    public double Time => _time;

    /// <summary>World time at the start of the last step (equal to <see cref="Time"/> before the first step).</summary>
    public double PreviousTime => _previousTime;

    /// <summary>Number of completed steps.</summary>
    public long StepCount => _stepCount;

    /// <summary>Rejects calls that change the world's structure or motion while a step is running (from an <see cref="IImpactResponse"/>).</summary>
    private void ThrowIfStepping(string operation)
    {
        if (_stepping)
        {
            throw new InvalidOperationException($"{operation} cannot be called while Step is running (from IImpactResponse.OnImpact); call it after Step returns.");
        }
    }

    private bool _stepping;

    private static void CheckCapacity(int value, string name)
    {
        if (value < 0 || value > MaxInitialCapacity)
        {
            throw new ArgumentOutOfRangeException(name, value, $"{name} must be in [0, {MaxInitialCapacity}] (the world grows past it on demand).");
        }
    }

    private static void ValidateGravity(Vector3 gravity, DeformationMode mode, string name)
    {
        Validate.Finite(gravity, name);
        if (!(gravity.Length() <= MaxGravity))
        {
            throw new ArgumentOutOfRangeException(name, gravity, $"{name} must have a magnitude of at most {MaxGravity} m/s²; got {gravity.Length()}.");
        }

        if (mode == DeformationMode.Planar && gravity.Z != 0f)
        {
            throw new ArgumentOutOfRangeException(name, gravity, $"{name} must lie in the XY plane (Z = 0) for Planar deformation.");
        }
    }
}
