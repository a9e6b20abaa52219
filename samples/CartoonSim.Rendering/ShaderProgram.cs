using System;
using System.Collections.Generic;
using System.Numerics;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>Minimal GLSL program wrapper with cached uniform locations.</summary>
internal sealed class ShaderProgram : IDisposable
{
    private readonly GL _gl;
    private readonly Dictionary<string, int> _locations = new();

    public ShaderProgram(GL gl, string vertexSource, string fragmentSource)
    {
        _gl = gl;
        uint vs = Compile(ShaderType.VertexShader, vertexSource);
        uint fs = Compile(ShaderType.FragmentShader, fragmentSource);
        Handle = gl.CreateProgram();
        gl.AttachShader(Handle, vs);
        gl.AttachShader(Handle, fs);
        gl.LinkProgram(Handle);
        gl.GetProgram(Handle, ProgramPropertyARB.LinkStatus, out int ok);
        gl.DetachShader(Handle, vs);
        gl.DetachShader(Handle, fs);
        gl.DeleteShader(vs);
        gl.DeleteShader(fs);
        if (ok == 0)
        {
            string log = gl.GetProgramInfoLog(Handle);
            gl.DeleteProgram(Handle);
            throw new InvalidOperationException("shader link failed: " + log);
        }
    }

    public uint Handle { get; private set; }

    public void Use() => _gl.UseProgram(Handle);

    public int Location(string name)
    {
        if (!_locations.TryGetValue(name, out int loc))
        {
            loc = _gl.GetUniformLocation(Handle, name);
            _locations[name] = loc;
        }

        return loc;
    }

    /// <summary>
    /// Uploads a System.Numerics (row-vector) matrix with transpose = false: GL reads the row-major
    /// memory as column-major, i.e. the transpose, which is exactly the column-vector form of the same map.
    /// </summary>
    public unsafe void Set(string name, Matrix4x4 m) => _gl.UniformMatrix4(Location(name), 1, false, (float*)&m);

    public void Set(string name, Vector4 v) => _gl.Uniform4(Location(name), v.X, v.Y, v.Z, v.W);

    public void Set(string name, Vector3 v) => _gl.Uniform3(Location(name), v.X, v.Y, v.Z);

    public void Set(string name, Vector2 v) => _gl.Uniform2(Location(name), v.X, v.Y);

    public void Set(string name, float v) => _gl.Uniform1(Location(name), v);

    public void Set(string name, int v) => _gl.Uniform1(Location(name), v);

    public void Dispose()
    {
        if (Handle != 0)
        {
            _gl.DeleteProgram(Handle);
            Handle = 0;
        }
    }

    private uint Compile(ShaderType type, string source)
    {
        uint s = _gl.CreateShader(type);
        _gl.ShaderSource(s, source);
        _gl.CompileShader(s);
        _gl.GetShader(s, ShaderParameterName.CompileStatus, out int ok);
        if (ok == 0)
        {
            string log = _gl.GetShaderInfoLog(s);
            _gl.DeleteShader(s);
            throw new InvalidOperationException($"{type} compile failed: {log}");
        }

        return s;
    }
}
