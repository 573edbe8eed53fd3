using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>
/// Independent checks of the 1.4 scenes at 400x300, probing where the NDC maths of the book's vertices puts each
/// primitive: col = (x + 1) * 200, row = (1 - y) * 150.
/// </summary>
// A test here reads what a scene prints with Console.SetOut, which is the whole process's.
[NonParallelizable]
public class PrimitiveSceneTests
{
    static readonly (int R, int G, int B) White = Pixels.White, Bg = Pixels.CadetBlue;

    static bool IsBackground(RgbaImage image, int x, int y)
    {
        var (r, g, b, _) = image[x, y];
        return (r, g, b) == Bg;
    }

    static int CountNonBackground(RgbaImage image)
    {
        int count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (!IsBackground(image, x, y)) count++;
        return count;
    }

    [Test]
    public void StateQueriesPrintVendorRendererAndVersionOnSeparateLines()
    {
        var output = new StringWriter();
        var previous = Console.Out;
        Console.SetOut(output);
        try { TestRender.Frame("state-queries", 0); }
        finally { Console.SetOut(previous); }
        var lines = output.ToString().Split('\n', StringSplitOptions.TrimEntries);
        Assert.That(lines.Length, Is.GreaterThanOrEqualTo(3));
        Assert.That(lines.Take(3), Has.All.Not.Empty);
        Assert.That(lines[2], Does.Match(@"^\d+\.\d+(\.\d+)?"), "the version string starts major.minor");
    }

    [Test]
    public void ErrorsAndHintsFindsBothDeliberateErrors()
    {
        var scene = new ErrorsAndHints();
        OffscreenHost.RenderFrame(() => scene, 0, 64, 64);
        Assert.That(scene.Found, Is.EqualTo(new[] { ErrorCode.InvalidValue, ErrorCode.InvalidOperation }));
    }

    /// <summary>Smoothing without blending draws the fan in two colours; blended, its edges are partly covered pixels
    /// between CadetBlue and white.</summary>
    [Test]
    public void ErrorsAndHintsFanHasSoftEdges()
    {
        var image = TestRender.Frame("errors-and-hints", 0);
        int white = 0, between = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                var (r, _, _, _) = image[x, y];
                if (r >= 250) white++;
                else if (r > Bg.R + 20) between++;
            }
        Assert.That(between, Is.GreaterThan(white / 2), $"{between} partly covered edge pixels beside {white} white ones: is the fan blended?");
    }

    /// <summary>The Point-mode square of polygon-modes-back shows its four corners as points of PointSize 6.</summary>
    [Test]
    public void BackPointModeCornersAreLargePoints()
    {
        var image = TestRender.Frame("polygon-modes-back", 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        foreach (var (cx, cy) in new[] { (-0.55f, -0.15f), (-0.25f, -0.15f), (-0.55f, 0.15f), (-0.25f, 0.15f) })
        {
            var (px, py) = TestRender.NdcToPixel(cx, cy, TestRender.GoldenWidth, TestRender.GoldenHeight);
            int lit = 0;
            for (int dy = -5; dy <= 5; dy++)
                for (int dx = -5; dx <= 5; dx++)
                    if (image[px + dx, py + dy].R == 255) lit++;
            Assert.That(lit, Is.InRange(25, 49), $"corner ({cx}, {cy}) near pixel ({px}, {py}): {lit} white pixels, a 6-px point has 36");
        }
    }

    /// <summary>What point-sizes' Teaches says: sizes 0.5..7.5 draw squares of 1, 1, 2, 3, 4, 5, 6 and 7 pixels.</summary>
    [Test]
    public void PointSizesDrawTheWidthsTheSceneNames()
    {
        var image = TestRender.Frame("point-sizes", 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        var widths = new List<int>();
        for (int x = 0; x < image.Width; x++)
        {
            int tallest = 0; // a point's width is its height: the longest white column run near the row y = 0
            for (int y = 280; y < 320; y++)
                if (image[x, y].R == 255) tallest++;
            if (tallest == 0) continue;
            if (x == 0 || Enumerable.Range(280, 40).All(y => image[x - 1, y].R != 255)) widths.Add(0);
            widths[^1]++;
        }
        Assert.That(widths, Is.EqualTo(new[] { 1, 1, 2, 3, 4, 5, 6, 7 }));
    }

    [Test]
    public void TwoPointsShowTwoWhitePixels()
    {
        var image = TestRender.Frame("points-two", 0);
        var (cx, cy) = TestRender.NdcToPixel(0, 0);
        var (tx, ty) = TestRender.NdcToPixel(0, 0.5f);
        Assert.That(Pixels.AnyNear(image, cx, cy, 1, White), Is.True, "the point at the centre");
        Assert.That(Pixels.AnyNear(image, tx, ty, 1, White), Is.True, "the point at (0, 0.5)");
        Assert.That(CountNonBackground(image), Is.EqualTo(2), "two one-pixel points and nothing else");
    }

    [TestCase("vertex-clipped")]
    [TestCase("triangle-degenerate")]
    public void NothingIsDrawn(string sceneId) =>
        Assert.That(CountNonBackground(TestRender.Frame(sceneId, 0)), Is.Zero);

    [Test]
    public void OnePointIsOneWhitePixelInTheMiddle()
    {
        var image = TestRender.Frame("point", 0);
        Assert.That(CountNonBackground(image), Is.EqualTo(1));
        Assert.That(Pixels.AnyNear(image, 200, 150, 1, White), Is.True);
    }

    [Test]
    public void PointSizesGrowAlongTheMiddle()
    {
        var image = TestRender.Frame("point-sizes", 0);
        // Points at x = -0.75 .. 0.75 (cols 50, 100, ... 350): sizes 2..8 px after rounding (±1).
        for (int i = 1; i < 8; i++)
        {
            int col = (int)((-1.0f + 0.25f * i + 1) * 200);
            int width = 0;
            for (int x = col - 8; x <= col + 8; x++) if (!IsBackground(image, x, 150) || !IsBackground(image, x, 149)) width++;
            Assert.That(width, Is.InRange(i, i + 2), $"point {i} at col {col}, requested size {0.5 + i}");
        }
        Assert.That(Pixels.AnyNear(image, 380, 150, 10, White), Is.False, "nothing right of the last point");
    }

    [Test]
    public void TheLineCrossesTheCentreDiagonally()
    {
        var image = TestRender.Frame("line", 0);
        // y = x / 2: rows 225 at col 0, 150 at col 200, 75 at col 400.
        foreach (var (x, y) in new[] { (2, 224), (100, 187), (200, 150), (300, 112), (397, 76) })
            Assert.That(Pixels.AnyNear(image, x, y, 1, White), Is.True, $"line near ({x},{y})");
        Pixels.AssertColor(image, 200, 100, Bg);
    }

    [Test]
    public void StippledColumnIsDashedAndTheOtherSolid()
    {
        var image = TestRender.Frame("lines-stipple", 0);
        int row = 150 - 1; // the y = 0 line, width 4.5: rows ~148..151
        Assert.That(Enumerable.Range(30, 120).All(x => !IsBackground(image, x, row)), Is.True, "left line is solid");
        // 0xAAAA, factor 2: 2 px off, 2 px on, repeating.
        var run = Enumerable.Range(230, 120).Select(x => IsBackground(image, x, row)).ToList();
        Assert.That(run.Count(b => b), Is.InRange(50, 70), "about half the right line is gaps");
        for (int i = 0; i + 4 < run.Count; i++)
            Assert.That(run[i], Is.EqualTo(run[i + 4]), $"period 4 at col {230 + i}");
    }

    [Test]
    public void StippleLeftEnabledDashesTheLeftColumnFromTheSecondFrame()
    {
        // Two frames in one context: the state the first frame left behind is there for the second.
        var frames = OffscreenHost.Render(() => new LinesStipple(disableStipple: false), [0, 1], 400, 300);
        int row = 149;
        int Gaps(RgbaImage image) => Enumerable.Range(30, 120).Count(x => IsBackground(image, x, row));
        Assert.That(Gaps(frames[0].Image), Is.Zero, "first frame: left column solid");
        Assert.That(Gaps(frames[1].Image), Is.InRange(50, 70), "second frame: left column dashed");

        var disabled = OffscreenHost.Render(() => new LinesStipple(), [0, 1], 400, 300);
        Assert.That(Gaps(disabled[1].Image), Is.Zero, "with the Disable the left column stays solid");
    }

    [Test]
    public void FaFaStippleIsTwoOffTwoOnTwoOffTenOn()
    {
        var image = TestRender.Frame("stipple-pattern", 0);
        var on = Enumerable.Range(20, 360).Select(x => !IsBackground(image, x, 150)).ToList();
        // Find the start of a 10-px run and check the following 32-px period.
        int start = Enumerable.Range(2, 64).First(i => !on[i - 1] && Enumerable.Range(i, 10).All(j => on[j]) && !on[i + 10]);
        var expected = new List<bool>();
        // 16 bits x factor 2 = 32 px, which hold the 16-px motif twice because the pattern is FA twice.
        foreach (var (length, value) in new[] { (10, true), (2, false), (2, true), (2, false), (10, true), (2, false), (2, true), (2, false), (10, true) })
            expected.AddRange(Enumerable.Repeat(value, length));
        Assert.That(on.Skip(start).Take(expected.Count), Is.EqualTo(expected));
    }

    // Squares of side 0.3 at x = -0.8, -0.4, 0, 0.4, 0.8: centre cols 40, 120, 200, 280, 360, rows 128..172.
    [TestCase("polygon-modes", new[] { false, false, true, true, false })]
    [TestCase("polygon-modes-back", new[] { true, false, true, false, false })]
    public void PolygonModesAccumulatePerFace(string sceneId, bool[] filled)
    {
        var image = TestRender.Frame(sceneId, 0);
        for (int i = 0; i < 5; i++)
        {
            int col = 40 + 80 * i;
            Assert.That(!IsBackground(image, col, 150), Is.EqualTo(filled[i]), $"square {i + 1} interior filled");
        }
        // Outlined squares show their left edge (col 10 for square 1); Back Point shows only corners.
        if (!filled[0]) Assert.That(Pixels.AnyNear(image, 10, 150, 1, White), Is.True, "square 1 outline");
        Assert.That(Pixels.AnyNear(image, 90, 150, 1, White), Is.EqualTo(sceneId == "polygon-modes"), "square 2 edge line");
        if (sceneId == "polygon-modes-back")
            Assert.That(Pixels.AnyNear(image, 90, 128, 1, White), Is.True, "square 2 corner point");
    }

    [Test]
    public void CullingShowsTheCcwTriangleAndHidesItWhenFrontFaceIsCw()
    {
        Pixels.AssertColor(TestRender.Frame("culling", 0), 250, 120, White, message: "CCW triangle, back faces culled");
        Assert.That(CountNonBackground(TestRender.Frame("culling", 30)), Is.Zero, "after FrontFace(Cw)");
    }

    [Test]
    public void SmoothedInteriorsAreWhite()
    {
        var image = TestRender.Frame("polygon-smooth", 0);
        Pixels.AssertColor(image, 90, 170, White, message: "left triangle, smoothing off");
        Pixels.AssertColor(image, 290, 170, White, message: "right triangle, smoothing on");
    }

    [Test]
    public void FullScreenTriangle()
    {
        var image = TestRender.Frame("triangle", 0);
        Pixels.AssertColor(image, 25, 25, Bg);
        Pixels.AssertColor(image, 375, 25, Bg);
        Pixels.AssertColor(image, 200, 150, White);
        Pixels.AssertColor(image, 10, 295, White);
    }

    sealed class FourVertexTriangles : Game
    {
        public override void Render()
        {
            GL.Begin(PrimitiveType.Triangles);
            GL.Vertex3(-0.9f, -0.9f, 0f); GL.Vertex3(-0.1f, -0.9f, 0f); GL.Vertex3(-0.5f, 0.9f, 0f);
            GL.Vertex3(0.9f, 0.9f, 0f); // a fourth vertex: not a multiple of 3, discarded
            GL.End();
        }
    }

    [Test]
    public void ExtraTriangleVerticesAreDiscarded()
    {
        var image = TestRender.Frame(() => new FourVertexTriangles(), 0);
        Pixels.AssertColor(image, 100, 200, White, message: "the first triangle");
        Assert.That(Enumerable.Range(201, 199).All(x => Enumerable.Range(0, 300).All(y => IsBackground(image, x, y))), Is.True,
            "nothing on the right half");
    }

    [Test]
    public void AttributesRestoreFillAfterTheWireframeModel()
    {
        var image = TestRender.Frame("attributes", 0);
        // Model centres at NDC (-0.5, 0.35) and (0.5, 0.35); quads at y -0.75..-0.35.
        Pixels.AssertColor(image, 100 + 12, 97 - 12, Bg, message: "inside a wireframe triangle");
        Pixels.AssertColor(image, 300 + 12, 97 - 12, White, message: "inside a filled triangle");
        Pixels.AssertColor(image, 100, 232, White, message: "quad after the wireframe model is filled");
        Pixels.AssertColor(image, 300, 232, White, message: "quad after the filled model is filled");
    }

    [Test]
    public void EveryOneFourSceneLeavesNoErrorAndRestoresFill()
    {
        foreach (var scene in GameApplication.SceneCatalog.All.Where(s => s.Chapter == "1.4"))
        {
            using var context = new OffscreenContext(64, 64);
            var driver = new SceneDriver(scene.Create());
            driver.Start(64, 64);
            driver.Render();
            Assert.That(GL.GetError(), Is.EqualTo(ErrorCode.NoError), scene.Id);
            var modes = new int[2];
            GL.GetInteger(GetPName.PolygonMode, modes);
            Assert.That(modes, Is.EqualTo(new[] { (int)PolygonMode.Fill, (int)PolygonMode.Fill }), $"{scene.Id} leaves polygon mode Fill");
            driver.Stop();
        }
    }
}
