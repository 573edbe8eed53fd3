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
        .. SkyFaces.Select(f => (f.Name, SkyFace(f.Forward, f.Up, f.Label), false)),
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

    /// <summary>Directions per texel of the AO map: a <see cref="AoGrid"/>² grid over the unit disc, the cells
    /// inside it (about 800).</summary>
    public const int AoGrid = 32;

    /// <summary>
    /// 128x128 ambient-occlusion map of the floor [−4, 4]² (texel column = x, row = z, row 0 at z = −4): for each
    /// texel, the cosine-weighted fraction of the sky hemisphere not hidden by a box within 3 units. White =
    /// open, dark = occluded (next to and under the boxes).
    /// <para>The directions are the cells of a 32×32 grid over the unit disc, each jittered inside its cell and
    /// lifted onto the hemisphere (Malley's method: cosine-weighted), about 800 of them, and every texel turns the
    /// whole set about the vertical by its own seeded angle. With one fixed set for every texel (the first version
    /// had 69) neighbouring texels lose the same directions behind a box edge at the same distance, and the map
    /// shows contour bands; turned per texel, the steps become a fine grain below one grey level.</para>
    /// </summary>
    public static RgbaImage AmbientOcclusionFloor()
    {
        var directions = new List<(double X, double Y, double Z)>();
        for (int i = 0; i < AoGrid; i++)
            for (int j = 0; j < AoGrid; j++)
            {
                double dx = (i + Hash(i, j, 81)) * 2 / AoGrid - 1, dz = (j + Hash(i, j, 82)) * 2 / AoGrid - 1;
                double r2 = dx * dx + dz * dz;
                if (r2 > 1) continue;
                directions.Add((dx, Math.Sqrt(1 - r2), dz)); // already unit length
            }
        var image = new RgbaImage(AoSize, AoSize);
        for (int row = 0; row < AoSize; row++)
            for (int col = 0; col < AoSize; col++)
            {
                double x = -FloorHalf + (col + 0.5) * 2 * FloorHalf / AoSize, z = -FloorHalf + (row + 0.5) * 2 * FloorHalf / AoSize;
                int open = 0;
                bool under = AoBoxes.Any(b => x >= b.X && x <= b.X + b.W && z >= b.Z && z <= b.Z + b.D);
                if (!under)
                {
                    // The texel's turn about Y as a unit (cos, sin) pair from two seeded numbers, without trigonometry.
                    double c, s, l2;
                    int k = 0;
                    do
                    {
                        c = Hash(col, row, 83 + k) * 2 - 1;
                        s = Hash(col, row, 183 + k) * 2 - 1;
                        l2 = c * c + s * s;
                        k++;
                    } while (l2 > 1 || l2 < 0.01);
                    double length = Math.Sqrt(l2);
                    c /= length;
                    s /= length;
                    foreach (var d in directions)
                    {
                        double dx = c * d.X - s * d.Z, dz = s * d.X + c * d.Z;
                        bool hidden = false;
                        foreach (var b in AoBoxes)
                            if (RayHitsBox(x, z, dx, d.Y, dz, b, 3)) { hidden = true; break; }
                        if (!hidden) open++;
                    }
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

    // ---- the sky cube map ---------------------------------------------------------------------------------

    /// <summary>The six faces of the cube-map-sky scene in GL's order (+X, −X, +Y, −Y, +Z, −Z), each with the
    /// direction it looks along and the direction its rows run down (GL's cube-map layout: texel (x, y) of a face
    /// is the direction forward + s·right + t·down, right = forward × down, s and t from −1 to 1).</summary>
    public static readonly (string Name, (double X, double Y, double Z) Forward, (double X, double Y, double Z) Up, string Label)[] SkyFaces =
    [
        ("sky_posx.png", (1, 0, 0), (0, -1, 0), "+X"),
        ("sky_negx.png", (-1, 0, 0), (0, -1, 0), "-X"),
        ("sky_posy.png", (0, 1, 0), (0, 0, 1), "+Y"),
        ("sky_negy.png", (0, -1, 0), (0, 0, -1), "-Y"),
        ("sky_posz.png", (0, 0, 1), (0, -1, 0), "+Z"),
        ("sky_negz.png", (0, 0, -1), (0, -1, 0), "-Z"),
    ];

    public const int SkySize = 128;

    /// <summary>The colour of the faces' names: a red nothing else in the sky has.</summary>
    public static readonly (byte R, byte G, byte B) LetterColour = (230, 31, 26);

    /// <summary>Where the sky's sun is: up 33°, behind the cube-map scenes' camera and to its right.</summary>
    public static readonly (double X, double Y, double Z) SunDirection = Unit(0.45, 0.6, 0.75);

    /// <summary>The sun's disc: directions within about 6.5° of <see cref="SunDirection"/> (cosine above this).</summary>
    public const double SunDisc = 0.9935;

    static (double X, double Y, double Z) Unit(double x, double y, double z)
    {
        double l = Math.Sqrt(x * x + y * y + z * z);
        return (x / l, y / l, z / l);
    }

    static (double X, double Y, double Z) Cross((double X, double Y, double Z) a, (double X, double Y, double Z) b) =>
        (a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    static double Dot((double X, double Y, double Z) a, (double X, double Y, double Z) b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    /// <summary>
    /// One 128x128 face of the sky, each texel coloured by the direction it stands for, so the six faces join
    /// without seams: above the horizon a blue gradient with clouds and the sun, below it a brown ground of 1-unit
    /// checks (a plane one unit down, fading into the distance), and the face's own name ("+X" … "−Z") in big
    /// red letters on the ground of the side faces and in the middle of the top and bottom ones. The letters are
    /// stored as they read from <b>inside</b> the cube (mirrored in the picture file), so the sky box shows them
    /// the right way round and a mirror shows them reversed, as mirrors do.
    /// </summary>
    public static RgbaImage SkyFace((double X, double Y, double Z) forward, (double X, double Y, double Z) up, string label)
    {
        var right = Cross(forward, up);
        // The viewer reading the label: facing the face with the world's up (the sides), or facing −Z while
        // looking up or down (the top and bottom). Its right and down, in world directions.
        bool side = forward.Y == 0;
        var viewerDown = side ? (0.0, -1.0, 0.0) : (0.0, 0.0, 1.0);
        var viewerRight = Cross(forward, (-viewerDown.Item1, -viewerDown.Item2, -viewerDown.Item3));
        const double cell = 0.08;                                  // one font cell, in face units (2 across)
        double labelWidth = (6 * label.Length - 1) * cell, labelTop = side ? 0.08 : -3.5 * cell;
        var image = new RgbaImage(SkySize, SkySize);
        for (int y = 0; y < SkySize; y++)
            for (int x = 0; x < SkySize; x++)
            {
                double s = (x + 0.5) / SkySize * 2 - 1, t = (y + 0.5) / SkySize * 2 - 1;
                var d = Unit(forward.X + s * right.X + t * up.X, forward.Y + s * right.Y + t * up.Y, forward.Z + s * right.Z + t * up.Z);
                double r, g, b;
                if (d.Y >= 0)
                {
                    (r, g, b) = (0.95 - 0.75 * d.Y, 0.85 - 0.45 * d.Y, 0.7 + 0.3 * d.Y);   // horizon glow to deep blue
                    if (d.Y > 0.04)
                    {
                        // Clouds on a plane above: value noise of the point where the ray meets it, thinning to the horizon.
                        double cx = d.X / d.Y * 1.5 + 100, cz = d.Z / d.Y * 1.5 + 100;
                        double n = (4 * Noise(cx, cz, 64, 91) + 2 * Noise(cx * 2, cz * 2, 128, 92) + Noise(cx * 4, cz * 4, 256, 93)) / 7;
                        double cloud = Math.Clamp((n - 0.52) * 5, 0, 1) * Math.Clamp((d.Y - 0.04) * 6, 0, 1);
                        (r, g, b) = (r + (0.97 - r) * cloud, g + (0.97 - g) * cloud, b + (0.98 - b) * cloud);
                    }
                    double sun = Dot(d, SunDirection);
                    if (sun > SunDisc) (r, g, b) = (1.0, 0.97, 0.75);
                    else if (sun > 0.97)
                    {
                        double glow = (sun - 0.97) / (SunDisc - 0.97);
                        glow *= glow;
                        (r, g, b) = (r + (1 - r) * glow, g + (0.95 - g) * glow, b + (0.7 - b) * glow);
                    }
                }
                else
                {
                    // A plane one unit down in 1-unit checks, fading to their mean colour past 6 units (no moiré).
                    double gx = d.X / -d.Y, gz = d.Z / -d.Y, distance = Math.Sqrt(gx * gx + gz * gz);
                    double check = (Math.Floor(gx) + Math.Floor(gz)) % 2 == 0 ? 1 : -1;
                    double fade = Math.Clamp((12 - distance) / 6, 0, 1);
                    double v = 0.5 + 0.5 * check * fade;
                    (r, g, b) = (0.36 + 0.12 * v, 0.23 + 0.08 * v, 0.1 + 0.05 * v);
                }
                // The face's name, in font cells of the reading viewer's right and down.
                double a = s * Dot(right, viewerRight) + t * Dot(up, viewerRight);
                double down = s * Dot(right, viewerDown) + t * Dot(up, viewerDown);
                int col = (int)Math.Floor((a + labelWidth / 2) / cell), row = (int)Math.Floor((down - labelTop) / cell);
                if (col >= 0 && row >= 0 && row < 7 && col < 6 * label.Length && col % 6 < 5
                    && Font.Glyph(label[col / 6])[row][col % 6] == '#')
                    (r, g, b) = (LetterColour.R / 255.0, LetterColour.G / 255.0, LetterColour.B / 255.0);
                image[x, y] = (Byte(r), Byte(g), Byte(b), 255);
            }
        return image;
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
