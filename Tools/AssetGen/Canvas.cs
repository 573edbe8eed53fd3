using GameFramework.Imaging;

namespace AssetGen;

/// <summary>
/// A tiny software painter for the project's stand-in art: shapes are filled with "over" compositing
/// on non-premultiplied RGBA, their edges anti-aliased by 4x4 supersampling. Only + - * / and Sqrt are
/// used (no Sin/Cos/Pow), so every machine produces the same bytes.
/// </summary>
public sealed class Canvas
{
    public int Width { get; }
    public int Height { get; }
    // Straight (non-premultiplied) colour in 0..1, alpha separate, so RGB under alpha 0 stays as painted (black).
    readonly double[] r, g, b, a;

    public Canvas(int width, int height)
    {
        Width = width;
        Height = height;
        r = new double[width * height];
        g = new double[width * height];
        b = new double[width * height];
        a = new double[width * height];
    }

    public readonly record struct Rgba(byte R, byte G, byte B, byte A = 255)
    {
        public Rgba WithAlpha(byte alpha) => this with { A = alpha };
    }

    /// <summary>Composites <paramref name="c"/> with coverage <paramref name="coverage"/> (0..1) over pixel (x, y).</summary>
    public void Blend(int x, int y, Rgba c, double coverage)
    {
        if (x < 0 || y < 0 || x >= Width || y >= Height || coverage <= 0) return;
        int i = y * Width + x;
        double sa = c.A / 255.0 * Math.Min(coverage, 1.0);
        double da = a[i];
        double oa = sa + da * (1 - sa);
        if (oa <= 0) return;
        r[i] = (c.R / 255.0 * sa + r[i] * da * (1 - sa)) / oa;
        g[i] = (c.G / 255.0 * sa + g[i] * da * (1 - sa)) / oa;
        b[i] = (c.B / 255.0 * sa + b[i] * da * (1 - sa)) / oa;
        a[i] = oa;
    }

    /// <summary>Sets a pixel outright (no compositing), e.g. for opaque backgrounds.</summary>
    public void Set(int x, int y, Rgba c)
    {
        int i = y * Width + x;
        (r[i], g[i], b[i], a[i]) = (c.R / 255.0, c.G / 255.0, c.B / 255.0, c.A / 255.0);
    }

    /// <summary>Fills every pixel whose sample points satisfy <paramref name="inside"/>, within the box, anti-aliased.</summary>
    public void Fill(double x0, double y0, double x1, double y1, Func<double, double, bool> inside, Rgba c)
    {
        int ix0 = Math.Max(0, (int)Math.Floor(x0)), iy0 = Math.Max(0, (int)Math.Floor(y0));
        int ix1 = Math.Min(Width, (int)Math.Ceiling(x1)), iy1 = Math.Min(Height, (int)Math.Ceiling(y1));
        for (int y = iy0; y < iy1; y++)
            for (int x = ix0; x < ix1; x++)
            {
                int hits = 0;
                for (int sy = 0; sy < 4; sy++)
                    for (int sx = 0; sx < 4; sx++)
                        if (inside(x + (sx + 0.5) / 4, y + (sy + 0.5) / 4)) hits++;
                Blend(x, y, c, hits / 16.0);
            }
    }

    public void Rect(double x, double y, double w, double h, Rgba c) =>
        Fill(x, y, x + w, y + h, (px, py) => px >= x && px < x + w && py >= y && py < y + h, c);

    public void Ellipse(double cx, double cy, double rx, double ry, Rgba c) =>
        Fill(cx - rx, cy - ry, cx + rx, cy + ry,
            (px, py) => (px - cx) * (px - cx) / (rx * rx) + (py - cy) * (py - cy) / (ry * ry) <= 1, c);

    public void Circle(double cx, double cy, double radius, Rgba c) => Ellipse(cx, cy, radius, radius, c);

    /// <summary>A ring between two radii.</summary>
    public void Ring(double cx, double cy, double inner, double outer, Rgba c) =>
        Fill(cx - outer, cy - outer, cx + outer, cy + outer, (px, py) =>
        {
            double d2 = (px - cx) * (px - cx) + (py - cy) * (py - cy);
            return d2 <= outer * outer && d2 >= inner * inner;
        }, c);

    public void RoundRect(double x, double y, double w, double h, double radius, Rgba c) =>
        Fill(x, y, x + w, y + h, (px, py) =>
        {
            double qx = Math.Max(Math.Max(x + radius - px, px - (x + w - radius)), 0);
            double qy = Math.Max(Math.Max(y + radius - py, py - (y + h - radius)), 0);
            return px >= x && px < x + w && py >= y && py < y + h && qx * qx + qy * qy <= radius * radius;
        }, c);

    /// <summary>A filled polygon (even-odd rule), points as x0, y0, x1, y1, ….</summary>
    public void Polygon(Rgba c, params double[] xy)
    {
        double minX = double.MaxValue, minY = double.MaxValue, maxX = double.MinValue, maxY = double.MinValue;
        for (int i = 0; i < xy.Length; i += 2)
        {
            minX = Math.Min(minX, xy[i]); maxX = Math.Max(maxX, xy[i]);
            minY = Math.Min(minY, xy[i + 1]); maxY = Math.Max(maxY, xy[i + 1]);
        }
        Fill(minX, minY, maxX, maxY, (px, py) =>
        {
            bool inside = false;
            int n = xy.Length / 2;
            for (int i = 0, j = n - 1; i < n; j = i++)
            {
                double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
                if ((yi > py) != (yj > py) && px < (xj - xi) * (py - yi) / (yj - yi) + xi) inside = !inside;
            }
            return inside;
        }, c);
    }

    /// <summary>A straight stroke of the given width from (x0, y0) to (x1, y1), with square ends.</summary>
    public void Line(double x0, double y0, double x1, double y1, double width, Rgba c)
    {
        double dx = x1 - x0, dy = y1 - y0, len = Math.Sqrt(dx * dx + dy * dy);
        double nx = -dy / len * width / 2, ny = dx / len * width / 2;
        Polygon(c, x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny);
    }

    /// <summary>Draws text with the 5x7 <see cref="Font"/> (descenders below the baseline), each font cell <paramref name="scale"/> pixels.</summary>
    public void Text(string text, double x, double y, double scale, Rgba c)
    {
        foreach (char ch in text)
        {
            var rows = Font.Glyph(ch);
            for (int row = 0; row < Font.Rows; row++)
                for (int col = 0; col < 5; col++)
                    if (rows[row][col] == '#') Rect(x + col * scale, y + row * scale, scale, scale, c);
            x += 6 * scale;
        }
    }

    /// <summary>Vertical gradient fill of a rectangle from <paramref name="top"/> to <paramref name="bottom"/>.</summary>
    public void VerticalGradient(int x, int y, int w, int h, Rgba top, Rgba bottom)
    {
        for (int yy = y; yy < y + h; yy++)
        {
            double t = h == 1 ? 0 : (yy - y) / (double)(h - 1);
            var c = new Rgba(Mix(top.R, bottom.R, t), Mix(top.G, bottom.G, t), Mix(top.B, bottom.B, t), Mix(top.A, bottom.A, t));
            for (int xx = x; xx < x + w; xx++) Blend(xx, yy, c, 1);
        }
    }

    static byte Mix(byte p, byte q, double t) => (byte)Math.Round(p + (q - p) * t);

    public RgbaImage ToImage()
    {
        var image = new RgbaImage(Width, Height);
        for (int i = 0; i < Width * Height; i++)
        {
            image.Pixels[4 * i] = ToByte(r[i]);
            image.Pixels[4 * i + 1] = ToByte(g[i]);
            image.Pixels[4 * i + 2] = ToByte(b[i]);
            image.Pixels[4 * i + 3] = ToByte(a[i]);
        }
        return image;
    }

    static byte ToByte(double v) => (byte)Math.Clamp((int)Math.Round(v * 255), 0, 255);
}
