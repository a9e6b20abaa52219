using System;
using System.Collections.Generic;
using System.Numerics;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>
/// Cel-shaded renderer: banded diffuse lighting (3 bands) on a per-draw base colour, a small specular band,
/// and black outlines from an inverted hull (back faces pushed out along smooth normals by a fixed number
/// of pixels in screen space). Draws are queued between <see cref="BeginFrame"/> and <see cref="EndFrame"/>;
/// EndFrame renders opaque draws in order, then translucent ones back to front.
/// World matrices are System.Numerics ROW-VECTOR matrices (world = S * R * T) and are uploaded unchanged.
/// </summary>
public sealed class ToonRenderer : IDisposable
{
    private const string VertexSource = """
        #version 330 core
        layout(location = 0) in vec3 aPos;
        layout(location = 1) in vec3 aNormal;
        layout(location = 2) in vec3 aOutlineNormal;
        uniform mat4 uModel;
        uniform mat4 uNormalMat;
        uniform mat4 uViewProj;
        uniform int uPass;          // 0 = body, 1 = outline hull
        uniform float uOutlinePx;
        uniform vec2 uViewport;
        out vec3 vNormal;
        out vec3 vWorld;
        void main()
        {
            vec4 wp = uModel * vec4(aPos, 1.0);
            vWorld = wp.xyz;
            vNormal = mat3(uNormalMat) * aNormal;
            vec4 clip = uViewProj * wp;
            if (uPass == 1)
            {
                // Exact screen-space direction of the world normal at this vertex: d(clip.xy/clip.w).
                vec3 on = mat3(uNormalMat) * aOutlineNormal;
                vec4 cn = uViewProj * vec4(on, 0.0);
                vec2 dndc = (cn.xy * clip.w - clip.xy * cn.w) / (clip.w * clip.w);
                vec2 dpx = dndc * uViewport;
                float l = length(dpx);
                if (l > 1e-8)
                {
                    clip.xy += (dpx / l) * (2.0 * uOutlinePx / uViewport) * clip.w;
                }
            }
            gl_Position = clip;
        }
        """;

    private const string FragmentSource = """
        #version 330 core
        in vec3 vNormal;
        in vec3 vWorld;
        uniform int uPass;
        uniform vec3 uColour;
        uniform float uAlpha;
        uniform vec3 uOutlineColour;
        uniform vec3 uLightDir;      // towards the light, normalised
        uniform vec3 uEye;
        uniform vec3 uViewDir;       // camera forward
        uniform int uOrtho;
        uniform vec3 uBands;         // brightness of lit, mid, shadow bands
        uniform vec2 uThresholds;    // N.L thresholds lit/mid, mid/shadow
        uniform int uHighlight;
        uniform int uPattern;        // 0 none, 1 checker + grid (floor/walls)
        uniform float uCell;
        uniform float uSoftness;
        out vec4 FragColor;
        void main()
        {
            if (uPass == 1)
            {
                FragColor = vec4(uOutlineColour, uAlpha);
                return;
            }
            vec3 n = normalize(vNormal);
            if (!gl_FrontFacing) n = -n;
            float d = dot(n, uLightDir);
            float band = d > uThresholds.x ? uBands.x : (d > uThresholds.y ? uBands.y : uBands.z);
            vec3 colour = uColour;
            if (uPattern == 1)
            {
                vec3 an = abs(n);
                vec2 uv = (an.y >= an.x && an.y >= an.z) ? vWorld.xz : (an.x >= an.z ? vWorld.zy : vWorld.xy);
                vec2 g = uv / uCell;
                vec2 c = floor(g);
                float checker = mod(c.x + c.y, 2.0);
                colour *= mix(1.0, 0.9, checker);
                vec2 fw = max(fwidth(g), vec2(1e-4));
                vec2 dist = abs(fract(g - 0.5) - 0.5) / fw;
                float line = 1.0 - clamp(min(dist.x, dist.y), 0.0, 1.0);
                colour *= 1.0 - 0.2 * line;
                band = max(band, uBands.y); // floors never fall into the darkest band
            }
            // A little continuous shading inside each band keeps same-band faces of boxes apart.
            colour *= band * (1.0 - uSoftness + uSoftness * clamp(0.5 + 0.5 * d, 0.0, 1.0));
            if (uHighlight == 1 && uPattern == 0)
            {
                vec3 v = uOrtho == 1 ? -uViewDir : normalize(uEye - vWorld);
                float s = dot(n, normalize(uLightDir + v));
                if (s > 0.985) colour = mix(colour, vec3(1.0), 0.65);
            }
            FragColor = vec4(colour, uAlpha);
        }
        """;

    private readonly GL _gl;
    private readonly ShaderProgram _shader;
    private readonly List<DrawItem> _opaque = new();
    private readonly List<DrawItem> _translucent = new();
    private Mesh? _unitQuad;
    private Matrix4x4 _viewProj;
    private Camera? _camera;
    private Vector2 _viewport;
    private bool _inFrame;

    public ToonRenderer(GL gl)
    {
        ArgumentNullException.ThrowIfNull(gl);
        _gl = gl;
        _shader = new ShaderProgram(gl, VertexSource, FragmentSource);
    }

    /// <summary>Direction TOWARDS the key light (world space); normalised on use.</summary>
    public Vector3 LightDirection { get; set; } = new(0.45f, 1f, 0.6f);

    /// <summary>Brightness multipliers of the lit, mid and shadow bands.</summary>
    public Vector3 Bands { get; set; } = new(1.0f, 0.72f, 0.48f);

    /// <summary>N·L thresholds between lit/mid and mid/shadow.</summary>
    public Vector2 BandThresholds { get; set; } = new(0.68f, 0.05f);

    public float OutlineWidthPixels { get; set; } = 2.5f;

    /// <summary>0 = pure flat bands; up to ~0.3 mixes some continuous N·L into each band.</summary>
    public float BandSoftness { get; set; } = 0.2f;

    public GL GL => _gl;

    /// <summary>Create a GPU mesh for this renderer's context.</summary>
    public Mesh CreateMesh(MeshData data) => new(_gl, data);

    /// <summary>
    /// Starts a frame into the currently bound framebuffer: clears colour and depth, takes the aspect ratio
    /// from the current GL viewport.
    /// </summary>
    public void BeginFrame(Camera camera, Vector3 clearColour)
    {
        ArgumentNullException.ThrowIfNull(camera);
        Span<int> vp = stackalloc int[4];
        _gl.GetInteger(GetPName.Viewport, vp);
        _viewport = new Vector2(Math.Max(1, vp[2]), Math.Max(1, vp[3]));
        _camera = camera;
        _viewProj = camera.ViewProjection(_viewport.X / _viewport.Y);
        _opaque.Clear();
        _translucent.Clear();
        _inFrame = true;
        _gl.ClearColor(clearColour.X, clearColour.Y, clearColour.Z, 1f);
        _gl.ClearDepth(1.0);
        _gl.DepthMask(true);
        _gl.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
    }

    /// <summary>Queues a cel-shaded, outlined draw of <paramref name="mesh"/> with base <paramref name="colour"/> (linear 0..1 RGB).</summary>
    public void Draw(Mesh mesh, Matrix4x4 world, Vector3 colour) => Draw(mesh, world, colour, DrawStyle.Default);

    /// <summary>As <see cref="Draw(Mesh, Matrix4x4, Vector3)"/> with an opacity (translucent when below 1).</summary>
    public void Draw(Mesh mesh, Matrix4x4 world, Vector3 colour, float alpha) => Draw(mesh, world, colour, new DrawStyle { Alpha = alpha });

    public void Draw(Mesh mesh, Matrix4x4 world, Vector3 colour, DrawStyle style)
    {
        ArgumentNullException.ThrowIfNull(mesh);
        Enqueue(new DrawItem(mesh, world, colour, style, Pattern: 0, Cell: 1f));
    }

    /// <summary>Queues a floor/wall surface: toon-lit, checker + grid pattern in world units of <paramref name="cellSize"/>, no outline.</summary>
    public void DrawGround(Mesh mesh, Matrix4x4 world, Vector3 colour, float cellSize = 1f)
    {
        ArgumentNullException.ThrowIfNull(mesh);
        Enqueue(new DrawItem(mesh, world, colour, new DrawStyle { Outline = false, Highlight = false }, Pattern: 1, Cell: cellSize));
    }

    /// <summary>Queues a square floor of half size <paramref name="halfSize"/> at height <paramref name="y"/>.</summary>
    public void DrawFloor(float halfSize, Vector3 colour, float y = 0f, float cellSize = 1f) =>
        DrawQuad(new Vector3(0, y, 0), Vector3.UnitY, -Vector3.UnitZ, halfSize, halfSize, colour, cellSize);

    /// <summary>Queues a vertical wall centred at <paramref name="center"/> facing <paramref name="inwardNormal"/>.</summary>
    public void DrawWall(Vector3 center, Vector3 inwardNormal, float halfWidth, float halfHeight, Vector3 colour, float cellSize = 1f)
    {
        Vector3 n = Vector3.Normalize(inwardNormal);
        Vector3 up = MathF.Abs(n.Y) > 0.99f ? -Vector3.UnitZ : Vector3.UnitY;
        DrawQuad(center, n, up, halfWidth, halfHeight, colour, cellSize);
    }

    /// <summary>Renders all queued draws.</summary>
    public void EndFrame()
    {
        if (!_inFrame || _camera is null)
        {
            throw new InvalidOperationException("EndFrame without BeginFrame");
        }

        _inFrame = false;
        Vector3 eye = _camera.Position;
        _translucent.Sort((a, b) => Vector3.DistanceSquared(b.World.Translation, eye).CompareTo(Vector3.DistanceSquared(a.World.Translation, eye)));

        _gl.Enable(EnableCap.DepthTest);
        _gl.DepthFunc(DepthFunction.Less);
        _gl.Enable(EnableCap.CullFace);
        _gl.FrontFace(FrontFaceDirection.Ccw);
        _gl.Disable(EnableCap.ScissorTest);
        _gl.Disable(EnableCap.Blend);
        _gl.DepthMask(true);

        _shader.Use();
        _shader.Set("uViewProj", _viewProj);
        _shader.Set("uViewport", _viewport);
        _shader.Set("uLightDir", Vector3.Normalize(LightDirection));
        _shader.Set("uEye", eye);
        _shader.Set("uViewDir", Vector3.Normalize(_camera.Target - _camera.Position));
        _shader.Set("uOrtho", _camera.Orthographic ? 1 : 0);
        _shader.Set("uBands", Bands);
        _shader.Set("uThresholds", BandThresholds);
        _shader.Set("uSoftness", Math.Clamp(BandSoftness, 0f, 1f));

        foreach (DrawItem item in _opaque)
        {
            Submit(item);
        }

        if (_translucent.Count > 0)
        {
            _gl.Enable(EnableCap.Blend);
            _gl.BlendFuncSeparate(BlendingFactor.SrcAlpha, BlendingFactor.OneMinusSrcAlpha, BlendingFactor.One, BlendingFactor.OneMinusSrcAlpha);
            foreach (DrawItem item in _translucent)
            {
                Submit(item);
            }

            _gl.Disable(EnableCap.Blend);
        }

        _gl.BindVertexArray(0);
        _gl.UseProgram(0);
        _gl.CullFace(TriangleFace.Back);
        _gl.Disable(EnableCap.CullFace);
        _gl.Disable(EnableCap.DepthTest);
        _opaque.Clear();
        _translucent.Clear();
    }

    public void Dispose()
    {
        _unitQuad?.Dispose();
        _shader.Dispose();
    }

    private void DrawQuad(Vector3 center, Vector3 n, Vector3 up, float halfW, float halfH, Vector3 colour, float cellSize)
    {
        _unitQuad ??= CreateMesh(MeshFactory.Quad(Vector3.Zero, Vector3.UnitZ, Vector3.UnitY, 1f, 1f));
        n = Vector3.Normalize(n);
        Vector3 v = Vector3.Normalize(up - (Vector3.Dot(up, n) * n));
        Vector3 u = Vector3.Cross(v, n);
        Matrix4x4 world = new(
            u.X * halfW, u.Y * halfW, u.Z * halfW, 0,
            v.X * halfH, v.Y * halfH, v.Z * halfH, 0,
            n.X, n.Y, n.Z, 0,
            center.X, center.Y, center.Z, 1);
        DrawGround(_unitQuad, world, colour, cellSize);
    }

    private void Enqueue(DrawItem item)
    {
        if (!_inFrame)
        {
            throw new InvalidOperationException("Draw outside BeginFrame/EndFrame");
        }

        if (item.Style.Alpha >= 1f)
        {
            _opaque.Add(item);
        }
        else if (item.Style.Alpha > 0f)
        {
            _translucent.Add(item);
        }
    }

    private void Submit(in DrawItem item)
    {
        _shader.Set("uModel", item.World);
        _shader.Set("uNormalMat", Transforms.NormalMatrix(item.World));
        _shader.Set("uColour", item.Colour);
        _shader.Set("uAlpha", Math.Clamp(item.Style.Alpha, 0f, 1f));
        _shader.Set("uHighlight", item.Style.Highlight ? 1 : 0);
        _shader.Set("uPattern", item.Pattern);
        _shader.Set("uCell", item.Cell);
        _gl.BindVertexArray(item.Mesh.Vao);

        // A mirroring world matrix flips the winding of every triangle.
        bool mirrored = item.World.GetDeterminant() < 0f;
        _gl.FrontFace(mirrored ? FrontFaceDirection.CW : FrontFaceDirection.Ccw);

        // Body first (writes depth), then the outline hull: its back faces only survive outside the silhouette.
        _shader.Set("uPass", 0);
        _gl.CullFace(TriangleFace.Back);
        if (item.Pattern == 1)
        {
            _gl.Disable(EnableCap.CullFace); // floors and walls are visible from both sides
        }

        DrawElements(item.Mesh);
        _gl.Enable(EnableCap.CullFace);

        float width = item.Style.OutlineWidthPixels ?? OutlineWidthPixels;
        if (item.Style.Outline && width > 0f)
        {
            _shader.Set("uPass", 1);
            _shader.Set("uOutlinePx", width);
            _shader.Set("uOutlineColour", item.Style.OutlineColour);
            _gl.CullFace(TriangleFace.Front);
            DrawElements(item.Mesh);
            _gl.CullFace(TriangleFace.Back);
        }

        _gl.FrontFace(FrontFaceDirection.Ccw);
    }

    private unsafe void DrawElements(Mesh mesh) =>
        _gl.DrawElements(PrimitiveType.Triangles, (uint)mesh.IndexCount, DrawElementsType.UnsignedInt, (void*)0);

    private readonly record struct DrawItem(Mesh Mesh, Matrix4x4 World, Vector3 Colour, DrawStyle Style, int Pattern, float Cell);
}
