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
        "polygon-modes" => PolygonModes,
        "culling" => Culling,
        "polygon-smooth" => PolygonSmooth,
        "solar-system" or "solar-system-custom" => SolarSystem,
        _ => null,
    };

    /// <summary>The exercises judged by a rubric.</summary>
    public static readonly IReadOnlyList<string> Exercises =
        ["culling", "matrix-stack", "ortho-aspect", "parent-child", "polygon-modes", "polygon-smooth", "solar-system", "solar-system-custom"];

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
    // ---- shapes on a cleared window (1.4.7) ---------------------------------------------------------------

    /// <summary>The clear colour: the commonest pixel of the frame.</summary>
    static (int R, int G, int B) Background(RgbaImage image)
    {
        var counts = new Dictionary<int, int>();
        for (int i = 0; i < image.Width * image.Height; i += 7) // a sample is plenty: the clear colour covers most of the frame
        {
            int key = image.Pixels[4 * i] << 16 | image.Pixels[4 * i + 1] << 8 | image.Pixels[4 * i + 2];
            counts[key] = counts.GetValueOrDefault(key) + 1;
        }
        int bg = counts.MaxBy(c => c.Value).Key;
        return (bg >> 16 & 255, bg >> 8 & 255, bg & 255);
    }

    /// <summary>A pixel that is not the clear colour (by more than 40 in a channel: what is drawn, whatever its colour).</summary>
    static Func<int, int, int, bool> Drawn((int R, int G, int B) bg) =>
        (r, g, b) => Math.Abs(r - bg.R) > 40 || Math.Abs(g - bg.G) > 40 || Math.Abs(b - bg.B) > 40;

    /// <summary>The drawn shapes of a frame, 8-connected (a one-pixel diagonal edge is one shape).</summary>
    static List<Blob> Shapes(RgbaImage image) => Blob.All(image, Drawn(Background(image)), erode: 0, eightConnected: true);

    /// <summary>How much of its bounding box a shape fills: 1 for an upright filled square, 0.5 for a filled diamond or
    /// at most 0.5 for any filled triangle, a few hundredths for an outline.</summary>
    static double Fill(Blob b) => b.Area / (double)(b.Width * b.Height);

    static readonly int[] Windings = [0, 1];

    static bool IsPoint(Blob b) => b.Width <= 4 && b.Height <= 4;

    static bool IsTriangle(Blob b) => b.Area >= 200 && Fill(b) is >= 0.2 and <= 0.56;

    /// <summary>
    /// "Draw five squares, each with Begin(Polygon) and four vertices within -1..1 at z = 0, giving each a different polygon
    /// mode in this order: Front Line, Back Point, FrontAndBack Fill, Back Line, FrontAndBack Line." Where the squares
    /// go, how big and which way round they are wound is left open. The modes accumulate per face: square 1 shows as an
    /// outline when wound counter-clockwise (front) or filled when clockwise (back, still Fill); square 2 as an outline or
    /// as four points; square 3 filled; square 4 filled or an outline; square 5 an outline. So the picture holds five
    /// shapes whose kinds (filled, outline, points) are one of the mixes those windings give: 2 filled and 3 outlines
    /// for the reference's counter-clockwise squares, 2 filled, 2 outlines and 1 of points when all are clockwise.
    /// </summary>
    static IReadOnlyList<RubricItem> PolygonModes(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var image = Frame(frames, 0);
        var shapes = Shapes(image);
        var points = shapes.Where(IsPoint).ToList();
        var filled = shapes.Where(b => !IsPoint(b) && Fill(b) >= 0.3).ToList();
        var outlines = shapes.Where(b => !IsPoint(b) && Fill(b) < 0.3).ToList();
        int pointSquares = (points.Count + 3) / 4;
        int squares = filled.Count + outlines.Count + pointSquares;
        string counted = F($"{filled.Count} filled, {outlines.Count} outline(s), {points.Count} point(s) ({pointSquares} square(s) of points)");
        var items = new List<RubricItem>
        {
            new("five squares", "five squares are drawn (a square of points shows as its four corners)", squares == 5, counted),
        };
        var onScreen = shapes.Where(b => b.MinX > 0 && b.MinY > 0 && b.MaxX < image.Width - 1 && b.MaxY < image.Height - 1).Count();
        items.Add(new("within -1..1", "every square lies inside the window (vertices within -1..1)", shapes.Count > 0 && onScreen == shapes.Count,
            F($"{shapes.Count - onScreen} of {shapes.Count} shape(s) touch the window's edge")));
        // Square by square, the kind each winding gives: 1 outline|filled, 2 outline|points, 3 filled, 4 filled|outline, 5 outline.
        var mixes = (from a in Windings from b in Windings from c in Windings
                     select (Filled: 1 + a + c, Outlines: 1 + (1 - a) + (1 - b) + (1 - c), Points: b)).Distinct().ToList();
        bool modes = mixes.Contains((filled.Count, outlines.Count, pointSquares)) && (pointSquares == 0 || points.Count == 4);
        items.Add(new("modes in order", "the squares show as the five modes in the book's order leave them (modes accumulate per face)", modes,
            counted + "; possible: " + string.Join(", ", mixes.OrderBy(m => m.Points).ThenBy(m => m.Filled).Select(m => $"{m.Filled}/{m.Outlines}/{m.Points}")) + " (filled/outlines/points)"));
        return items;
    }

    /// <summary>
    /// "Define a polygon with 3 points counter-clockwise. Enable culling: it shows. Add GL.FrontFace(Cw): it disappears."
    /// Where the triangle is and its colour are open. The script presses Space (FrontFace Ccw to Cw) at update 10, so
    /// frame 0 shows a filled triangle and frame 30 shows nothing drawn.
    /// </summary>
    static IReadOnlyList<RubricItem> Culling(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var before = Frame(frames, 0);
        var after = Frame(frames, 30);
        var triangle = Shapes(before).MaxBy(b => b.Area);
        var left = Shapes(after).Sum(b => b.Area);
        bool shows = triangle != null && IsTriangle(triangle);
        return
        [
            new("triangle shows", "frame 0 (FrontFace Ccw, culling on): a filled triangle", shows,
                triangle == null ? "nothing drawn" : F($"largest shape {triangle.Width}x{triangle.Height} px, {triangle.Area} px, fills {Fill(triangle):0.00} of its box (a triangle: 0.2 to 0.56)")),
            new("culled", "frame 30 (after Space: FrontFace Cw): the triangle is culled, nothing is drawn", shows && left <= triangle!.Area / 50,
                F($"{left} px drawn in frame 30") + (triangle != null ? F($" against {triangle.Area} in frame 0") : "")),
        ];
    }

    /// <summary>
    /// "Disable polygon smoothing and draw a triangle on the left; enable it and draw one on the right." The triangles'
    /// shape, size and colour are open. Mesa's software renderer does not smooth polygons, so the edges themselves cannot
    /// be judged from its frames: the rubric holds the two triangles and their sides.
    /// </summary>
    static IReadOnlyList<RubricItem> PolygonSmooth(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var image = Frame(frames, 0);
        var triangles = Shapes(image).Where(b => b.Area >= 200).ToList();
        double middle = image.Width / 2.0;
        var onLeft = triangles.Where(t => t.CenterX < middle).ToList();
        var onRight = triangles.Where(t => t.CenterX >= middle).ToList();
        return
        [
            new("two triangles", "two filled triangles", triangles.Count == 2 && triangles.All(IsTriangle),
                F($"{triangles.Count} shape(s): ") + string.Join(", ", triangles.Select(t => F($"{t.Width}x{t.Height} px filling {Fill(t):0.00} of its box")))),
            new("left and right", "one triangle on the left half, one on the right", onLeft.Count == 1 && onRight.Count == 1,
                F($"{onLeft.Count} on the left, {onRight.Count} on the right")),
        ];
    }

    // ---- 1.5.11 solar-system ------------------------------------------------------------------------------

    /// <summary>
    /// "Draw a grid, and on top a small solar system. Only one sun, stationary; at least two planets, each circling the
    /// sun; every planet at least one moon, circling the planet. They can look identical [to mine] or be different."
    /// Colours, sizes, orbits, speeds and the camera are open. From the three golden frames (0, 90 and 300 updates):
    /// the sun is the largest body of frame 0 and does not leave its place; at least two bodies each have a smaller
    /// body next to them (nearer them than the sun); the bodies move between the frames; thin lines (the grid) are drawn.
    /// </summary>
    static IReadOnlyList<RubricItem> SolarSystem(IReadOnlyList<(int Frame, RgbaImage Image)> frames)
    {
        var bg = Background(frames[0].Image);
        var bodies = frames.Select(f => (f.Frame, Bodies: Bodies(f.Image, bg))).ToList();
        var sun = bodies[0].Bodies.FirstOrDefault();
        var items = new List<RubricItem>();
        if (sun == null)
        {
            items.Add(new("one stationary sun", "one sun that does not move", false, "no body in frame 0"));
            items.Add(new("planets with moons", "at least two planets, each with a moon", false, "no bodies"));
            items.Add(new("orbits", "the planets and moons move", false, "no bodies"));
        }
        else
        {
            // The sun's colour, from its centre pixel; in every frame its largest area of that colour stays inside the
            // box it had in frame 0 (a planet passing in front may hide part of it) and keeps most of its size.
            var image0 = frames[0].Image;
            int c = 4 * ((int)sun.CenterY * image0.Width + (int)sun.CenterX);
            var (sr, sg, sb) = (image0.Pixels[c], image0.Pixels[c + 1], image0.Pixels[c + 2]);
            bool SunColour(int r, int g, int b) => Math.Abs(r - sr) <= 30 && Math.Abs(g - sg) <= 30 && Math.Abs(b - sb) <= 30;
            var placed = frames.Select(f => (f.Frame, Sun: Blob.Largest(f.Image, SunColour, erode: 1))).ToList();
            var moved = placed.Where(p => p.Sun == null || p.Sun.MinX < sun.MinX - 3 || p.Sun.MaxX > sun.MaxX + 3 || p.Sun.MinY < sun.MinY - 3
                || p.Sun.MaxY > sun.MaxY + 3 || p.Sun.Area < sun.Area / 3).Select(p => p.Frame).ToList();
            items.Add(new("one stationary sun", "one sun, the largest body, that stays where it is", moved.Count == 0,
                Describe("sun", sun) + (moved.Count == 0 ? " in every frame" : $"; elsewhere in frame {string.Join(", ", moved)}")));

            // In each frame: a body with a smaller body next to it (within four of its radii, nearer it than the sun) is a
            // planet with a moon; the best frame counts (in another a moon may be behind its planet).
            var best = bodies.Select(f =>
            {
                var others = f.Bodies.Where(b => !b.Overlaps(sun)).ToList();
                var planets = others.Where(p => others.Any(m => m != p && m.Area < p.Area && m.DistanceTo(p) < m.DistanceTo(sun)
                    && m.DistanceTo(p) <= 2 * Math.Max(p.Width, p.Height))).ToList();
                return (f.Frame, Others: others.Count, Planets: planets.Count);
            }).MaxBy(f => f.Planets);
            items.Add(new("planets with moons", "at least two planets, each with a smaller moon next to it", best.Planets >= 2,
                F($"frame {best.Frame}: {best.Others} bod{(best.Others == 1 ? "y" : "ies")} apart from the sun, {best.Planets} with a moon")));

            // The bodies move: between consecutive frames some body is 3 pixels or more from every body of the next.
            var still = bodies.Zip(bodies.Skip(1), (a, b) => (a, b))
                .Where(p => !p.a.Bodies.Skip(1).Any(x => p.b.Bodies.Skip(1).All(y => x.DistanceTo(y) >= 3)) || p.a.Bodies.Count < 2)
                .Select(p => $"{p.a.Frame} to {p.b.Frame}").ToList();
            items.Add(new("orbits", "the planets and moons move from frame to frame", still.Count == 0,
                still.Count == 0 ? "the bodies move between frames 0, 90 and 300" : "nothing moved from frame " + string.Join(", ", still)));
        }
        // The grid: drawn pixels (by more than 12 in a channel: grid lines are often faint) outside every body.
        var first = frames[0].Image;
        int grid = 0;
        for (int y = 0; y < first.Height; y++)
            for (int x = 0; x < first.Width; x++)
            {
                int i = 4 * (y * first.Width + x);
                if (Math.Abs(first.Pixels[i] - bg.R) > 12 || Math.Abs(first.Pixels[i + 1] - bg.G) > 12 || Math.Abs(first.Pixels[i + 2] - bg.B) > 12)
                    if (!bodies[0].Bodies.Any(b => x >= b.MinX && x <= b.MaxX && y >= b.MinY && y <= b.MaxY)) grid++;
            }
        items.Add(new("grid", "a grid under the solar system (thin lines)", grid >= 2000, F($"{grid} px of thin lines in frame 0")));
        return items;
    }

    /// <summary>
    /// The solid bodies of a frame, largest first: areas of one colour (its top two bits per channel, so a moon of
    /// another colour in front of its planet is a body of its own), not the clear colour, that survive a one-pixel
    /// erosion (which removes the grid and the axes).
    /// </summary>
    static List<Blob> Bodies(RgbaImage image, (int R, int G, int B) bg)
    {
        static int Label(int r, int g, int b) => (r >> 6) << 4 | (g >> 6) << 2 | b >> 6;
        var drawn = Drawn(bg);
        var labels = new HashSet<int>();
        for (int i = 0; i < image.Width * image.Height; i++)
            if (drawn(image.Pixels[4 * i], image.Pixels[4 * i + 1], image.Pixels[4 * i + 2]))
                labels.Add(Label(image.Pixels[4 * i], image.Pixels[4 * i + 1], image.Pixels[4 * i + 2]));
        return labels.SelectMany(l => Blob.All(image, (r, g, b) => Label(r, g, b) == l && drawn(r, g, b), erode: 1))
            .Where(b => b.Area >= 6).OrderByDescending(b => b.Area).ToList();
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

    static readonly (int X, int Y)[] Four = [(-1, 0), (1, 0), (0, -1), (0, 1)];
    static readonly (int X, int Y)[] Eight = [(-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (1, -1), (-1, 1), (1, 1)];

    /// <summary>
    /// The 4-connected areas of pixels of <paramref name="colour"/> that survive an erosion by <paramref name="erode"/>
    /// pixels (which removes lines up to 2·erode pixels wide, such as the grid and the axes), each grown back by
    /// the same amount and measured on the pixels of the colour. <paramref name="eightConnected"/> joins diagonal
    /// neighbours too (a thin slanted edge is one area); with <paramref name="erode"/> 0 an area is its own pixels.
    /// </summary>
    public static List<Blob> All(RgbaImage image, Func<int, int, int, bool> colour, int erode, bool eightConnected = false)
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
                foreach (var (dx, dy) in eightConnected ? Eight : Four)
                {
                    int nx = x + dx, ny = y + dy, j = ny * w + nx;
                    if (nx >= 0 && nx < w && ny >= 0 && ny < h && core[j] && !seen[j]) { seen[j] = true; stack.Push(j); }
                }
            }
            if (erode == 0) { blobs.Add(blob); continue; }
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
