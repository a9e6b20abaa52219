using System;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>
/// GPU copy of a <see cref="MeshData"/>: one VAO with an interleaved VBO
/// (location 0 position, 1 normal, 2 outline normal; 9 floats) and a uint EBO.
/// </summary>
public sealed unsafe class Mesh : IDisposable
{
    private readonly GL _gl;
    private uint _vao, _vbo, _ebo;

    public Mesh(GL gl, MeshData data)
    {
        ArgumentNullException.ThrowIfNull(gl);
        ArgumentNullException.ThrowIfNull(data);
        _gl = gl;
        Data = data;
        float[] interleaved = new float[data.VertexCount * 9];
        for (int i = 0; i < data.VertexCount; i++)
        {
            int o = i * 9;
            interleaved[o] = data.Positions[i].X;
            interleaved[o + 1] = data.Positions[i].Y;
            interleaved[o + 2] = data.Positions[i].Z;
            interleaved[o + 3] = data.Normals[i].X;
            interleaved[o + 4] = data.Normals[i].Y;
            interleaved[o + 5] = data.Normals[i].Z;
            interleaved[o + 6] = data.OutlineNormals[i].X;
            interleaved[o + 7] = data.OutlineNormals[i].Y;
            interleaved[o + 8] = data.OutlineNormals[i].Z;
        }

        _vao = gl.GenVertexArray();
        gl.BindVertexArray(_vao);
        _vbo = gl.GenBuffer();
        gl.BindBuffer(BufferTargetARB.ArrayBuffer, _vbo);
        fixed (float* p = interleaved)
        {
            gl.BufferData(BufferTargetARB.ArrayBuffer, (nuint)(interleaved.Length * sizeof(float)), p, BufferUsageARB.StaticDraw);
        }

        _ebo = gl.GenBuffer();
        gl.BindBuffer(BufferTargetARB.ElementArrayBuffer, _ebo);
        fixed (uint* p = data.Indices)
        {
            gl.BufferData(BufferTargetARB.ElementArrayBuffer, (nuint)(data.Indices.Length * sizeof(uint)), p, BufferUsageARB.StaticDraw);
        }

        const uint stride = 9 * sizeof(float);
        for (uint loc = 0; loc < 3; loc++)
        {
            gl.EnableVertexAttribArray(loc);
            gl.VertexAttribPointer(loc, 3, VertexAttribPointerType.Float, false, stride, (void*)(loc * 3 * sizeof(float)));
        }

        gl.BindVertexArray(0);
        IndexCount = data.Indices.Length;
    }

    public MeshData Data { get; }

    public int IndexCount { get; }

    internal uint Vao => _vao;

    public void Dispose()
    {
        if (_vao == 0)
        {
            return;
        }

        _gl.DeleteVertexArray(_vao);
        _gl.DeleteBuffer(_vbo);
        _gl.DeleteBuffer(_ebo);
        _vao = _vbo = _ebo = 0;
    }
}
