using System;
using Microsoft.Xna.Framework.Graphics;

namespace CartoonSim.MonoGame;

/// <summary>A <see cref="RestShapeMesh"/> uploaded to the GPU (vertex and index buffers), drawn with any effect.</summary>
public sealed class RestShapeBuffers : IDisposable
{
    /// <summary>Uploads <paramref name="mesh"/> to <paramref name="device"/>.</summary>
    public RestShapeBuffers(GraphicsDevice device, RestShapeMesh mesh)
    {
        ArgumentNullException.ThrowIfNull(device);
        ArgumentNullException.ThrowIfNull(mesh);
        Vertices = new VertexBuffer(device, VertexPositionNormalTexture.VertexDeclaration, mesh.Vertices.Length, BufferUsage.WriteOnly);
        Vertices.SetData(mesh.Vertices);
        Indices = new IndexBuffer(device, IndexElementSize.SixteenBits, mesh.Indices.Length, BufferUsage.WriteOnly);
        Indices.SetData(mesh.Indices);
        TriangleCount = mesh.TriangleCount;
    }

    /// <summary>The vertex buffer.</summary>
    public VertexBuffer Vertices { get; }

    /// <summary>The 16-bit index buffer.</summary>
    public IndexBuffer Indices { get; }

    /// <summary>Number of triangles.</summary>
    public int TriangleCount { get; }

    /// <summary>Binds the buffers and draws the triangles once per pass of <paramref name="effect"/>'s current technique.</summary>
    public void Draw(GraphicsDevice device, Effect effect)
    {
        ArgumentNullException.ThrowIfNull(device);
        ArgumentNullException.ThrowIfNull(effect);
        device.SetVertexBuffer(Vertices);
        device.Indices = Indices;
        foreach (EffectPass pass in effect.CurrentTechnique.Passes)
        {
            pass.Apply();
            device.DrawIndexedPrimitives(PrimitiveType.TriangleList, 0, 0, TriangleCount);
        }
    }

    /// <summary>Releases the buffers.</summary>
    public void Dispose()
    {
        Vertices.Dispose();
        Indices.Dispose();
    }
}
