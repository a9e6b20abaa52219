using System;
using CartoonSim.Rendering;
using Silk.NET.OpenGL;

GlHostOptions opts = GlHostOptions.FromArgs(args, new GlHostOptions { Width = 320, Height = 200 });
using GlHost host = GlHost.Create(opts);
Console.WriteLine($"headless={host.IsHeadless} driver={host.VideoDriver} renderer={host.GlRenderer} version={host.GlVersion} target={host.Width}x{host.Height} samples={host.Target.Samples}");
GL gl = host.GL;
host.BeginFrame();
gl.ClearColor(0.2f, 0.4f, 0.8f, 1f);
gl.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
// A scissored red band in the TOP quarter proves the vertical flip.
gl.Enable(EnableCap.ScissorTest);
gl.Scissor(0, host.Height * 3 / 4, (uint)host.Width, (uint)(host.Height / 4));
gl.ClearColor(1f, 0f, 0f, 1f);
gl.Clear(ClearBufferMask.ColorBufferBit);
gl.Disable(EnableCap.ScissorTest);
host.Present();
string path = args.Length > 0 && args[^1].EndsWith(".png", StringComparison.Ordinal) ? args[^1] : "/tmp/probe_clear.png";
Image img = host.Capture();
Console.WriteLine($"top-left={img[0, 0]} bottom-left={img[0, img.Height - 1]}");
PngWriter.Write(path, img);
Console.WriteLine("wrote " + path);
