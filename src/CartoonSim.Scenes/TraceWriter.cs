using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;

namespace CartoonSim.Scenes;

/// <summary>
/// Writes a CSV trace of a world, one row per body per frame (columns: <see cref="Header"/>). Invariant culture,
/// shortest round-trip numbers, <c>\n</c> line endings. Call <see cref="WriteFrame"/> after each
/// <see cref="CartoonWorld.Step(float)"/>; the event column lists that step's events of the body by
/// <see cref="EventName"/>, joined with <c>;</c>, and the other column the scene index of the other body of each of them
/// (a body–body event), in the same order.
/// </summary>
public sealed class TraceWriter : IDisposable
{
    /// <summary>The header line (without line ending).</summary>
    public const string Header = "time,body,mode,cx,cy,cz,qx,qy,qz,qw,stretch,vx,vy,vz,event,other";

    /// <summary>The header of traces written before the <c>other</c> column was added (<see cref="TraceReader"/> still reads them).</summary>
    public const string HeaderWithoutOther = "time,body,mode,cx,cy,cz,qx,qy,qz,qw,stretch,vx,vy,vz,event";

    private readonly TextWriter _writer;
    private readonly bool _leaveOpen;
    private readonly BodyId[] _bodies;
    private readonly Dictionary<BodyId, int> _rowOf;
    private readonly StringBuilder[] _events;
    private readonly StringBuilder[] _others;
    private readonly bool[] _hasOther;
    private readonly StringBuilder _line = new(256);
    private bool _disposed;

    /// <summary>Starts a trace of <paramref name="bodies"/> (the <c>body</c> column is the index in this list) and writes the header.</summary>
    /// <param name="writer">Destination.</param>
    /// <param name="bodies">Bodies to trace, in row order; handles must be distinct.</param>
    /// <param name="leaveOpen">When false, disposing the trace disposes <paramref name="writer"/>.</param>
    public TraceWriter(TextWriter writer, IReadOnlyList<BodyId> bodies, bool leaveOpen = false)
    {
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentNullException.ThrowIfNull(bodies);
        _writer = writer;
        _leaveOpen = leaveOpen;
        _bodies = [.. bodies];
        _rowOf = new Dictionary<BodyId, int>(_bodies.Length);
        _events = new StringBuilder[_bodies.Length];
        _others = new StringBuilder[_bodies.Length];
        _hasOther = new bool[_bodies.Length];
        for (int i = 0; i < _bodies.Length; i++)
        {
            if (!_rowOf.TryAdd(_bodies[i], i))
            {
                throw new ArgumentException($"bodies[{i}] ({_bodies[i]}) appears twice.", nameof(bodies));
            }

            _events[i] = new StringBuilder();
            _others[i] = new StringBuilder();
        }

        _writer.Write(Header);
        _writer.Write('\n');
    }

    /// <summary>Frames written so far.</summary>
    public long FrameCount { get; private set; }

    /// <summary>Data rows written so far (bodies destroyed before a frame get no row in it).</summary>
    public long RowCount { get; private set; }

    /// <summary>The trace name of a mode: <c>free</c>, <c>collision</c>, <c>rest</c> or <c>slide</c>.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="mode"/> is not a defined mode.</exception>
    public static string ModeName(BodyMode mode) => mode switch
    {
        BodyMode.FreeSpace => "free",
        BodyMode.Collision => "collision",
        BodyMode.Rest => "rest",
        BodyMode.Slide => "slide",
        _ => throw new ArgumentOutOfRangeException(nameof(mode), mode, "mode must be FreeSpace, Collision, Rest or Slide."),
    };

    /// <summary>The trace name of an event: impact, max_squash, takeoff, rest, wake, pending, slide or slide_end.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="kind"/> is not a defined event kind.</exception>
    public static string EventName(CartoonEventKind kind) => kind switch
    {
        CartoonEventKind.Impact => "impact",
        CartoonEventKind.MaxSquash => "max_squash",
        CartoonEventKind.TakeOff => "takeoff",
        CartoonEventKind.CameToRest => "rest",
        CartoonEventKind.WokeUp => "wake",
        CartoonEventKind.ContactQueued => "pending",
        CartoonEventKind.SlideStarted => "slide",
        CartoonEventKind.SlideEnded => "slide_end",
        _ => throw new ArgumentOutOfRangeException(nameof(kind), kind, "kind must be a defined CartoonEventKind (Impact ... SlideEnded)."),
    };

    /// <summary>Writes one row per traced live body: its pose and velocity at <see cref="CartoonWorld.Time"/> and its events of the last step.</summary>
    public void WriteFrame(CartoonWorld world)
    {
        ArgumentNullException.ThrowIfNull(world);
        ObjectDisposedException.ThrowIf(_disposed, this);
        for (int i = 0; i < _events.Length; i++)
        {
            _events[i].Clear();
            _others[i].Clear();
            _hasOther[i] = false;
        }

        foreach (ref readonly CartoonEvent e in world.Events)
        {
            if (_rowOf.TryGetValue(e.Body, out int row))
            {
                StringBuilder names = _events[row], others = _others[row];
                if (names.Length > 0)
                {
                    names.Append(';');
                    others.Append(';');
                }

                names.Append(EventName(e.Kind));

                // One entry per event, so the n-th other body belongs to the n-th event; empty for a collider's event
                // or an untraced body.
                if (!e.OtherBody.IsNull && _rowOf.TryGetValue(e.OtherBody, out int other))
                {
                    others.Append(other.ToString(CultureInfo.InvariantCulture));
                    _hasOther[row] = true;
                }
            }
        }

        string time = world.Time.ToString("R", CultureInfo.InvariantCulture);
        for (int i = 0; i < _bodies.Length; i++)
        {
            BodyId id = _bodies[i];
            if (!world.IsValid(id))
            {
                continue;
            }

            BodyPose pose = world.GetPose(id);
            BodyMotion motion = world.GetMotion(id);
            StringBuilder l = _line.Clear();
            l.Append(time).Append(',').Append(i.ToString(CultureInfo.InvariantCulture)).Append(',').Append(ModeName(pose.Mode));
            Column(l, pose.Center.X);
            Column(l, pose.Center.Y);
            Column(l, pose.Center.Z);
            Column(l, pose.Orientation.X);
            Column(l, pose.Orientation.Y);
            Column(l, pose.Orientation.Z);
            Column(l, pose.Orientation.W);
            Column(l, pose.Stretch);
            Column(l, motion.Velocity.X);
            Column(l, motion.Velocity.Y);
            Column(l, motion.Velocity.Z);
            l.Append(',').Append(_events[i]).Append(',');
            if (_hasOther[i])
            {
                l.Append(_others[i]); // empty when no event of the row names another body
            }

            l.Append('\n');
            _writer.Write(l);
            RowCount++;
        }

        FrameCount++;
    }

    /// <summary>Flushes the underlying writer.</summary>
    public void Flush() => _writer.Flush();

    /// <summary>Flushes, and disposes the writer unless created with <c>leaveOpen</c>.</summary>
    public void Dispose()
    {
        if (_disposed)
        {
            return;
        }

        _disposed = true;
        _writer.Flush();
        if (!_leaveOpen)
        {
            _writer.Dispose();
        }
    }

    /// <summary>Appends a comma and the shortest text that parses back to the same float.</summary>
    private static void Column(StringBuilder line, float value) => line.Append(',').Append(value.ToString("R", CultureInfo.InvariantCulture));
}
