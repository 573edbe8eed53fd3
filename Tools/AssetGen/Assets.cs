using GameFramework.Imaging;
using StbImageWriteSharp;
using static AssetGen.Canvas;
using GameHosting.Imaging;

namespace AssetGen;

/// <summary>
/// The project's own stand-ins for the book's textures (the originals are third-party art). Each keeps
/// the size, channel layout, rectangles and alpha that the demos depend on, and is drawn top row first,
/// so texture coordinate (0, 0) is the picture's top-left corner as in the book.
/// </summary>
public static class Assets
{
    /// <summary>Path under <c>Assets/</c> → file bytes, for every asset: the textures here, the meshes of <see cref="Meshes"/>.</summary>
    public static IReadOnlyList<(string Name, byte[] Bytes)> All() =>
    [
        ("crazy_taxi.png", EncodeRgb(CrazyTaxi())),
        ("houses.png", PngWriter.Encode(Houses())),
        ("ui_atlas.png", PngWriter.Encode(UiAtlas())),
        ("snow.png", PngWriter.Encode(Snowflake())),
        ("checker.png", EncodeRgb(Checker())),
        ("font.png", PngWriter.Encode(Font.Sheet())),
        .. SurfaceAssets.All().Select(a => (a.Name, a.Alpha ? PngWriter.Encode(a.Image) : EncodeRgb(a.Image))),
        .. Meshes.All(),
    ];

    // The book's atlas rectangles (X, Y, W, H), top-left origin.
    public static readonly (int X, int Y, int W, int H) House1 = (0, 0, 186, 326);
    public static readonly (int X, int Y, int W, int H) House2 = (332, 0, 180, 336);
    public static readonly (int X, int Y, int W, int H) Health = (2, 2, 421, 87);
    public static readonly (int X, int Y, int W, int H) Home = (16, 104, 92, 92);
    public static readonly (int X, int Y, int W, int H) Help = (120, 104, 92, 92);
    public static readonly (int X, int Y, int W, int H) Facebook = (230, 102, 92, 92);

    /// <summary>A 24-bit PNG (no alpha channel), like the book's screenshot texture.</summary>
    static byte[] EncodeRgb(RgbaImage image)
    {
        var rgb = new byte[image.Width * image.Height * 3];
        for (int i = 0; i < image.Width * image.Height; i++)
        {
            rgb[3 * i] = image.Pixels[4 * i];
            rgb[3 * i + 1] = image.Pixels[4 * i + 1];
            rgb[3 * i + 2] = image.Pixels[4 * i + 2];
        }
        using var stream = new MemoryStream();
        new ImageWriter().WritePng(rgb, image.Width, image.Height, ColorComponents.RedGreenBlue, stream);
        return stream.ToArray();
    }

    static readonly Rgba Outline = new(35, 25, 15);

    /// <summary>
    /// 256x256 RGB "arcade screenshot": sky with a green arrow at the top, a road with a yellow cab at the
    /// bottom, a "$" fare panel on the right. Top, bottom, left and right are all different, so a flipped
    /// or mirrored upload is obvious.
    /// </summary>
    public static RgbaImage CrazyTaxi()
    {
        var c = new Canvas(256, 256);
        c.VerticalGradient(0, 0, 256, 112, new Rgba(40, 90, 210), new Rgba(175, 210, 240));
        c.Ellipse(60, 40, 34, 12, new Rgba(250, 250, 255, 220));
        c.Ellipse(185, 70, 28, 9, new Rgba(250, 250, 255, 200));
        c.Ellipse(30, 85, 22, 7, new Rgba(250, 250, 255, 200));
        // Horizon: grass on both sides, palm trees and a building on the left.
        c.Rect(0, 112, 256, 144, new Rgba(70, 140, 60));
        c.Rect(8, 72, 44, 40, new Rgba(200, 170, 140));
        for (int i = 0; i < 4; i++) c.Rect(14 + i * 10, 80, 6, 8, new Rgba(60, 70, 110));
        foreach (var x in new[] { 64.0, 84.0, 176.0, 204.0 })
        {
            c.Rect(x - 1.5, 78, 3, 34, new Rgba(110, 80, 50));
            c.Ellipse(x, 76, 11, 5, new Rgba(30, 110, 40));
        }
        // The road narrows to the horizon; white lane dashes in the middle.
        c.Polygon(new Rgba(200, 200, 195), 100, 112, 156, 112, 256, 256, 0, 256);
        c.Polygon(new Rgba(130, 130, 135), 108, 112, 148, 112, 236, 256, 20, 256);
        for (int i = 0; i < 5; i++)
        {
            double y0 = 116 + i * i * 6 + i * 6, y1 = y0 + 4 + i * 3, w0 = 1 + (y0 - 112) / 40, w1 = 1 + (y1 - 112) / 40;
            c.Polygon(new Rgba(245, 245, 245), 128 - w0, y0, 128 + w0, y0, 128 + w1, y1, 128 - w1, y1);
        }
        // The green arrow points down at the cab.
        c.Rect(116, 8, 24, 34, new Rgba(20, 190, 40));
        c.Polygon(new Rgba(20, 190, 40), 96, 40, 160, 40, 128, 72);
        c.Polygon(new Rgba(120, 240, 120), 120, 10, 126, 10, 126, 40, 120, 40);
        // The fare panel: dark box with yellow "$" rows, top right.
        c.Rect(212, 6, 40, 66, new Rgba(30, 30, 40));
        for (int i = 0; i < 3; i++)
        {
            c.Rect(216, 10 + i * 20, 32, 16, new Rgba(235, 235, 235));
            c.Text("$", 218, 11 + i * 20, 2, new Rgba(30, 60, 200));
        }
        c.Text("15", 180, 140, 3, new Rgba(250, 220, 20));
        // The yellow cab seen from behind, bottom centre.
        c.RoundRect(62, 172, 132, 62, 14, Outline);
        c.RoundRect(66, 176, 124, 54, 12, new Rgba(250, 215, 20));
        c.RoundRect(86, 150, 84, 32, 8, Outline);
        c.RoundRect(90, 154, 76, 26, 6, new Rgba(150, 40, 35));
        c.Rect(100, 158, 20, 14, new Rgba(90, 30, 25));
        c.Rect(136, 158, 20, 14, new Rgba(90, 30, 25));
        c.Rect(76, 214, 104, 10, new Rgba(90, 90, 95));
        for (int i = 0; i < 6; i++) c.Circle(86 + i * 17, 219, 4, new Rgba(200, 200, 205));
        c.RoundRect(58, 226, 26, 26, 6, new Rgba(20, 20, 20));
        c.RoundRect(172, 226, 26, 26, 6, new Rgba(20, 20, 20));
        c.Text("TAXI", 104, 192, 2, Outline);
        return c.ToImage();
    }

    /// <summary>
    /// 512x512 RGBA sheet: a brown wooden hut with a round window filling exactly House1 (0,0,186,326) and a
    /// green bamboo hut filling exactly House2 (332,0,180,336). Everything else is (0,0,0,0), so the huts sit on
    /// black rectangles when drawn without blending, as in the book's tex5 screenshot.
    /// </summary>
    public static RgbaImage Houses()
    {
        var c = new Canvas(512, 512);
        WoodenHut(c, House1.X, House1.Y, House1.W, House1.H);
        BambooHut(c, House2.X, House2.Y, House2.W, House2.H);
        return c.ToImage();
    }

    static void WoodenHut(Canvas c, int x, int y, int w, int h)
    {
        var wood = new Rgba(130, 95, 60);
        var dark = new Rgba(90, 62, 38);
        double mid = x + w / 2.0;
        // Grass tuft along the bottom edge, wall of vertical planks, pointed roof with a finial at the top.
        c.Rect(x + 24, y + 92, w - 48, h - 112, Outline);
        c.Rect(x + 28, y + 96, w - 56, h - 118, wood);
        for (double px = x + 40; px < x + w - 30; px += 14) c.Rect(px, y + 100, 2, h - 124, dark);
        c.Polygon(Outline, x, y + 122, mid, y + 8, x + w, y + 122, x + w - 14, y + 128, mid, y + 30, x + 14, y + 128);
        c.Polygon(new Rgba(150, 110, 70), x + 10, y + 118, mid, y + 16, x + w - 10, y + 118, x + w - 16, y + 120, mid, y + 28, x + 16, y + 120);
        c.Rect(mid - 4, y, 8, 14, Outline);
        c.Ring(mid, y + 150, 18, 24, Outline);
        c.Circle(mid, y + 150, 18, new Rgba(230, 200, 120));
        c.Rect(mid - 1.5, y + 132, 3, 36, Outline);
        c.Rect(mid - 18, y + 148.5, 36, 3, Outline);
        c.RoundRect(mid - 26, y + 200, 52, 100, 6, Outline);
        c.RoundRect(mid - 22, y + 204, 44, 96, 4, new Rgba(165, 120, 75));
        c.Circle(mid + 14, y + 252, 3, Outline);
        for (double gx = x; gx < x + w; gx += 6)
            c.Polygon(new Rgba(40, 35, 25), gx, y + h, gx + 3, y + h - 22, gx + 6, y + h);
    }

    static void BambooHut(Canvas c, int x, int y, int w, int h)
    {
        var bamboo = new Rgba(120, 170, 70);
        var node = new Rgba(70, 110, 40);
        // Poles standing on a beam along the bottom edge, a slanted thatched roof reaching the top corners.
        for (int i = 0; i < 7; i++)
        {
            double px = x + 22 + i * 20;
            c.Rect(px, y + 60, 18, h - 76, Outline);
            c.Rect(px + 2, y + 60, 14, h - 76, bamboo);
            for (double ny = y + 90; ny < y + h - 20; ny += 46) c.Rect(px + 2, ny, 14, 4, node);
        }
        c.Rect(x, y + h - 18, w, 18, Outline);
        c.Rect(x + 2, y + h - 16, w - 4, 14, bamboo);
        c.Polygon(Outline, x, y + 70, x + w, y, x + w, y + 26, x + 6, y + 92);
        c.Polygon(new Rgba(190, 200, 110), x + 6, y + 72, x + w - 4, y + 6, x + w - 4, y + 22, x + 10, y + 86);
        c.Rect(x + 40, y + 120, 44, 40, Outline);
        c.Rect(x + 44, y + 124, 36, 32, new Rgba(240, 230, 90));
        c.RoundRect(x + 96, y + 200, 54, 112, 6, Outline);
        c.RoundRect(x + 100, y + 204, 46, 108, 4, new Rgba(160, 140, 80));
        c.Line(x + 102, y + 208, x + 144, y + 308, 4, Outline);
    }

    /// <summary>
    /// 512x512 RGBA UI atlas: the health bar (a pink cross and a pink bar in a purple frame) fills Health
    /// (2,2,421,87); three purple stone buttons fill Home (16,104,92,92) with a white house, Help
    /// (120,104,92,92) with a yellow "?", and FB (230,102,92,92) with a white "f". The rest is transparent.
    /// </summary>
    public static RgbaImage UiAtlas()
    {
        var c = new Canvas(512, 512);
        var pink = new Rgba(240, 50, 140);
        var purple = new Rgba(120, 100, 140);
        var (hx, hy, hw, hh) = Health;
        c.RoundRect(hx + 70, hy + 14, hw - 70, hh - 28, 14, Outline);
        c.RoundRect(hx + 74, hy + 18, hw - 78, hh - 36, 11, purple);
        c.RoundRect(hx + 88, hy + 28, hw - 106, hh - 56, 8, Outline);
        c.RoundRect(hx + 91, hy + 31, hw - 112, hh - 62, 6, pink);
        c.Rect(hx + 96, hy + 34, hw - 124, 6, new Rgba(255, 140, 200));
        // The cross icon overlaps the frame's left end and touches the rectangle's top, left and bottom.
        c.RoundRect(hx + 29, hy, 29, hh, 6, Outline);
        c.RoundRect(hx, hy + 29, 87, 29, 6, Outline);
        c.RoundRect(hx + 33, hy + 4, 21, hh - 8, 4, pink);
        c.RoundRect(hx + 4, hy + 33, 79, 21, 4, pink);

        Button(c, Home);
        var (mx, my) = (Home.X + 46.0, Home.Y + 46.0);
        c.Polygon(Outline, mx - 34, my + 2, mx, my - 30, mx + 34, my + 2, mx + 24, my + 2, mx + 24, my + 30, mx - 24, my + 30, mx - 24, my + 2);
        c.Polygon(new Rgba(245, 245, 245), mx - 26, my - 1, mx, my - 24, mx + 26, my - 1, mx + 20, my - 1, mx + 20, my + 26, mx - 20, my + 26, mx - 20, my - 1);
        c.Rect(mx - 6, my + 8, 12, 18, new Rgba(150, 150, 160));

        Button(c, Help);
        c.Text("?", Help.X + 26 - 3, Help.Y + 22 - 3, 8, Outline);
        c.Text("?", Help.X + 26, Help.Y + 22, 7, new Rgba(250, 215, 30));

        Button(c, Facebook);
        c.Text("f", Facebook.X + 24 - 3, Facebook.Y + 20 - 3, 8, Outline);
        c.Text("f", Facebook.X + 24, Facebook.Y + 20, 7, new Rgba(250, 250, 250));
        return c.ToImage();
    }

    static void Button(Canvas c, (int X, int Y, int W, int H) r)
    {
        c.Polygon(Outline, r.X + 18, r.Y, r.X + r.W - 18, r.Y, r.X + r.W, r.Y + 18, r.X + r.W, r.Y + r.H - 18,
            r.X + r.W - 18, r.Y + r.H, r.X + 18, r.Y + r.H, r.X, r.Y + r.H - 18, r.X, r.Y + 18);
        c.Polygon(new Rgba(145, 125, 160), r.X + 20, r.Y + 4, r.X + r.W - 20, r.Y + 4, r.X + r.W - 4, r.Y + 20,
            r.X + r.W - 4, r.Y + r.H - 20, r.X + r.W - 20, r.Y + r.H - 4, r.X + 20, r.Y + r.H - 4, r.X + 4, r.Y + r.H - 20, r.X + 4, r.Y + 20);
        c.Circle(r.X + 18, r.Y + r.H - 24, 4, new Rgba(90, 75, 105));
        c.Circle(r.X + r.W - 16, r.Y + 30, 3, new Rgba(90, 75, 105));
    }

    /// <summary>
    /// 128x128 snowflake for the particles chapter: a white four-armed star with soft edges; RGB is white
    /// everywhere so filtered edges never darken, alpha carries the shape.
    /// </summary>
    public static RgbaImage Snowflake()
    {
        var image = new RgbaImage(128, 128);
        for (int y = 0; y < 128; y++)
            for (int x = 0; x < 128; x++)
            {
                double dx = Math.Abs(x + 0.5 - 64), dy = Math.Abs(y + 0.5 - 64);
                // Each arm tapers from half-width 9 at the centre to 0 at 60 px; edges fade over 3 px.
                double arm = Math.Max(ArmAlpha(dx, dy), ArmAlpha(dy, dx));
                double r = Math.Sqrt(dx * dx + dy * dy);
                double core = Math.Clamp((22 - r) / 10, 0, 1);
                double alpha = Math.Max(arm, core);
                image[x, y] = (255, 255, 255, (byte)Math.Round(alpha * 255));
            }
        return image;
    }

    static double ArmAlpha(double along, double across)
    {
        double halfWidth = 9 * (1 - along / 60);
        return Math.Clamp((halfWidth - across) / 3, 0, 1) * Math.Clamp((60 - along) / 4, 0, 1);
    }

    /// <summary>64x64 RGB black-and-white checkerboard of 8x8-texel squares (top-left square white), for the filter and mipmap demos.</summary>
    public static RgbaImage Checker()
    {
        var image = new RgbaImage(64, 64);
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++)
            {
                byte v = ((x / 8 + y / 8) % 2 == 0) ? (byte)255 : (byte)0;
                image[x, y] = (v, v, v, 255);
            }
        return image;
    }
}
