using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;

namespace CartoonSim.Scenes;

/// <summary>
/// Writes a CSV of a world's events, one row per event (columns: <see cref="Header"/>), in the order the world reports
/// them. Invariant culture, shortest round-trip numbers (the time exactly), <c>\n</c> line endings. Call
/// <see cref="WriteEvents"/> after each <see cref="CartoonWorld.Step(float)"/>. Bodies and colliders are written as
/// their index in the lists given (scene order); events of unlisted bodies are skipped, and the collider column is
/// empty when the event has no collider or an unlisted one; the other column is the other body of a body–body event
/// (empty when none or unlisted).
/// </summary>
public sealed class EventWriter : IDisposable
{
    /// <summary>The header line (without line ending).</summary>
    public const string Header = "time,body,kind,collider,px,py,pz,nx,ny,nz,speed,other";

    /// <summary>The header of events files written before the <c>other</c> column was added (<see cref="EventReader"/> still reads them).</summary>
    public const string HeaderWithoutOther = "time,body,kind,collider,px,py,pz,nx,ny,nz,speed";

    private readonly TextWriter _writer;
    private readonly bool _leaveOpen;
    private readonly Dictionary<BodyId, int> _bodyIndex;
    private readonly Dictionary<ColliderId, int> _colliderIndex;
    private readonly StringBuilder _line = new(192);
    private bool _disposed;

    /// <summary>Starts an events file and writes the header.</summary>
    /// <param name="writer">Destination.</param>
    /// <param name="bodies">Bodies whose events are written; the <c>body</c> column is the index in this list. Handles must be distinct.</param>
    /// <param name="colliders">Colliders named by the <c>collider</c> column (index in this list). Handles must be distinct.</param>
    /// <param name="leaveOpen">When false, disposing disposes <paramref name="writer"/>.</param>
    /// <exception cref="ArgumentException">A handle appears twice.</exception>
    public EventWriter(TextWriter writer, IReadOnlyList<BodyId> bodies, IReadOnlyList<ColliderId> colliders, bool leaveOpen = false)
    {
        ArgumentNullException.ThrowIfNull(writer);
        ArgumentNullException.ThrowIfNull(bodies);
        ArgumentNullException.ThrowIfNull(colliders);
        _bodyIndex = new Dictionary<BodyId, int>(bodies.Count);
        for (int i = 0; i < bodies.Count; i++)
        {
            if (!_bodyIndex.TryAdd(bodies[i], i))
            {
                throw new ArgumentException($"bodies[{i}] ({bodies[i]}) appears twice.", nameof(bodies));
            }
        }

        _colliderIndex = new Dictionary<ColliderId, int>(colliders.Count);
        for (int i = 0; i < colliders.Count; i++)
        {
            if (!_colliderIndex.TryAdd(colliders[i], i))
            {
                throw new ArgumentException($"colliders[{i}] ({colliders[i]}) appears twice.", nameof(colliders));
            }
        }

        _writer = writer;
        _leaveOpen = leaveOpen;
        _writer.Write(Header);
        _writer.Write('\n');
    }

    /// <summary>Starts an events file for every body and collider of <paramref name="instance"/>, in scene order.</summary>
    public EventWriter(TextWriter writer, SceneInstance instance, bool leaveOpen = false)
        : this(writer, (instance ?? throw new ArgumentNullException(nameof(instance))).Bodies, instance.Colliders, leaveOpen)
    {
    }

    /// <summary>Data rows written so far.</summary>
    public long RowCount { get; private set; }

    /// <summary>Writes one row per event of the last step (<see cref="CartoonWorld.Events"/>) whose body is listed.</summary>
    public void WriteEvents(CartoonWorld world)
    {
        ArgumentNullException.ThrowIfNull(world);
        ObjectDisposedException.ThrowIf(_disposed, this);
        foreach (ref readonly CartoonEvent e in world.Events)
        {
            if (!_bodyIndex.TryGetValue(e.Body, out int body))
            {
                continue;
            }

            StringBuilder l = _line.Clear();
            l.Append(e.Time.ToString("R", CultureInfo.InvariantCulture)).Append(',');
            l.Append(body.ToString(CultureInfo.InvariantCulture)).Append(',');
            l.Append(TraceWriter.EventName(e.Kind)).Append(',');
            if (!e.Collider.IsNull && _colliderIndex.TryGetValue(e.Collider, out int collider))
            {
                l.Append(collider.ToString(CultureInfo.InvariantCulture));
            }

            Column(l, e.Point.X);
            Column(l, e.Point.Y);
            Column(l, e.Point.Z);
            Column(l, e.Normal.X);
            Column(l, e.Normal.Y);
            Column(l, e.Normal.Z);
            Column(l, e.Speed);
            l.Append(',');
            if (!e.OtherBody.IsNull && _bodyIndex.TryGetValue(e.OtherBody, out int other))
            {
                l.Append(other.ToString(CultureInfo.InvariantCulture));
            }

            l.Append('\n');
            _writer.Write(l);
            RowCount++;
        }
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

    private static void Column(StringBuilder line, float value) => line.Append(',').Append(value.ToString("R", CultureInfo.InvariantCulture));
}
