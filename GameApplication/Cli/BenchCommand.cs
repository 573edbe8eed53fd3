using System.CommandLine;
using System.Diagnostics;
using System.Globalization;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Cli;

/// <summary>
/// `bench`: what book section 1.10 ("Optimization") claims, measured. The same lit, generated mesh is
/// drawn in the offscreen context with immediate mode (a <c>GL.Normal3</c> and a <c>GL.Vertex3</c> call
/// per corner), with pinned client-side vertex arrays and with vertex buffer objects (both one
/// <c>GL.DrawElements</c> call). Each way is measured twice: the full frame, and the vertex path alone
/// (the same calls with rasterisation taken out, see <see cref="VertexPath"/>), because from about 100k
/// triangles llvmpipe's fill work hides the difference the section is about. The cells are measured in
/// interleaved rounds after a warm-up (<see cref="InterleavedRounds"/>) and printed as a Markdown table
/// of medians with their spread, and the ratios to immediate mode.
/// </summary>
public static class BenchCommand
{
    public enum Method { Immediate, VertexArrays, Vbo }

    /// <summary>How rasterisation is taken out of a vertex-path frame.</summary>
    public enum VertexPath
    {
        /// <summary>The full frame: everything drawn.</summary>
        None,
        /// <summary><c>GL.CullFace(FrontAndBack)</c>: every triangle is transformed, lit, assembled and then discarded.</summary>
        Cull,
        /// <summary>A 1×1 viewport: every triangle is transformed, lit and set up, but covers at most one pixel.</summary>
        Viewport,
    }

    public static readonly int[] DefaultTriangles = [10_000, 100_000, 1_000_000];
    public static readonly string[] MethodNames = ["immediate mode", "vertex arrays", "VBO"];
    public const int MinTriangles = 2, MaxTriangles = 20_000_000;
    public const double MinSeconds = 0.001, MaxSeconds = 60;

    public static Command Build()
    {
        var triangles = OptionValues.Ints("--triangles", "Mesh sizes in triangles (repeatable)", MinTriangles, MaxTriangles);
        triangles.DefaultValueFactory = _ => DefaultTriangles;
        var seconds = OptionValues.Seconds("--seconds", "Time of one sample (one cell in one round)", MinSeconds, MaxSeconds, 0.25);
        var rounds = OptionValues.Int("--rounds", "Interleaved rounds after the warm-up; each cell is the median over them", 1, 100, 7);
        var size = new Option<string>("--size") { Description = "Offscreen image size WxH.", DefaultValueFactory = _ => OptionValues.DefaultSize };
        var vertexPath = new Option<VertexPath[]>("--vertex-path")
        {
            Description = "How the vertex-path column takes rasterisation out: Cull (CullFace FrontAndBack) or Viewport (1x1); repeat for both, None for the full frame only.",
            DefaultValueFactory = _ => [VertexPath.Cull],
        };
        var reverse = new Option<bool>("--reverse") { Description = "Measure the methods in reverse order in every round (to check that the order does not matter)." };
        var chart = new Option<string?>("--chart") { Description = "Also draw the table as a bar chart into this PNG file." };
        var command = new Command("bench", "Frames per second of immediate mode, vertex arrays and VBOs on generated meshes (offscreen), full frame and vertex path, as a table.")
            { triangles, seconds, rounds, size, vertexPath, reverse, chart };
        command.SetAction(r => Run(r.GetValue(triangles) ?? DefaultTriangles, r.GetValue(seconds), r.GetValue(rounds),
            OptionValues.Size(r.GetValue(size)!), r.GetValue(vertexPath) ?? [VertexPath.Cull], r.GetValue(reverse), r.GetValue(chart),
            r.InvocationConfiguration.Output, r.InvocationConfiguration.Error));
        return command;
    }

    /// <summary>One row of the table: a mesh size in one kind of frame, a result per method (in <see cref="Method"/> order).</summary>
    public sealed record Row(int Triangles, VertexPath Frame, InterleavedRounds.Result[] Methods)
    {
        public double ArraysOverImmediate => InterleavedRounds.Ratio(Methods[1], Methods[0]);
        public double VboOverImmediate => InterleavedRounds.Ratio(Methods[2], Methods[0]);
    }

    /// <exception cref="UserError">The chart is not named *.png.</exception>
    static int Run(int[] triangles, double seconds, int rounds, (int Width, int Height) size, VertexPath[] vertexPaths, bool reverse, string? chart,
        TextWriter stdout, TextWriter stderr)
    {
        if (triangles.Length == 0) triangles = DefaultTriangles;
        if (chart != null && !chart.EndsWith(".png", StringComparison.OrdinalIgnoreCase)) throw new UserError($"--chart {chart}: the chart is written as PNG, name it *.png");
        var frames = new[] { VertexPath.None }.Concat(vertexPaths.Where(v => v != VertexPath.None)).Distinct().ToArray();

        var rows = new List<Row>();
        var statistics = new List<(int Triangles, VertexPath Frame, Method Method, BenchDrawer.Statistics Counts)>();
        var clock = Stopwatch.StartNew();
        var measurer = new InterleavedRounds(() => clock.Elapsed.TotalSeconds) { SecondsPerSample = seconds, Rounds = rounds };
        string renderer;
        using (var context = new OffscreenContext(size.Width, size.Height))
        {
            renderer = GL.GetString(StringName.Renderer);
            stdout.WriteLine($"Renderer: {renderer}; {size.Width}x{size.Height}; {Environment.ProcessorCount} CPUs; LP_NUM_THREADS={Environment.GetEnvironmentVariable("LP_NUM_THREADS") ?? "(default)"}");
            stdout.WriteLine($"Per mesh: warm-up rounds until no cell's rate moves more than {measurer.StableWithin:P0} (at most {measurer.MaxWarmupRounds}), " +
                $"then {rounds} interleaved rounds of {seconds.ToString(CultureInfo.InvariantCulture)} s per cell, methods {(reverse ? "in reverse order" : "in table order")}.");
            stdout.WriteLine("Each cell: median fps over the rounds ± half their range. Ratios: median over the rounds of the ratio within a round.");
            stdout.WriteLine();
            stdout.WriteLine("| triangles | frame | immediate mode | vertex arrays | VBO | arrays/immediate | VBO/immediate |");
            stdout.WriteLine("|---:|---|---:|---:|---:|---:|---:|");
            foreach (var t in triangles)
            {
                var mesh = BenchMesh.Create(t);
                var methods = reverse ? Enum.GetValues<Method>().Reverse().ToArray() : Enum.GetValues<Method>();
                var drawers = frames.SelectMany(f => methods.Select(m => new BenchDrawer(mesh, m, size.Width, size.Height, f))).ToList();
                try
                {
                    foreach (var d in drawers) statistics.Add((mesh.TriangleCount, d.Pass, d.Method, d.Count()));
                    var results = measurer.Measure(drawers.Select(d => new InterleavedRounds.Cell($"{d.Method} {d.Pass}", d.Draw)).ToList());
                    GLCheck.ThrowIfError($"bench ({t} triangles)");
                    string warmup = $"{measurer.WarmupRounds} warm-up rounds{(measurer.WarmupStable ? "" : ", still not stable")}";
                    foreach (var frame in frames)
                    {
                        var cells = Enum.GetValues<Method>().Select(m => results[drawers.FindIndex(d => d.Method == m && d.Pass == frame)]).ToArray();
                        var row = new Row(mesh.TriangleCount, frame, cells);
                        rows.Add(row);
                        stdout.WriteLine($"| {mesh.TriangleCount.ToString("N0", CultureInfo.InvariantCulture)} | {FrameName(frame)} | " +
                            $"{string.Join(" | ", cells.Select(Format))} | {Ratio(row.ArraysOverImmediate)} | {Ratio(row.VboOverImmediate)} |");
                    }
                    // How much the warm-up mattered: a cell's first (cold) rate against its final median.
                    var cold = results.Select(r => r.FirstRate / r.Median).ToArray();
                    stderr.WriteLine($"bench: {mesh.TriangleCount} triangles: {warmup}; first warm-up round at " +
                        $"{cold.Min().ToString("P0", CultureInfo.InvariantCulture)}..{cold.Max().ToString("P0", CultureInfo.InvariantCulture)} of the final medians");
                }
                finally
                {
                    foreach (var d in drawers) d.Dispose();
                }
            }
        }
        stdout.WriteLine();
        stdout.WriteLine("Pipeline statistics of one frame (GL_ARB_pipeline_statistics_query): what each kind of frame still does.");
        stdout.WriteLine();
        stdout.WriteLine("| triangles | frame | method | vertices sent | vertices transformed | primitives clipped | fragments shaded |");
        stdout.WriteLine("|---:|---|---|---:|---:|---:|---:|");
        foreach (var (t, frame, method, c) in statistics.OrderBy(s => s.Triangles).ThenBy(s => s.Frame).ThenBy(s => s.Method))
            stdout.WriteLine($"| {t.ToString("N0", CultureInfo.InvariantCulture)} | {FrameName(frame)} | {MethodNames[(int)method]} | " +
                string.Join(" | ", new[] { c.VerticesSubmitted, c.VertexShaderInvocations, c.ClippingInputPrimitives, c.FragmentShaderInvocations }
                    .Select(n => n.ToString("N0", CultureInfo.InvariantCulture))) + " |");
        if (chart != null)
        {
            BenchChart.Write(chart, rows, $"{renderer}, {size.Width}x{size.Height}");
            stdout.WriteLine();
            stdout.WriteLine($"Chart: {chart}");
        }
        return 0;
    }

    public static string FrameName(VertexPath frame) => frame switch
    {
        VertexPath.None => "full frame",
        VertexPath.Cull => "vertex path (culled)",
        _ => "vertex path (1x1 viewport)",
    };

    static string Ratio(double ratio) => ratio.ToString("0.00", CultureInfo.InvariantCulture) + "×";

    static string Format(InterleavedRounds.Result r) => $"{FormatFps(r.Median)} ±{(r.Spread * 100).ToString("0", CultureInfo.InvariantCulture)}%";

    public static string FormatFps(double fps) =>
        fps >= 100 ? fps.ToString("0", CultureInfo.InvariantCulture) : fps.ToString("0.0", CultureInfo.InvariantCulture);

    /// <summary>The pipeline statistics of one frame of <paramref name="method"/> in a fresh context.</summary>
    public static BenchDrawer.Statistics CountOnce(BenchMesh mesh, Method method, int width, int height, VertexPath frame = VertexPath.None)
    {
        using var context = new OffscreenContext(width, height);
        using var drawer = new BenchDrawer(mesh, method, width, height, frame);
        var counts = drawer.Count();
        GLCheck.ThrowIfError($"bench statistics ({method})");
        return counts;
    }

    /// <summary>One frame of <paramref name="method"/> into a fresh <paramref name="width"/>×<paramref name="height"/> context, read back.</summary>
    public static RgbaImage RenderOnce(BenchMesh mesh, Method method, int width, int height, VertexPath frame = VertexPath.None)
    {
        using var context = new OffscreenContext(width, height);
        using var drawer = new BenchDrawer(mesh, method, width, height, frame);
        drawer.Draw();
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

/// <summary>
/// Draws a <see cref="BenchMesh"/> one way into the current context; owns the buffers of the VBO way. Several
/// drawers share one context and are interleaved, so every frame sets the state it depends on.
/// </summary>
public sealed class BenchDrawer : IDisposable
{
    static readonly float[] LightDirection = [0.3f, 0.5f, 1.0f, 0.0f];
    readonly BenchMesh mesh;
    readonly int width, height;
    int vertexBuffer = -1, indexBuffer = -1;

    public BenchCommand.Method Method { get; }
    public BenchCommand.VertexPath Pass { get; }

    public BenchDrawer(BenchMesh mesh, BenchCommand.Method method, int width, int height, BenchCommand.VertexPath pass = BenchCommand.VertexPath.None)
    {
        (this.mesh, Method, this.width, this.height, Pass) = (mesh, method, width, height, pass);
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

    /// <summary>One frame, ended by <c>GL.Finish</c> so that the time is the drawing's, not just the queuing's.</summary>
    public unsafe void Draw()
    {
        // Orthographic identity matrices: the dome fills the view whatever its size, so every method
        // rasterises the same pixels and only the way the vertices are sent differs.
        GL.Viewport(0, 0, Pass == BenchCommand.VertexPath.Viewport ? 1 : width, Pass == BenchCommand.VertexPath.Viewport ? 1 : height);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.CullFace(Pass == BenchCommand.VertexPath.Cull ? CullFaceMode.FrontAndBack : CullFaceMode.Back);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Position, LightDirection);
        GL.ClearColor(0.37f, 0.62f, 0.63f, 1);
        GL.Clear(ClearBufferMask.ColorBufferBit | ClearBufferMask.DepthBufferBit);
        switch (Method)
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
                    GL.Finish(); // the arrays stay pinned until the driver has read them (book 1.10.1.4)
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

    /// <summary>What one frame costs each stage of the pipeline (GL_ARB_pipeline_statistics_query).</summary>
    public sealed record Statistics(long VerticesSubmitted, long VertexShaderInvocations, long ClippingInputPrimitives, long FragmentShaderInvocations);

    // GL_ARB_pipeline_statistics_query's targets (OpenTK 2.0's QueryTarget has no names for them).
    static readonly QueryTarget[] StatisticsTargets = [(QueryTarget)0x82EE, (QueryTarget)0x82F0, (QueryTarget)0x82F6, (QueryTarget)0x82F4];

    /// <summary>One frame, counted by the driver: how many vertices were sent and transformed, how many primitives
    /// reached clipping and how many fragments were shaded. This is what tells whether a vertex-path frame still
    /// does all the vertex work and none of the fill work.</summary>
    public Statistics Count()
    {
        var ids = StatisticsTargets.Select(_ => GL.GenQuery()).ToArray();
        for (int q = 0; q < ids.Length; q++) GL.BeginQuery(StatisticsTargets[q], ids[q]);
        Draw();
        foreach (var target in StatisticsTargets) GL.EndQuery(target);
        var counts = ids.Select(id => { GL.GetQueryObject(id, GetQueryObjectParam.QueryResult, out long n); return n; }).ToArray();
        foreach (var id in ids) GL.DeleteQuery(id);
        return new Statistics(counts[0], counts[1], counts[2], counts[3]);
    }

    public void Dispose()
    {
        if (vertexBuffer != -1) GL.DeleteBuffer(vertexBuffer);
        if (indexBuffer != -1) GL.DeleteBuffer(indexBuffer);
        vertexBuffer = indexBuffer = -1;
    }
}
