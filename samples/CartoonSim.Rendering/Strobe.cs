using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Rendering;

/// <summary>How older strobe poses are faded.</summary>
public enum StrobeFade
{
    /// <summary>Older poses are drawn translucent (alpha ramps from <see cref="Strobe.OldestOpacity"/> to 1).</summary>
    Alpha,

    /// <summary>Older poses stay opaque but their colour (and outline) is blended towards <see cref="Strobe.FadeColour"/>.</summary>
    Lighten,
}

/// <summary>One body pose recorded for a strobe image.</summary>
public readonly record struct StrobePose(Mesh Mesh, Matrix4x4 World, Vector3 Colour);

/// <summary>
/// Time-lapse ("strobe") composite like the paper's figures: keeps the last <see cref="Capacity"/> snapshots
/// (each one or several body poses) and draws them all into one frame, older ones fainter.
/// </summary>
public sealed class Strobe
{
    private readonly List<StrobePose[]> _snapshots = new();

    public Strobe(int capacity = 8)
    {
        ArgumentOutOfRangeException.ThrowIfLessThan(capacity, 1);
        Capacity = capacity;
    }

    public int Capacity { get; }

    public StrobeFade Fade { get; set; } = StrobeFade.Alpha;

    /// <summary>Opacity (Alpha) or 1 - blend amount (Lighten) of the oldest snapshot; the newest is always 1.</summary>
    public float OldestOpacity { get; set; } = 0.3f;

    /// <summary>Colour older poses fade towards in <see cref="StrobeFade.Lighten"/> mode (usually the background).</summary>
    public Vector3 FadeColour { get; set; } = Vector3.One;

    public int Count => _snapshots.Count;

    /// <summary>Snapshots, oldest first.</summary>
    public IReadOnlyList<StrobePose[]> Snapshots => _snapshots;

    public void Record(Mesh mesh, Matrix4x4 world, Vector3 colour) => Record([new StrobePose(mesh, world, colour)]);

    /// <summary>Records one snapshot of several bodies; drops the oldest beyond <see cref="Capacity"/>.</summary>
    public void Record(IReadOnlyList<StrobePose> poses)
    {
        ArgumentNullException.ThrowIfNull(poses);
        StrobePose[] copy = new StrobePose[poses.Count];
        for (int i = 0; i < copy.Length; i++)
        {
            copy[i] = poses[i];
        }

        _snapshots.Add(copy);
        if (_snapshots.Count > Capacity)
        {
            _snapshots.RemoveAt(0);
        }
    }

    public void Clear() => _snapshots.Clear();

    /// <summary>Opacity of snapshot <paramref name="index"/> (0 = oldest) out of <see cref="Count"/>.</summary>
    public float OpacityOf(int index)
    {
        if (_snapshots.Count <= 1)
        {
            return 1f;
        }

        float t = index / (float)(_snapshots.Count - 1);
        return OldestOpacity + ((1f - OldestOpacity) * t);
    }

    /// <summary>Queues every snapshot on <paramref name="renderer"/> (between its BeginFrame and EndFrame).</summary>
    public void Draw(ToonRenderer renderer)
    {
        ArgumentNullException.ThrowIfNull(renderer);
        for (int i = 0; i < _snapshots.Count; i++)
        {
            float o = OpacityOf(i);
            foreach (StrobePose p in _snapshots[i])
            {
                if (Fade == StrobeFade.Alpha || o >= 1f)
                {
                    renderer.Draw(p.Mesh, p.World, p.Colour, new DrawStyle { Alpha = o, Highlight = o >= 1f });
                }
                else
                {
                    Vector3 c = Vector3.Lerp(FadeColour, p.Colour, o);
                    Vector3 outline = Vector3.Lerp(FadeColour, Vector3.Zero, o);
                    renderer.Draw(p.Mesh, p.World, c, new DrawStyle { OutlineColour = outline, Highlight = false });
                }
            }
        }
    }
}
