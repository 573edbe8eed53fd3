using GameFramework.Imaging;

namespace AssetGen;

/// <summary>
/// The textures of section 1.11's surface scenes: a height map, grass, dirt and the mask that mixes them,
/// bricks with their normal map, floor tiles with their specular map, the baked ambient-occlusion map of the
/// ambient-occlusion scene's boxes, and the fire and tree sprites. Like <see cref="Assets"/>, only + - * / and
/// Sqrt are used, so every machine writes the same bytes.
/// </summary>
public static class SurfaceAssets
{
    public static IReadOnlyList<(string Name, RgbaImage Image, bool Alpha)> All() =>
    [
        ("heightmap.png", HeightMap(), false),
        ("grass.png", Grass(), false),
        ("dirt.png", Dirt(), false),
        ("terrain_mask.png", TerrainMask(), true),
        ("bricks.png", Bricks(), false),
        ("bricks_normal.png", BricksNormal(), false),
        ("tiles.png", Tiles(), false),
        ("tiles_specular.png", TilesSpecular(), false),
        ("ao_floor.png", AmbientOcclusionFloor(), false),
        ("fire.png", Fire(), true),
        ("tree.png", Tree(), true),
    ];

    // ---- noise ------------------------------------------------------------------------------------------

    /// <summary>A hash of a lattice point to [0, 1): integer arithmetic only.</summary>
    static double Hash(int x, int y, int seed)
    {
        unchecked
        {
            uint h = (uint)(x * 374761393 + y * 668265263 + seed * 144665);
            h = (h ^ (h >> 13)) * 1274126177u;
            h ^= h >> 16;
            return (h & 0xFFFFFF) / (double)0x1000000;
        }
    }

    /// <summary>Smooth value noise with period <paramref name="period"/> lattice cells (tiles seamlessly).</summary>
    static double Noise(double x, double y, int period, int seed)
    {
        int x0 = (int)Math.Floor(x), y0 = (int)Math.Floor(y);
        double fx = x - x0, fy = y - y0;
        fx = fx * fx * (3 - 2 * fx);
        fy = fy * fy * (3 - 2 * fy);
        int Wrap(int v) => ((v % period) + period) % period;
        double a = Hash(Wrap(x0), Wrap(y0), seed), b = Hash(Wrap(x0 + 1), Wrap(y0), seed);
        double c = Hash(Wrap(x0), Wrap(y0 + 1), seed), d = Hash(Wrap(x0 + 1), Wrap(y0 + 1), seed);
        return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
    }

    /// <summary>Three octaves of <see cref="Noise"/> over a tile of <paramref name="size"/> pixels, in [0, 1].</summary>
    static double Fractal(int x, int y, int size, int cells, int seed)
    {
        double sum = 0, weight = 0, amplitude = 1;
        for (int octave = 0; octave < 3; octave++, cells *= 2, amplitude *= 0.5)
        {
            sum += amplitude * Noise((x + 0.5) * cells / size, (y + 0.5) * cells / size, cells, seed + octave);
            weight += amplitude;
        }
        return sum / weight;
    }

    static byte Byte(double v) => (byte)Math.Round(Math.Clamp(v, 0, 1) * 255);

    /// <summary>A round hill of height 1 at the centre falling smoothly to 0 at <paramref name="radius"/>.</summary>
    static double Hill(double x, double y, double cx, double cy, double radius)
    {
        double d2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (radius * radius);
        return d2 >= 1 ? 0 : (1 - d2) * (1 - d2);
    }

    // ---- terrain ----------------------------------------------------------------------------------------

    /// <summary>
    /// 64x64 grey-scale height map, white = high: a tall peak left of centre (texel 20, 24), a lower hill at
    /// (46, 40), a ridge between them and gentle noise; the corners are low (dark).
    /// </summary>
    public static RgbaImage HeightMap()
    {
        var image = new RgbaImage(64, 64);
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++)
            {
                double h = 0.9 * Hill(x, y, 20, 24, 22) + 0.55 * Hill(x, y, 46, 40, 18) + 0.25 * Hill(x, y, 33, 32, 26)
                    + 0.12 * Fractal(x, y, 64, 4, 11);
                byte v = Byte(h);
                image[x, y] = (v, v, v, 255);
            }
        return image;
    }

    /// <summary>128x128 tiling grass: mid green with darker and yellower blades of noise.</summary>
    public static RgbaImage Grass()
    {
        var image = new RgbaImage(128, 128);
        for (int y = 0; y < 128; y++)
            for (int x = 0; x < 128; x++)
            {
                double n = Fractal(x, y, 128, 8, 21), fine = Hash(x, y, 22);
                image[x, y] = (Byte(0.22 + 0.18 * n), Byte(0.45 + 0.25 * n + 0.1 * fine), Byte(0.12 + 0.06 * fine), 255);
            }
        return image;
    }

    /// <summary>128x128 tiling dirt: brown earth with light pebbles.</summary>
    public static RgbaImage Dirt()
    {
        var image = new RgbaImage(128, 128);
        for (int y = 0; y < 128; y++)
            for (int x = 0; x < 128; x++)
            {
                double n = Fractal(x, y, 128, 8, 31);
                double pebble = Fractal(x, y, 128, 16, 33) > 0.68 ? 0.18 : 0;
                image[x, y] = (Byte(0.45 + 0.2 * n + pebble), Byte(0.32 + 0.14 * n + pebble), Byte(0.2 + 0.08 * n + pebble), 255);
            }
        return image;
    }

    /// <summary>
    /// 64x64 mask laid once over the terrain, in the alpha channel (RGB the same grey, so it can be looked at):
    /// 1 = dirt, 0 = grass. Dirt on a winding path from the top-left corner to the bottom-right and on the low
    /// corners; soft edges in between, where the two textures mix.
    /// </summary>
    public static RgbaImage TerrainMask()
    {
        var image = new RgbaImage(64, 64);
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++)
            {
                // The path's centre line x = y + a wiggle; its half-width 5 texels, fading over 4 more.
                double wiggle = 8 * Noise(y / 16.0, 0.5, 4, 41) - 4;
                double across = Math.Abs(x - y - wiggle) / 1.4142;
                double path = Math.Clamp((9 - across) / 4, 0, 1);
                double corner = Math.Max(Hill(x, y, 64, 0, 20), Hill(x, y, 0, 64, 20));
                double m = Math.Max(path, Math.Clamp(corner * 1.6, 0, 1));
                byte v = Byte(m);
                image[x, y] = (v, v, v, v);
            }
        return image;
    }

    // ---- bricks and their normal map -----------------------------------------------------------------------

    const int BrickSize = 256, BrickW = 64, BrickH = 32, Mortar = 4;

    /// <summary>Height of the brick wall at texel (x, y) in [0, 1]: rounded bricks in running bond, mortar at 0.</summary>
    static double BrickHeight(double x, double y)
    {
        int row = (int)Math.Floor(y / BrickH);
        double offset = row % 2 == 0 ? 0 : BrickW / 2.0;
        double bx = ((x + offset) % BrickW + BrickW) % BrickW, by = y - row * BrickH;
        // Distance into the brick from its nearest edge, past the mortar; a 10-texel bevel rises to full height.
        double inside = Math.Min(Math.Min(bx, BrickW - bx), Math.Min(by, BrickH - by)) - Mortar / 2.0;
        if (inside <= 0) return 0;
        double t = Math.Min(inside / 10, 1);
        return t * (2 - t);
    }

    /// <summary>256x256 tiling brick colour: red-brown bricks, grey mortar.</summary>
    public static RgbaImage Bricks()
    {
        var image = new RgbaImage(BrickSize, BrickSize);
        for (int y = 0; y < BrickSize; y++)
            for (int x = 0; x < BrickSize; x++)
            {
                double n = Fractal(x, y, BrickSize, 16, 51);
                image[x, y] = BrickHeight(x + 0.5, y + 0.5) > 0
                    ? (Byte(0.62 + 0.15 * n), Byte(0.3 + 0.1 * n), Byte(0.22 + 0.06 * n), (byte)255)
                    : (Byte(0.7 + 0.1 * n), Byte(0.68 + 0.1 * n), Byte(0.64 + 0.1 * n), (byte)255);
            }
        return image;
    }

    /// <summary>How strongly the brick heights tilt the normals.</summary>
    const double BumpStrength = 6;

    /// <summary>
    /// The bricks' tangent-space normal map: RGB = (N + 1) / 2 with X to the right (+u), Y up the picture (−v,
    /// towards the top row) and Z out of the surface; flat texels are (128, 128, 255). Normals come from central
    /// differences of <see cref="BrickHeight"/>, so the bevels lean away from the brick's middle.
    /// </summary>
    public static RgbaImage BricksNormal()
    {
        var image = new RgbaImage(BrickSize, BrickSize);
        for (int y = 0; y < BrickSize; y++)
            for (int x = 0; x < BrickSize; x++)
            {
                double cx = x + 0.5, cy = y + 0.5;
                double dhdx = (BrickHeight(cx + 1, cy) - BrickHeight(cx - 1, cy)) / 2;
                // Picture rows grow downwards; the normal's Y points up the picture.
                double dhdup = (BrickHeight(cx, cy - 1) - BrickHeight(cx, cy + 1)) / 2;
                double nx = -BumpStrength * dhdx, ny = -BumpStrength * dhdup, nz = 1;
                double length = Math.Sqrt(nx * nx + ny * ny + nz * nz);
                image[x, y] = (Byte((nx / length + 1) / 2), Byte((ny / length + 1) / 2), Byte((nz / length + 1) / 2), 255);
            }
        return image;
    }

    // ---- floor tiles and their specular map ----------------------------------------------------------------

    /// <summary>Whether texel (x, y) of the 256x256 floor is in a puddle (wet), with a soft edge in [0, 1].</summary>
    static double Wetness(int x, int y)
    {
        double puddle = Math.Max(Math.Max(Hill(x, y, 70, 80, 55), Hill(x, y, 180, 170, 65)), Hill(x, y, 200, 50, 35));
        return Math.Clamp((puddle + 0.25 * Fractal(x, y, 256, 8, 61) - 0.25) * 4, 0, 1);
    }

    /// <summary>256x256 floor of 4x4 grey stone tiles with dark grout.</summary>
    public static RgbaImage Tiles()
    {
        var image = new RgbaImage(256, 256);
        for (int y = 0; y < 256; y++)
            for (int x = 0; x < 256; x++)
            {
                bool grout = x % 64 < 3 || y % 64 < 3;
                double n = Fractal(x, y, 256, 16, 71);
                double tint = ((x / 64 + y / 64) % 2) * 0.06;
                image[x, y] = grout
                    ? (Byte(0.25), Byte(0.24), Byte(0.22), (byte)255)
                    : (Byte(0.5 + 0.2 * n + tint), Byte(0.48 + 0.2 * n + tint), Byte(0.45 + 0.2 * n), (byte)255);
            }
        return image;
    }

    /// <summary>256x256 specular map of the tiles: white where puddles make the floor wet, near black where it is dry.</summary>
    public static RgbaImage TilesSpecular()
    {
        var image = new RgbaImage(256, 256);
        for (int y = 0; y < 256; y++)
            for (int x = 0; x < 256; x++)
            {
                byte v = Byte(0.04 + 0.96 * Wetness(x, y));
                image[x, y] = (v, v, v, 255);
            }
        return image;
    }

    // ---- baked ambient occlusion -------------------------------------------------------------------------

    /// <summary>The ambient-occlusion scene's boxes on the floor y = 0: min corner and size (x, z on the floor, y up).</summary>
    public static readonly (double X, double Z, double W, double D, double H)[] AoBoxes =
    [
        (-3.0, -2.5, 2.0, 2.0, 2.0),
        (0.5, -3.0, 2.5, 1.5, 1.0),
        (-1.0, 0.8, 1.2, 1.2, 3.0),
        (1.8, 0.5, 1.5, 2.5, 0.6),
    ];

    /// <summary>The floor the AO map covers: x and z from −FloorHalf to +FloorHalf.</summary>
    public const double FloorHalf = 4;
    const int AoSize = 128;

    /// <summary>
    /// 128x128 ambient-occlusion map of the floor [−4, 4]² (texel column = x, row = z, row 0 at z = −4): for each
    /// texel, the cosine-weighted fraction of the sky hemisphere not hidden by a box within 3 units. White =
    /// open, dark = occluded (next to and under the boxes).
    /// </summary>
    public static RgbaImage AmbientOcclusionFloor()
    {
        // Fixed directions over the hemisphere: a 9x9 grid on the upper cube faces' projection, normalised.
        var directions = new List<(double X, double Y, double Z)>();
        for (int i = 0; i < 9; i++)
            for (int j = 0; j < 9; j++)
            {
                double dx = (i - 4) / 4.0, dz = (j - 4) / 4.0;
                double r2 = dx * dx + dz * dz;
                if (r2 > 1) continue;
                // A point of the unit disc lifted onto the hemisphere: cosine-weighted (Malley's method).
                directions.Add((dx, Math.Sqrt(1 - r2), dz));
            }
        var image = new RgbaImage(AoSize, AoSize);
        for (int row = 0; row < AoSize; row++)
            for (int col = 0; col < AoSize; col++)
            {
                double x = -FloorHalf + (col + 0.5) * 2 * FloorHalf / AoSize, z = -FloorHalf + (row + 0.5) * 2 * FloorHalf / AoSize;
                int open = 0;
                bool under = AoBoxes.Any(b => x >= b.X && x <= b.X + b.W && z >= b.Z && z <= b.Z + b.D);
                if (!under)
                    foreach (var d in directions)
                    {
                        double length = Math.Sqrt(d.X * d.X + d.Y * d.Y + d.Z * d.Z);
                        if (!AoBoxes.Any(b => RayHitsBox(x, z, d.X / length, d.Y / length, d.Z / length, b, 3))) open++;
                    }
                byte v = Byte(0.15 + 0.85 * open / directions.Count);
                image[col, row] = (v, v, v, 255);
            }
        return image;
    }

    /// <summary>Slab test of the ray from (x, 0, z) along (dx, dy, dz) against a box, up to <paramref name="reach"/>.</summary>
    static bool RayHitsBox(double x, double z, double dx, double dy, double dz, (double X, double Z, double W, double D, double H) b, double reach)
    {
        double near = 0, far = reach;
        bool Slab(double origin, double dir, double min, double max)
        {
            if (Math.Abs(dir) < 1e-12) return origin >= min && origin <= max;
            double t0 = (min - origin) / dir, t1 = (max - origin) / dir;
            if (t0 > t1) (t0, t1) = (t1, t0);
            near = Math.Max(near, t0);
            far = Math.Min(far, t1);
            return near <= far;
        }
        return Slab(x, dx, b.X, b.X + b.W) && Slab(0, dy, 0, b.H) && Slab(z, dz, b.Z, b.Z + b.D);
    }

    // ---- sprites ------------------------------------------------------------------------------------------

    /// <summary>
    /// 64x64 fire sprite for additive blending: a soft round glow, white-yellow in the middle, orange to red and
    /// black at the rim. The colour is already multiplied by the glow's strength (black adds nothing), and alpha
    /// carries the same strength for drawing it with <c>SrcAlpha, One</c> or as a point sprite.
    /// </summary>
    public static RgbaImage Fire()
    {
        var image = new RgbaImage(64, 64);
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++)
            {
                double dx = (x + 0.5 - 32) / 32, dy = (y + 0.5 - 32) / 32;
                double d2 = dx * dx + dy * dy;
                double glow = d2 >= 1 ? 0 : (1 - d2) * (1 - d2);
                image[x, y] = (Byte(glow * 1.2), Byte(glow * glow * 1.1), Byte(glow * glow * glow * 0.8), Byte(glow));
            }
        return image;
    }

    /// <summary>128x128 tree sprite: a conifer of three green tiers on a brown trunk, standing on the bottom edge; the rest transparent.</summary>
    public static RgbaImage Tree()
    {
        var c = new Canvas(128, 128);
        c.Rect(58, 96, 12, 32, new Canvas.Rgba(100, 65, 35));
        c.Polygon(new Canvas.Rgba(25, 95, 40), 64, 40, 112, 104, 16, 104);
        c.Polygon(new Canvas.Rgba(35, 115, 45), 64, 20, 102, 76, 26, 76);
        c.Polygon(new Canvas.Rgba(50, 135, 55), 64, 2, 90, 50, 38, 50);
        return c.ToImage();
    }
}
