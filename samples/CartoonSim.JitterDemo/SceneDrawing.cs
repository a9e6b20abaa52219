using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Rendering;
using CartoonSim.Shapes;

namespace CartoonSim.JitterDemo;

/// <summary>Draws a <see cref="StairsScene"/> with the toon renderer: the static boxes, and each body cartoon (its driven pose) or rigid (Jitter2's).</summary>
public sealed class SceneDrawing : IDisposable
{
    private static readonly Vector3 Background = new(0.93f, 0.95f, 0.97f);
    private static readonly Vector3 Stone = new(0.80f, 0.76f, 0.68f);
    private readonly Dictionary<ShapeDef, Mesh> _meshes = new();
    private readonly Dictionary<Vector3, Mesh> _blocks = new();

    /// <summary>Creates the drawing's GL objects on the current context.</summary>
    public SceneDrawing(Silk.NET.OpenGL.GL gl) => Toon = new ToonRenderer(gl);

    /// <summary>The toon renderer.</summary>
    public ToonRenderer Toon { get; }

    /// <summary>The three-quarter view of the stairs and the box.</summary>
    public static Camera ViewCamera() => Camera.Perspective(new Vector3(5.6f, 9.5f, 13.5f), new Vector3(5.6f, 1.0f, 0f), 40f);

    /// <summary>Side-on orthographic view of the drop test.</summary>
    public static Camera SideCamera() => Camera.Ortho(new Vector3(5.5f, 2.4f, 20f), new Vector3(5.5f, 2.4f, 0f), 5.4f);

    /// <summary>Queues the static boxes (between the renderer's BeginFrame and EndFrame).</summary>
    public void DrawBlocks(StairsScene scene)
    {
        ArgumentNullException.ThrowIfNull(scene);
        foreach (SceneBlock block in scene.Blocks)
        {
            if (!_blocks.TryGetValue(block.HalfExtents, out Mesh? mesh))
            {
                mesh = Toon.CreateMesh(MeshFactory.Box(block.HalfExtents));
                _blocks.Add(block.HalfExtents, mesh);
            }

            Toon.DrawGround(mesh, Matrix4x4.CreateTranslation(block.Center), Stone, 0.5f);
        }
    }

    /// <summary>The mesh of a body's rest shape.</summary>
    public Mesh MeshOf(SceneBody body)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (!_meshes.TryGetValue(body.Shape, out Mesh? mesh))
        {
            ShapeDef s = body.Shape;
            mesh = Toon.CreateMesh(s.Kind switch
            {
                ShapeKind.Sphere => MeshFactory.UvSphere(s.Radius),
                ShapeKind.Box => MeshFactory.Box(s.HalfExtents),
                _ => MeshFactory.Cylinder(s.Radius, s.HalfLength),
            });
            _meshes.Add(body.Shape, mesh);
        }

        return mesh;
    }

    /// <summary>Draws one frame of <paramref name="scene"/> at <paramref name="time"/> (inside the last step), plus the strobe's snapshots.</summary>
    public void DrawFrame(StairsScene scene, double time, bool rigid, Camera camera, Strobe? strobe)
    {
        ArgumentNullException.ThrowIfNull(scene);
        Toon.BeginFrame(camera, Background);
        DrawBlocks(scene);
        strobe?.Draw(Toon);
        foreach (SceneBody body in scene.Bodies)
        {
            Toon.Draw(MeshOf(body), scene.Transform(body, time, rigid), body.Colour);
        }

        Toon.EndFrame();
    }

    /// <summary>Records every body's pose now into <paramref name="strobe"/>.</summary>
    public void Record(StairsScene scene, Strobe strobe, bool rigid)
    {
        ArgumentNullException.ThrowIfNull(scene);
        ArgumentNullException.ThrowIfNull(strobe);
        var poses = new List<StrobePose>();
        foreach (SceneBody body in scene.Bodies)
        {
            poses.Add(new StrobePose(MeshOf(body), scene.Transform(body, scene.Cartoon.Time, rigid), body.Colour));
        }

        strobe.Record(poses);
    }

    /// <inheritdoc />
    public void Dispose()
    {
        foreach (Mesh m in _meshes.Values)
        {
            m.Dispose();
        }

        foreach (Mesh m in _blocks.Values)
        {
            m.Dispose();
        }

        Toon.Dispose();
    }
}
