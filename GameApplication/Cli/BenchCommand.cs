using System.CommandLine;
using System.Diagnostics;
using System.Globalization;
using GameFramework;
using GameFramework.Hosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Cli;

/// <summary>
/// `bench`: what book section 1.10 ("Optimization") claims, measured. The same lit, generated mesh is
/// drawn in the offscreen context with immediate mode (a <c>GL.Normal3</c> and a <c>GL.Vertex3</c> call
/// per corner), with pinned client-side vertex arrays and with vertex buffer objects (both one
/// <c>GL.DrawElements</c> call), and the frames per second are printed as a Markdown table.
/// </summary>
public static class BenchCommand
{
    public enum Method { Immediate, VertexArrays, Vbo }

    public static readonly int[] DefaultTriangles = [10_000, 100_000, 1_000_000];
    public const int MinTriangles = 2, MaxTriangles = 20_000_000;
    public const double MinSeconds = 0.001, MaxSeconds = 600;

    public static Command Create()
    {
        var triangles = OptionValues.Ints("--triangles", "Mesh sizes in triangles (repeatable)", MinTriangles, MaxTriangles);
        triangles.DefaultValueFactory = _ => DefaultTriangles;
        var seconds = OptionValues.Seconds("--seconds", "Minimum time to draw each mesh with each method", MinSeconds, MaxSeconds, 1.0);
        var size = new Option<string>("--size") { Description = "Offscreen image size WxH.", DefaultValueFactory = _ => Program.DefaultSize };
        var command = new Command("bench", "Frames per second of immediate mode, vertex arrays and VBOs on generated meshes (offscreen), as a table.")
            { triangles, seconds, size };
        command.SetAction(r => Run(r.GetValue(triangles) ?? DefaultTriangles, r.GetValue(seconds), Program.ParseSize(r.GetValue(size)!)));
        return command;
    }

    static int Run(int[] triangles, double seconds, (int Width, int Height) size)
    {
        if (triangles.Length == 0) triangles = DefaultTriangles;

        using var context = new OffscreenContext(size.Width, size.Height);
        Console.WriteLine($"Renderer: {GL.GetString(StringName.Renderer)}; {size.Width}x{size.Height}; at least {seconds.ToString(CultureInfo.InvariantCulture)} s per cell");
        Console.WriteLine();
        Console.WriteLine("| triangles | immediate mode | vertex arrays | VBO |");
        Console.WriteLine("|---:|---:|---:|---:|");
        foreach (var t in triangles)
        {
            var mesh = BenchMesh.Create(t);
            var cells = Enum.GetValues<Method>().Select(m => Measure(mesh, m, seconds, size.Width, size.Height)).ToArray();
            Console.WriteLine($"| {mesh.TriangleCount.ToString("N0", CultureInfo.InvariantCulture)} | {string.Join(" | ", cells.Select(Format))} |");
        }
        return 0;
    }

    static string Format(double fps) =>
        fps >= 100 ? fps.ToString("0", CultureInfo.InvariantCulture) + " fps" : fps.ToString("0.0", CultureInfo.InvariantCulture) + " fps";

    /// <summary>Frames per second of <paramref name="method"/> over at least <paramref name="seconds"/> and 3 frames.
    /// Each frame ends in <c>GL.Finish</c>, so the time is the drawing's, not just the queuing's.</summary>
    public static double Measure(BenchMesh mesh, Method method, double seconds, int width, int height)
    {
        using var drawer = new BenchDrawer(mesh, method, width, height);
        drawer.Frame(); // warm-up: first-use costs (state validation, buffer residency) stay out of the time
        GLCheck.ThrowIfError($"bench warm-up ({method})");
        var clock = Stopwatch.StartNew();
        int frames = 0;
        while (frames < 3 || clock.Elapsed.TotalSeconds < seconds)
        {
            drawer.Frame();
            frames++;
        }
        clock.Stop();
        GLCheck.ThrowIfError($"bench ({method})");
        return frames / clock.Elapsed.TotalSeconds;
    }

    /// <summary>One frame of <paramref name="method"/> into a fresh <paramref name="width"/>×<paramref name="height"/> context, read back.</summary>
    public static RgbaImage RenderOnce(BenchMesh mesh, Method method, int width, int height)
    {
        using var context = new OffscreenContext(width, height);
        using var drawer = new BenchDrawer(mesh, method, width, height);
        drawer.Frame();
        GLCheck.ThrowIfError($"bench frame ({method})");
        return context.ReadPixels();
    }
}

/// <summary>
/// A lit dome over the square [-1, 1]² (z = 0.5·(1 − x² − y²)), as a grid of quads split into
/// triangles: positions and normals shared by neighbouring triangles, 32-bit indices.
/// </summary>
public sealed class BenchMesh
{
    public required float[] Positions { get; init; }
    public required float[] Normals { get; init; }
    public required uint[] Indices { get; init; }
    public int TriangleCount => Indices.Length / 3;

    /// <summary>A grid of about <paramref name="triangles"/> triangles (exactly, when it is even and factorises well).</summary>
    public static BenchMesh Create(int triangles)
    {
        int quads = Math.Max(1, triangles / 2);
        // The most nearly square grid of exactly that many quads, unless it is too thin (a prime count).
        int rows = Math.Max(1, (int)Math.Sqrt(quads));
        while (quads % rows != 0) rows--;
        if (quads / rows > 4 * Math.Sqrt(quads)) rows = Math.Max(1, (int)Math.Sqrt(quads));
        int cols = (quads + rows - 1) / rows;
        var positions = new float[(cols + 1) * (rows + 1) * 3];
        var normals = new float[positions.Length];
        int v = 0;
        for (int r = 0; r <= rows; r++)
            for (int c = 0; c <= cols; c++, v += 3)
            {
                float x = -1 + 2f * c / cols, y = -1 + 2f * r / rows;
                positions[v] = x;
                positions[v + 1] = y;
                positions[v + 2] = 0.5f * (1 - x * x - y * y);
                // Normal of z = f(x, y): (-df/dx, -df/dy, 1), normalised.
                float nx = x, ny = y, length = MathF.Sqrt(nx * nx + ny * ny + 1);
                normals[v] = nx / length;
                normals[v + 1] = ny / length;
                normals[v + 2] = 1 / length;
            }
        var indices = new uint[rows * cols * 6];
        int i = 0;
        for (int r = 0; r < rows; r++)
            for (int c = 0; c < cols; c++)
            {
                uint a = (uint)(r * (cols + 1) + c), b = a + 1, d = a + (uint)(cols + 1), e = d + 1;
                // Counter-clockwise seen from +Z.
                indices[i++] = a; indices[i++] = b; indices[i++] = e;
                indices[i++] = a; indices[i++] = e; indices[i++] = d;
            }
        return new BenchMesh { Positions = positions, Normals = normals, Indices = indices };
    }
}

/// <summary>Draws a <see cref="BenchMesh"/> one way into the current context; owns the buffers of the VBO way.</summary>
sealed class BenchDrawer : IDisposable
{
    readonly BenchMesh mesh;
    readonly BenchCommand.Method method;
    int vertexBuffer = -1, indexBuffer = -1;

    public BenchDrawer(BenchMesh mesh, BenchCommand.Method method, int width, int height)
    {
        (this.mesh, this.method) = (mesh, method);
        // Orthographic identity matrices: the dome fills the view whatever its size, so every method
        // rasterises the same pixels and only the way the vertices are sent differs.
        GL.Viewport(0, 0, width, height);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.3f, 0.5f, 1.0f, 0.0f });
        if (method != BenchCommand.Method.Vbo) return;
        float[] data = [.. mesh.Positions, .. mesh.Normals];
        vertexBuffer = GL.GenBuffer();
        GL.BindBuffer(BufferTarget.ArrayBuffer, vertexBuffer);
        GL.BufferData(BufferTarget.ArrayBuffer, new IntPtr((long)data.Length * sizeof(float)), data, BufferUsageHint.StaticDraw);
        indexBuffer = GL.GenBuffer();
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, indexBuffer);
        GL.BufferData(BufferTarget.ElementArrayBuffer, new IntPtr((long)mesh.Indices.Length * sizeof(uint)), mesh.Indices, BufferUsageHint.StaticDraw);
        GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
        GL.BindBuffer(BufferTarget.ElementArrayBuffer, 0);
    }

    public unsafe void Frame()
    {
        GL.ClearColor(0.37f, 0.62f, 0.63f, 1);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
        switch (method)
        {
            case BenchCommand.Method.Immediate:
                var p = mesh.Positions;
                var n = mesh.Normals;
                GL.Begin(PrimitiveType.Triangles);
                foreach (uint index in mesh.Indices)
                {
                    int k = (int)index * 3;
                    GL.Normal3(n[k], n[k + 1], n[k + 2]);
                    GL.Vertex3(p[k], p[k + 1], p[k + 2]);
                }
                GL.End();
                break;
            case BenchCommand.Method.VertexArrays:
                GL.EnableClientState(ArrayCap.VertexArray);
                GL.EnableClientState(ArrayCap.NormalArray);
                fixed (float* positions = mesh.Positions)
                fixed (float* normals = mesh.Normals)
                fixed (uint* indices = mesh.Indices)
                {
                    GL.VertexPointer(3, VertexPointerType.Float, 0, (IntPtr)positions);
                    GL.NormalPointer(NormalPointerType.Float, 0, (IntPtr)normals);
                    GL.DrawElements(PrimitiveType.Triangles, mesh.Indices.Length, DrawElementsType.UnsignedInt, (IntPtr)indices);
                }
                GL.DisableClientState(ArrayCap.NormalArray);
                GL.DisableClientState(ArrayCap.VertexArray);
                break;
            case BenchCommand.Method.Vbo:
                GL.EnableClientState(ArrayCap.VertexArray);
                GL.EnableClientState(ArrayCap.NormalArray);
                GL.BindBuffer(BufferTarget.ArrayBuffer, vertexBuffer);
                GL.BindBuffer(BufferTarget.ElementArrayBuffer, indexBuffer);
                GL.VertexPointer(3, VertexPointerType.Float, 0, IntPtr.Zero);
                GL.NormalPointer(NormalPointerType.Float, 0, new IntPtr((long)mesh.Positions.Length * sizeof(float)));
                GL.DrawElements(PrimitiveType.Triangles, mesh.Indices.Length, DrawElementsType.UnsignedInt, IntPtr.Zero);
                GL.BindBuffer(BufferTarget.ArrayBuffer, 0);
                GL.BindBuffer(BufferTarget.ElementArrayBuffer, 0);
                GL.DisableClientState(ArrayCap.NormalArray);
                GL.DisableClientState(ArrayCap.VertexArray);
                break;
        }
        GL.Finish();
    }

    public void Dispose()
    {
        if (vertexBuffer != -1) GL.DeleteBuffer(vertexBuffer);
        if (indexBuffer != -1) GL.DeleteBuffer(indexBuffer);
        vertexBuffer = indexBuffer = -1;
    }
}
