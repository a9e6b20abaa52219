using System;
using System.Numerics;
using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks.Floor;

/// <summary>
/// The free-flight floor as an array of structs stepped one body at a time by the scalar
/// <see cref="FreeFlightBody.Advance"/>: the second reference beside <see cref="FreeFlightSoA"/>, what the same work
/// costs without SIMD and with every body's state in one 112-byte record.
/// </summary>
public sealed class FreeFlightAoS
{
    private readonly FreeFlightBody[] _bodies;
    private readonly FreeFlightGravity _gravity;
    private readonly SceneDef _scene;

    /// <summary>The bodies of <paramref name="scene"/> as a new world would create them at time 0; the scene's colliders are ignored.</summary>
    public FreeFlightAoS(SceneDef scene)
    {
        ArgumentNullException.ThrowIfNull(scene);
        _gravity = new FreeFlightGravity(scene.Gravity);
        _scene = scene;
        _bodies = new FreeFlightBody[scene.Bodies.Count];
        for (int i = 0; i < _bodies.Length; i++)
        {
            _bodies[i] = FreeFlightBody.FromScene(scene.Bodies[i], 0.0);
        }
    }

    /// <summary>Number of bodies.</summary>
    public int Count => _bodies.Length;

    /// <summary>World time (s) at the end of the last step.</summary>
    public double Time { get; private set; }

    /// <summary>Body <paramref name="index"/>'s state.</summary>
    public ref readonly FreeFlightBody this[int index] => ref _bodies[index];

    /// <summary>Puts every body back at its scene start (position, velocity, orientation) at the current time, as a new world would create it now.</summary>
    public void Restart()
    {
        for (int i = 0; i < _bodies.Length; i++)
        {
            _bodies[i] = FreeFlightBody.FromScene(_scene.Bodies[i], Time);
        }
    }

    /// <summary>Advances every body by <paramref name="dt"/> seconds. Allocates nothing.</summary>
    public void Step(float dt)
    {
        double end = Time + dt;
        FreeFlightGravity gravity = _gravity;
        FreeFlightBody[] bodies = _bodies;
        for (int i = 0; i < bodies.Length; i++)
        {
            bodies[i].Advance(end, gravity);
        }

        Time = end;
    }
}
