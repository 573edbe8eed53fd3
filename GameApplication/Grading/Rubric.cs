using System.Globalization;
using GameFramework.Imaging;

namespace GameApplication.Grading;

/// <summary>One property of a student's picture that an open-ended exercise asks for, and whether the frames have it.</summary>
/// <param name="Name">Short name shown in the report, e.g. "small".</param>
/// <param name="Rule">The property, in the book's terms, e.g. "each cube scaled 0.05 or less".</param>
/// <param name="Detail">What was measured, e.g. "blue 41x38 px (bound 70x53)".</param>
public sealed record RubricItem(string Name, string Rule, bool Passed, string Detail);

/// <summary>
/// Rubric checks for the exercises whose wording allows many right pictures ("three cubes ... at different
/// places"): each item is computed from the student's own frames alone (never a pixel diff with the reference),
/// by finding the solid blobs of a colour class and measuring them. <see cref="For"/> says which exercises are
/// judged this way; every other exercise is judged exactly (docs/exercises.md has the split and why).
/// </summary>
public static class Rubric
{
    /// <summary>The rubric of an exercise, or null when it is judged by pixel equality with the reference.</summary>
    public static Func<IReadOnlyList<(int Frame, RgbaImage Image)>, IReadOnlyList<RubricItem>>? For(string exerciseId) => exerciseId switch
    {
        "matrix-stack" => MatrixStack,
        "parent-child" => ParentChild,
        "ortho-aspect" => OrthoAspect,
        _ => null,
    };

    /// <summary>The exercises judged by a rubric.</summary>
    public static readonly IReadOnlyList<string> Exercises = ["matrix-stack", "ortho-aspect", "parent-child"];

    static string F(FormattableString s) => s.ToString(CultureInfo.InvariantCulture);

    static RgbaImage Frame(IReadOnlyList<(int Frame, RgbaImage Image)> frames, int n) =>
        frames.FirstOrDefault(f => f.Frame == n).Image ?? throw new ArgumentException($"no frame {n}");

    // ---- 1.5.6 matrix-stack ------------------------------------------------------------------------------

    /// <summary>
    /// "Render three cubes, red, blue and green, at different places, each between PushMatrix and PopMatrix
    /// (scale 0.05 or less, translations under 0.5)." The starter's view has no projection (identity) after
    /// LookAt from (0.5, 0.5, 0.5): a rotation, so a point at distance t from the origin lands within t of the
    /// screen centre in NDC, and a cube of scale s (half-side s) spans at most 2·s·√3 NDC units: at 800x600 at
    /// most 69x52 pixels for s = 0.05.
    /// </summary>
    static IReadOnlyList<RubricItem> MatrixStack(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var image = Frame(frames, 0);
        var cubes = new (string Name, Blob? Blob)[]
        {
            ("red", Blob.Largest(image, (r, g, b) => r >= 200 && g <= 60 && b <= 60, erode: 2)),
            ("green", Blob.Largest(image, (r, g, b) => g >= 200 && r <= 60 && b <= 60, erode: 2)),
            ("blue", Blob.Largest(image, (r, g, b) => b >= 200 && r <= 60 && g <= 60, erode: 2)),
        };
        var items = new List<RubricItem>();
        foreach (var (name, blob) in cubes)
            items.Add(new($"{name} cube", $"a solid {name} cube is on screen", blob is { Area: >= 30 },
                blob == null ? $"no solid {name} area (thin lines such as the axes do not count)" : F($"{name} {blob.Width}x{blob.Height} px at ({blob.CenterX:0},{blob.CenterY:0})")));
        var found = cubes.Where(c => c.Blob is { Area: >= 30 }).Select(c => (c.Name, Blob: c.Blob!)).ToList();

        double maxW = 2 * 0.05 * Math.Sqrt(3) * image.Width / 2 + 2, maxH = 2 * 0.05 * Math.Sqrt(3) * image.Height / 2 + 2;
        var big = found.Where(c => c.Blob.Width > maxW || c.Blob.Height > maxH).ToList();
        items.Add(new("small", "each cube scaled 0.05 or less", found.Count > 0 && big.Count == 0,
            F($"bound {maxW:0}x{maxH:0} px; ") + string.Join(", ", found.Select(c => $"{c.Name} {c.Blob.Width}x{c.Blob.Height}"))));

        // The centre of a cube's picture is its centre's projection (the view is orthographic); 0.5 plus the slack of
        // a pixel for rasterisation.
        var far = found.Where(c => NdcDistance(c.Blob, image) > 0.5 + 2.0 / image.Height).ToList();
        items.Add(new("near the origin", "each cube translated less than 0.5 from the origin", found.Count > 0 && far.Count == 0,
            string.Join(", ", found.Select(c => F($"{c.Name} {NdcDistance(c.Blob, image):0.00}")))+ " (NDC distance from the centre, bound 0.5)"));

        var overlapping = (from a in found from b in found where string.CompareOrdinal(a.Name, b.Name) < 0 && a.Blob.Overlaps(b.Blob) select $"{a.Name}/{b.Name}").ToList();
        items.Add(new("different places", "no two cubes overlap", found.Count == 3 && overlapping.Count == 0,
            overlapping.Count == 0 ? (found.Count == 3 ? "three separate cubes" : "fewer than three cubes") : "overlapping: " + string.Join(", ", overlapping)));
        return items;
    }

    static double NdcDistance(Blob blob, RgbaImage image)
    {
        double x = (blob.CenterX - image.Width / 2.0) / (image.Width / 2.0), y = (blob.CenterY - image.Height / 2.0) / (image.Height / 2.0);
        return Math.Sqrt(x * x + y * y);
    }

    // ---- 1.5.9.1 parent-child ----------------------------------------------------------------------------

    /// <summary>
    /// "Add Earth and its moon to the sun, Mars, Phobos and Deimos": each child is placed in its parent's frame,
    /// so a moon is drawn next to its planet (within a few of the planet's radii: the book's moons orbit at 2 to 3
    /// radii) and is smaller than it, and the planets are smaller than the sun.
    /// </summary>
    static IReadOnlyList<RubricItem> ParentChild(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var image = Frame(frames, 0);
        var sun = Blob.Largest(image, (r, g, b) => r >= 200 && g >= 200 && b <= 90, erode: 1);
        var mars = Blob.Largest(image, (r, g, b) => r >= 150 && g <= 110 && b <= 90 && r - g >= 80, erode: 1);
        var earth = Blob.Largest(image, (r, g, b) => b >= 180 && r <= 80 && b - g >= 60, erode: 1);
        var moons = Blob.All(image, (r, g, b) => r >= 150 && g >= 150 && b >= 150 && Math.Max(r, Math.Max(g, b)) - Math.Min(r, Math.Min(g, b)) <= 40, erode: 1)
            .Where(m => m.Area >= 6).ToList();
        var items = new List<RubricItem>
        {
            new("sun", "a yellow sun", sun != null, sun == null ? "no yellow body" : Describe("sun", sun)),
            new("earth", "a blue Earth, apart from the sun and smaller", earth != null && sun != null && !earth.Overlaps(sun) && earth.Area < sun.Area,
                earth == null ? "no blue body" : Describe("earth", earth) + (sun != null && earth.Overlaps(sun) ? ", overlapping the sun" : "")),
        };
        items.Add(MoonsOf("the moon", "the Moon next to Earth, smaller than it (placed in Earth's frame)", earth, 1, moons, [mars, sun]));
        // Of Mars's two moons one may be behind Mars (the reference's Deimos is): one is enough.
        items.Add(MoonsOf("mars's moons", "Phobos or Deimos next to Mars, smaller than it", mars, 1, moons, [earth, sun]));
        return items;
    }

    /// <summary>At least <paramref name="count"/> light bodies smaller than the planet, nearer it than any other body and within four of its radii.</summary>
    static RubricItem MoonsOf(string name, string rule, Blob? planet, int count, List<Blob> moons, Blob?[] others)
    {
        if (planet == null) return new(name, rule, false, "the planet is missing");
        double radius = Math.Max(planet.Width, planet.Height) / 2.0;
        var near = moons.Where(m => m.Area < planet.Area && m.DistanceTo(planet) <= 4 * radius
            && others.All(o => o == null || m.DistanceTo(planet) < m.DistanceTo(o))).ToList();
        return new(name, rule, near.Count >= count,
            F($"{near.Count} light bod{(near.Count == 1 ? "y" : "ies")} within {4 * radius:0} px of the planet at ({planet.CenterX:0},{planet.CenterY:0}), {count} wanted"));
    }

    static string Describe(string name, Blob b) => F($"{name} {b.Width}x{b.Height} px at ({b.CenterX:0},{b.CenterY:0})");

    // ---- 1.5.7 ortho-aspect ------------------------------------------------------------------------------

    /// <summary>
    /// "Multiply left and right by width / height and compare": with the correction the cube keeps its shape, without
    /// it the picture is stretched sideways by the window's aspect. The reference's script presses A at update 10, so
    /// frame 0 is corrected and frame 30 is not: the cube's width/height ratio must grow by the frame's width/height
    /// (4:3 at 800x600), whatever the cube's colour, size or orientation.
    /// </summary>
    static IReadOnlyList<RubricItem> OrthoAspect(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var on = Frame(frames, 0);
        var off = Frame(frames, 30);
        static bool Saturated(int r, int g, int b) => Math.Max(r, Math.Max(g, b)) - Math.Min(r, Math.Min(g, b)) >= 90;
        var cubeOn = Blob.Largest(on, Saturated, erode: 1);
        var cubeOff = Blob.Largest(off, Saturated, erode: 1);
        var items = new List<RubricItem>
        {
            new("cube", "a coloured cube in frame 0 and in frame 30", cubeOn is { Area: >= 50 } && cubeOff is { Area: >= 50 },
                $"frame 0: {(cubeOn == null ? "none" : Describe("cube", cubeOn))}; frame 30: {(cubeOff == null ? "none" : Describe("cube", cubeOff))}"),
        };
        if (cubeOn == null || cubeOff == null)
        {
            items.Add(new("aspect", "A toggles the correction: the cube's width/height grows by the window's aspect", false, "no cube to measure"));
            return items;
        }
        double aspect = on.Width / (double)on.Height;
        double ratio = (cubeOff.Width / (double)cubeOff.Height) / (cubeOn.Width / (double)cubeOn.Height);
        // A pixel of rasterisation on each edge of a cube some 100 px across: 4 % either way.
        bool within = Math.Abs(ratio / aspect - 1) <= 0.04;
        items.Add(new("aspect", "A toggles the correction: the cube's width/height grows by the window's aspect (width / height)", within,
            F($"width/height {cubeOn.Width}/{cubeOn.Height} in frame 0, {cubeOff.Width}/{cubeOff.Height} in frame 30: x{ratio:0.000}, the window's aspect is {aspect:0.000}")));
        return items;
    }
}

/// <summary>A connected area of pixels of one colour class: its bounding box, centre and pixel count.</summary>
public sealed class Blob
{
    public int MinX { get; private set; } = int.MaxValue;
    public int MinY { get; private set; } = int.MaxValue;
    public int MaxX { get; private set; } = int.MinValue;
    public int MaxY { get; private set; } = int.MinValue;
    public int Area { get; private set; }
    public int Width => MaxX - MinX + 1;
    public int Height => MaxY - MinY + 1;
    public double CenterX => (MinX + MaxX + 1) / 2.0;
    public double CenterY => (MinY + MaxY + 1) / 2.0;

    public bool Overlaps(Blob other) => MinX <= other.MaxX && other.MinX <= MaxX && MinY <= other.MaxY && other.MinY <= MaxY;

    public double DistanceTo(Blob other) => Math.Sqrt(Math.Pow(CenterX - other.CenterX, 2) + Math.Pow(CenterY - other.CenterY, 2));

    void Add(int x, int y)
    {
        MinX = Math.Min(MinX, x); MaxX = Math.Max(MaxX, x);
        MinY = Math.Min(MinY, y); MaxY = Math.Max(MaxY, y);
        Area++;
    }

    public static Blob? Largest(RgbaImage image, Func<int, int, int, bool> colour, int erode) =>
        All(image, colour, erode).MaxBy(b => b.Area);

    /// <summary>
    /// The 4-connected areas of pixels of <paramref name="colour"/> that survive an erosion by <paramref name="erode"/>
    /// pixels (which removes lines up to 2·erode pixels wide, such as the grid and the axes), each grown back by
    /// the same amount and measured on the pixels of the colour.
    /// </summary>
    public static List<Blob> All(RgbaImage image, Func<int, int, int, bool> colour, int erode)
    {
        int w = image.Width, h = image.Height;
        var mask = new bool[w * h];
        for (int i = 0; i < w * h; i++) mask[i] = colour(image.Pixels[4 * i], image.Pixels[4 * i + 1], image.Pixels[4 * i + 2]);
        var core = mask;
        for (int pass = 0; pass < erode; pass++)
        {
            var next = new bool[w * h];
            for (int y = 1; y < h - 1; y++)
                for (int x = 1; x < w - 1; x++)
                {
                    int i = y * w + x;
                    next[i] = core[i] && core[i - 1] && core[i + 1] && core[i - w] && core[i + w];
                }
            core = next;
        }
        var seen = new bool[w * h];
        var blobs = new List<Blob>();
        var stack = new Stack<int>();
        for (int start = 0; start < w * h; start++)
        {
            if (!core[start] || seen[start]) continue;
            var blob = new Blob();
            seen[start] = true;
            stack.Push(start);
            while (stack.Count > 0)
            {
                int i = stack.Pop(), x = i % w, y = i / w;
                blob.Add(x, y);
                foreach (int j in (ReadOnlySpan<int>)[x > 0 ? i - 1 : -1, x < w - 1 ? i + 1 : -1, y > 0 ? i - w : -1, y < h - 1 ? i + w : -1])
                    if (j >= 0 && core[j] && !seen[j]) { seen[j] = true; stack.Push(j); }
            }
            // Grow back over the eroded rim and count the colour's pixels there.
            var grown = new Blob();
            for (int y = Math.Max(0, blob.MinY - erode); y <= Math.Min(h - 1, blob.MaxY + erode); y++)
                for (int x = Math.Max(0, blob.MinX - erode); x <= Math.Min(w - 1, blob.MaxX + erode); x++)
                    if (mask[y * w + x]) grown.Add(x, y);
            blobs.Add(grown);
        }
        return blobs;
    }
}
