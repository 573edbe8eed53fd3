using System.Globalization;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using GameHosting.Imaging;

namespace GameApplication.Cli;

/// <summary>
/// `bench --chart`: the table as a bar chart, drawn with the same fixed-function GL as the demos (an orthographic
/// projection in pixels, quads for bars, a 5×7 pixel font of quads for the labels) in an offscreen context, then
/// written as PNG. One panel per kind of frame (full frame, vertex path); in each a group of bars per mesh size,
/// one bar per method, on a logarithmic fps axis (the rates span three decades), with a whisker over the rounds'
/// range and the median written above.
/// </summary>
public static class BenchChart
{
    public const int Width = 1000, Height = 560;

    static readonly (float R, float G, float B)[] MethodColours = [(0.85f, 0.33f, 0.24f), (0.95f, 0.65f, 0.18f), (0.22f, 0.47f, 0.78f)];

    public static void Write(string path, IReadOnlyList<BenchCommand.Row> rows, string subtitle)
    {
        var image = Draw(rows, subtitle);
        try { PngWriter.Write(path, image); }
        catch (IOException e) { throw new UserError($"--chart {path}: {e.Message}"); }
        catch (UnauthorizedAccessException e) { throw new UserError($"--chart {path}: {e.Message}"); }
    }

    public static RgbaImage Draw(IReadOnlyList<BenchCommand.Row> rows, string subtitle)
    {
        using var context = new OffscreenContext(Width, Height);
        GL.Viewport(0, 0, Width, Height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.Ortho(0, Width, Height, 0, -1, 1); // y down, in pixels, like the image
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        GL.ClearColor(1, 1, 1, 1);
        GL.Clear(ClearBufferMask.ColorBufferBit);

        Text("FRAMES PER SECOND: IMMEDIATE MODE, VERTEX ARRAYS, VBO (BOOK 1.10)", 20, 14, 2, 0.1f);
        Text(subtitle.ToUpperInvariant(), 20, 36, 1, 0.35f);
        for (int m = 0; m < 3; m++)
        {
            float x = 560 + m * 145;
            Box(x, 34, x + 12, 46, MethodColours[m]);
            Text(BenchCommand.MethodNames[m].ToUpperInvariant(), x + 18, 37, 1, 0.2f);
        }

        var frames = rows.Select(r => r.Frame).Distinct().ToList();
        double maxRate = rows.SelectMany(r => r.Methods).SelectMany(c => c.Rates).DefaultIfEmpty(10).Max();
        int topDecade = Math.Max(1, (int)Math.Ceiling(Math.Log10(maxRate * 1.3)));
        float panelWidth = (Width - 40f) / Math.Max(1, frames.Count);
        for (int f = 0; f < frames.Count; f++)
            Panel(rows.Where(r => r.Frame == frames[f]).ToList(), BenchCommand.FrameName(frames[f]).ToUpperInvariant(),
                20 + f * panelWidth, 70, panelWidth - 20, Height - 70 - 20, topDecade);

        GL.Finish();
        GLCheck.ThrowIfError("bench chart");
        return context.ReadPixels();
    }

    static void Panel(List<BenchCommand.Row> rows, string title, float left, float top, float width, float height, int topDecade)
    {
        float axisLeft = left + 44, plotTop = top + 24, plotBottom = top + height - 30, right = left + width;
        Text(title, axisLeft, top + 4, title.Length * 12 < right - axisLeft ? 2 : 1, 0.1f);
        // Log axis from 1 fps to 10^topDecade.
        float Y(double fps) => (float)(plotBottom - (plotBottom - plotTop) * Math.Clamp(Math.Log10(Math.Max(fps, 1)) / topDecade, 0, 1));
        for (int d = 0; d <= topDecade; d++)
        {
            float y = Y(Math.Pow(10, d));
            Box(axisLeft, y, right, y + 1, (0.85f, 0.85f, 0.85f));
            string label = Math.Pow(10, d).ToString("0", CultureInfo.InvariantCulture);
            Text(label, axisLeft - 6 - label.Length * 6, y - 3, 1, 0.3f);
        }
        Box(axisLeft, plotTop, axisLeft + 1, plotBottom, (0.3f, 0.3f, 0.3f));
        Text("FPS", left, plotTop - 18, 1, 0.3f);

        float group = (right - axisLeft) / Math.Max(1, rows.Count);
        for (int g = 0; g < rows.Count; g++)
        {
            var row = rows[g];
            float bar = group / 4.5f, x0 = axisLeft + g * group + (group - 3 * bar) / 2;
            for (int m = 0; m < row.Methods.Length; m++)
            {
                var cell = row.Methods[m];
                float x = x0 + m * bar;
                Box(x + 2, Y(cell.Median), x + bar - 2, plotBottom, MethodColours[m]);
                float mid = x + bar / 2;
                Box(mid - 1, Y(cell.Rates.Max()), mid + 1, Y(cell.Rates.Min()) + 1, (0.1f, 0.1f, 0.1f));
                string value = BenchCommand.FormatFps(cell.Median);
                // A label that does not fit its bar with a gap would run into the next one's: the middle bar's goes a line higher.
                float lift = value.Length * 6 + 4 > bar && m % 2 == 1 ? 10 : 0;
                Text(value, mid - value.Length * 3, Y(cell.Rates.Max()) - 11 - lift, 1, 0.1f);
            }
            string size = Triangles(row.Triangles) + " TRIANGLES";
            Text(size, axisLeft + g * group + group / 2 - size.Length * 3, plotBottom + 8, 1, 0.1f);
            string ratio = "VBO/IMM " + row.VboOverImmediate.ToString("0.0", CultureInfo.InvariantCulture) + "X";
            Text(ratio, axisLeft + g * group + group / 2 - ratio.Length * 3, plotBottom + 20, 1, 0.35f);
        }
    }

    static string Triangles(int n) =>
        n >= 1_000_000 && n % 1_000_000 == 0 ? $"{n / 1_000_000}M" :
        n >= 1_000 && n % 1_000 == 0 ? $"{n / 1_000}K" : n.ToString(CultureInfo.InvariantCulture);

    static void Box(float x0, float y0, float x1, float y1, (float R, float G, float B) c)
    {
        GL.Color3(c.R, c.G, c.B);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex2(x0, y0); GL.Vertex2(x0, y1); GL.Vertex2(x1, y1); GL.Vertex2(x1, y0);
        GL.End();
    }

    /// <summary>Writes <paramref name="text"/> with its top-left corner at (x, y), each font pixel a square of <paramref name="scale"/> pixels.</summary>
    static void Text(string text, float x, float y, int scale, float grey)
    {
        GL.Color3(grey, grey, grey);
        GL.Begin(PrimitiveType.Quads);
        foreach (char c in text)
        {
            var rows = Font.Glyph(c);
            for (int r = 0; r < rows.Length; r++)
                for (int k = 0; k < 5; k++)
                    if (rows[r][k] == '#')
                    {
                        float px = x + k * scale, py = y + r * scale;
                        GL.Vertex2(px, py); GL.Vertex2(px, py + scale); GL.Vertex2(px + scale, py + scale); GL.Vertex2(px + scale, py);
                    }
            x += 6 * scale;
        }
        GL.End();
    }

    /// <summary>
    /// The overlay's 5×7 font with its descenders, read from its texture (<c>Assets/font.png</c>, which <c>Tools/AssetGen</c> draws from its
    /// one glyph table): the chart and the window write with the same pixels.
    /// </summary>
    static class Font
    {
        static readonly Lazy<RgbaImage> Sheet = new(() => Png.Read(GameFramework.TextureManager.ResolvePath("Assets/font.png")));

        /// <summary>The rows of <paramref name="c"/> down to its descender, '#' where the font has a texel; '?' for a character it lacks.</summary>
        public static string[] Glyph(char c)
        {
            var sheet = Sheet.Value;
            var (x0, y0) = Overlay.OverlayText.CellCorner(Overlay.OverlayText.CellOf(c));
            var rows = new string[Overlay.OverlayText.CharHeight];
            for (int r = 0; r < rows.Length; r++)
                rows[r] = string.Concat(Enumerable.Range(0, 5).Select(k => sheet[x0 + k, y0 + r].A > 127 ? '#' : '.'));
            return rows;
        }
    }
}
