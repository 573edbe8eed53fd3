using GameApplication.Chapters.C06_ColorsAndLights;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter06;

/// <summary>
/// Pixel checks of the 1.6 scenes at positions computed with the oracle's camera maths (not GL's), and
/// colours the section states: unlit objects keep their GL.Color, flat shading takes the last vertex, a
/// light's marker sits where the light is.
/// </summary>
public class SceneChecks
{
    static readonly (int, int, int) Grey = (102, 102, 102), Red = (255, 0, 0), Green = (0, 255, 0), Blue = (0, 0, 255),
        Yellow = (255, 255, 0);

    static (int X, int Y) Pixel(OracleCamera camera, V3 world)
    {
        var (x, y) = camera.ToPixel(world);
        return ((int)Math.Floor(x), (int)Math.Floor(y));
    }

    /// <summary>The oracle's camera maths against the projected centres computed independently for the 1.6 scenes at 800×600.</summary>
    [Test]
    public void CameraMathsMatchTheSpecsProjectedCentres()
    {
        var up = new V3(0, 1, 0);
        var staticCamera = new OracleCamera(new V3(0, 5, 10), new V3(0, 0, 0), up, 60, 800, 600);
        var orbit = OracleCamera.Orbit(0, 800, 600);
        var material = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), up, 60, 800, 600);
        var triangle = new OracleCamera(new V3(0, 0, 30), new V3(0, 0, 0), up, 60, 800, 600);
        (OracleCamera Camera, V3 Point, double X, double Y, string What)[] cases =
        [
            (staticCamera, new V3(0, 2.5, -2), 400, 163, "static: torus"), (staticCamera, new V3(2.5, 1, -0.5), 516, 248, "static: sphere"),
            (staticCamera, new V3(-1, 0.5, 0.5), 351, 289, "static: cube"), (staticCamera, new V3(0, 0, 0), 400, 300, "static: origin"),
            (orbit, new V3(2.5, 1, -0.5), 258, 260, "orbit: sphere"), (orbit, new V3(-1, 0.5, 0.5), 451, 266, "orbit: cube"),
            (orbit, new V3(0, 2.5, -2), 400, 196, "orbit: torus"),
            (material, new V3(-3, 1, 0), 594, 247, "material: sphere 1"), (material, new V3(0, 1, 0), 400, 247, "material: sphere 2"),
            (material, new V3(3, 1, 0), 206, 247, "material: sphere 3"),
            (triangle, new V3(-10, -10, -5), 252, 448, "triangle: red"), (triangle, new V3(20, -10, -5), 697, 448, "triangle: green"),
            (triangle, new V3(-10, 20, -5), 252, 3, "triangle: blue"),
        ];
        foreach (var (camera, point, x, y, what) in cases)
        {
            var (px, py) = camera.ToPixel(point);
            Assert.That(px, Is.EqualTo(x).Within(1.5), what);
            Assert.That(py, Is.EqualTo(y).Within(1.5), what);
        }
        Assert.That(orbit.Eye.Y, Is.EqualTo(4.226).Within(0.001));
        Assert.That(orbit.Eye.Z, Is.EqualTo(-9.063).Within(0.001));
    }

    [Test]
    public void StaticTestSceneShowsFlatUnlitColoursWhereTheObjectsProject()
    {
        var image = TestRender.Frame("lighting-scene-static", 0);
        var camera = new OracleCamera(new V3(0, 5, 10), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        // The torus is a ring: probe its tube at the top, not its hole.
        var (tx, ty) = Pixel(camera, new V3(0, 2.5 + 0.8, -2));
        Pixels.AssertColor(image, tx, ty, Green, 0, "torus tube (top)");
        var (hx, hy) = Pixel(camera, new V3(0, 2.5, -2));
        Assert.That(image[hx, hy].G, Is.Not.EqualTo(255), "the torus hole shows what is behind it");
        var (sx, sy) = Pixel(camera, new V3(2.5, 1, -0.5));
        Pixels.AssertColor(image, sx, sy, Red, 0, "sphere centre");
        var (cx, cy) = Pixel(camera, new V3(-1, 0.5, 1.5));
        Pixels.AssertColor(image, cx, cy, Blue, 0, "cube front face");
        // Floor between grid lines (cells are 0.5 wide; lines at multiples of 0.5).
        var (fx, fy) = Pixel(camera, new V3(3.25, -0.01, 4.25));
        Pixels.AssertColor(image, fx, fy, Grey, 0, "floor");
    }

    [Test]
    public void OrbitCameraStartsLookingFromMinusZ()
    {
        var image = TestRender.Frame("lighting-scene", 0);
        var camera = OracleCamera.Orbit(0);
        var (sx, sy) = Pixel(camera, new V3(2.5, 1, -0.5));
        Assert.That(sx, Is.LessThan(200), "at angle 0, +X is on the screen's left");
        Pixels.AssertColor(image, sx, sy, Red, 0, "sphere");
        var (cx, cy) = Pixel(camera, new V3(-1, 0.5, -0.5));
        Pixels.AssertColor(image, cx, cy, Blue, 0, "cube");
    }

    [Test]
    public void ShadingTriangleCornersAndFlatMode()
    {
        var camera = new OracleCamera(new V3(0, 0, 30), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        var smooth = TestRender.Frame("shading-triangle", 0);
        var flat = TestRender.Frame("shading-triangle-flat", 0);
        // Just inside each corner the smooth triangle is almost that corner's colour.
        (V3 At, (int, int, int) Colour)[] corners = [(new V3(-9, -9, -5), Red), (new V3(18, -9.5, -5), Green), (new V3(-9.5, 18, -5), Blue)];
        foreach (var (at, colour) in corners)
        {
            var (x, y) = Pixel(camera, at);
            Pixels.AssertColor(smooth, x, y, colour, 40, $"smooth corner near {at}");
            Pixels.AssertColor(flat, x, y, Blue, 0, $"flat triangle near {at}");
        }
        // Below the middle: the edge-on grid and the Y axis cross the middle itself.
        var (mx, my) = Pixel(camera, new V3(0, -2, -5));
        var (r, g, b, _) = smooth[mx, my];
        Assert.That(new[] { r, g, b }, Is.All.InRange(40, 200), "colours blend in the middle");
        Pixels.AssertColor(flat, mx, my, Blue, 0, "flat: the last vertex's colour everywhere");
    }

    /// <summary>
    /// The grid is edge-on through the middle of the picture and the triangle lies behind it (z = -5): the
    /// grid lines nearer the camera and the green Y axis (at z = 0) must show over the triangle, as in the
    /// book's screenshot — which takes the depth test.
    /// </summary>
    [TestCase("shading-triangle")]
    [TestCase("shading-triangle-flat")]
    public void ShadingTriangleIsBehindTheGridAndTheYAxis(string id)
    {
        var image = TestRender.Frame(id, 0);
        var camera = new OracleCamera(new V3(0, 0, 30), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        var (ax, ay) = Pixel(camera, new V3(0, 0.6, 0));
        bool green = false;
        for (int dx = -1; dx <= 1; ++dx) green |= image[ax + dx, ay] is { R: 0, G: 255, B: 0 };
        Assert.That(green, Is.True, $"the green Y axis over the triangle near ({ax},{ay})");
        // Inside the triangle (x from -9 to 9 at y = 0), the row of the edge-on grid is grey (red where the X axis,
        // from x = 0 to 1, lies on it).
        var (left, row) = Pixel(camera, new V3(-9, 0, -5));
        var (right, _) = Pixel(camera, new V3(9, 0, -5));
        int grey = 0, columns = 0;
        for (int x = left; x <= right; x += 4, ++columns)
        {
            bool any = false;
            for (int y = row - 1; y <= row + 1; ++y) any |= image[x, y] is { R: 128, G: 128, B: 128 } or { R: 255, G: 0, B: 0 };
            if (any) ++grey;
        }
        Assert.That(grey, Is.EqualTo(columns), "the nearer grid lines stay in front of the triangle");
    }

    /// <summary>Frame 180 of the dynamic lights: the green light has gone a quarter round (its line points along
    /// +X), the red one 45° up; both debug lines are long enough to read.</summary>
    [Test]
    public void DynamicLightsDebugLinesShowTheDirections()
    {
        var image = TestRender.Frame("directional-dynamic", 180);
        var camera = OracleCamera.Orbit(0);
        var origin = new V3(4, 4, 0);
        (V3 End, (int, int, int) Colour, string What)[] lines =
        [
            (origin + new V3(1, 0, 0), Green, "green: the light at (-1,0,0) shines along +X"),
            (origin + new V3(0, Math.Sqrt(0.5), Math.Sqrt(0.5)), Red, "red: 45° up its vertical circle"),
        ];
        foreach (var (end, colour, what) in lines)
        {
            var (x0, y0) = camera.ToPixel(origin);
            var (x1, y1) = camera.ToPixel(end);
            Assert.That(Math.Sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0)), Is.GreaterThan(12), $"{what}: long on screen");
            var mid = origin * 0.5 + end * 0.5;
            var (mx, my) = Pixel(camera, mid);
            bool found = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    found |= image[mx + dx, my + dy] is var p && (p.R, p.G, p.B) == colour;
            Assert.That(found, Is.True, $"{what}: the line's middle near ({mx},{my})");
        }
    }

    [Test]
    public void ShadingModelsSmoothBlendsFlatTakesTheLastVertex()
    {
        var image = TestRender.Frame("shading-models", 0);
        // Triangle centroid (0, 1/6) moved by (∓0.5, -0.25), in normalised device coordinates.
        var (lx, ly) = TestRender.NdcToPixel(-0.5f, 1 / 6f - 0.25f);
        var (rx, ry) = TestRender.NdcToPixel(0.5f, 1 / 6f - 0.25f);
        Pixels.AssertColor(image, lx, ly, (85, 85, 85), 3, "smooth: a third of each colour at the centroid");
        Pixels.AssertColor(image, rx, ry, Blue, 0, "flat: blue");
    }

    [Test]
    public void UsingColorsAlphaWithoutBlendingAndSecondaryColour()
    {
        var image = TestRender.Frame("using-colors", 0, keepAlpha: true);
        var (ox, oy) = TestRender.NdcToPixel(-0.6f, 0f);
        Pixels.AssertColor(image, ox, oy, (255, 128, 0), 1, "Color3 orange over the bar");
        var (ax, ay) = TestRender.NdcToPixel(0f, 0f);
        Pixels.AssertColor(image, ax, ay, (0, 128, 255), 1, "Color4 with alpha 0.25 hides the white bar: no blending");
        Assert.That(image[ax, ay].A, Is.EqualTo(64).Within(1), "the alpha is still written to the frame buffer");
        var (sx, sy) = TestRender.NdcToPixel(0.6f, 0f);
        Pixels.AssertColor(image, sx, sy, (128, 0, 128), 1, "primary (0.5,0,0) + secondary (0,0,0.5)");
    }

    [TestCase(0, 61)]
    [TestCase(1080, 255)]
    public void DynamicLightsFloorFollowsTheRedLight(int frame, int red)
    {
        // redAngleY = 15°/s: at 18 s (270°) the red light shines straight down, adding 0.8 red to the floor.
        var image = TestRender.Frame("directional-dynamic", frame);
        var camera = OracleCamera.Orbit(0);
        var (x, y) = Pixel(camera, new V3(-4.25, -0.01, -3.25));
        Pixels.AssertColor(image, x, y, (red, 61, 253), 2, "floor");
        // The debug lines start at world (4, 4, 0): the upper left of the image.
        var (lx, ly) = Pixel(camera, new V3(4, 4, 0));
        Assert.That(lx, Is.LessThan(100));
        Assert.That(ly, Is.LessThan(60));
    }

    [Test]
    public void IndependentlyLitObjects()
    {
        var image = TestRender.Frame("directional-independent", 0);
        var camera = OracleCamera.Orbit(0);
        var (fx, fy) = Pixel(camera, new V3(-4.25, -0.01, -3.25));
        Pixels.AssertColor(image, fx, fy, (61, 10, 255), 2, "floor: blue and purple");
        var (sx, sy) = Pixel(camera, new V3(2.5, 1.3, -1.4));
        var sphere = image[sx, sy];
        Assert.That((sphere.R, sphere.B), Is.EqualTo((10, 10)), "the sphere is lit by the green light only (plus the 0.04 global ambient)");
        Assert.That(sphere.G, Is.GreaterThan(100));
        var (tx, ty) = Pixel(camera, new V3(0, 2.5 + 0.8, -2.2));
        var torus = image[tx, ty];
        Assert.That((torus.G, torus.B), Is.EqualTo((10, 10)), "the torus is lit by the red light only (plus the 0.04 global ambient)");
        Assert.That(torus.R, Is.GreaterThan(100));

        var broken = TestRender.Frame("directional-independent-broken", 0)[tx, ty];
        Assert.That(broken.B, Is.GreaterThan(100), "without the reset the torus gets Light1's purple");
    }

    [TestCase(0)]
    [TestCase(20)]
    [TestCase(120)]
    public void LocalLightMarkerIsWhereTheLightIs(int frame)
    {
        var image = TestRender.Frame("local-light-orbit", frame);
        // The light: sphere centre + Ry(lightAngle) · (-2, 0, -2), lightAngle = 90°/s.
        double a = frame * 90.0 / 60 * Math.PI / 180;
        var light = new V3(2.5 + -2 * Math.Cos(a) + -2 * Math.Sin(a), 1, -0.5 + 2 * Math.Sin(a) - 2 * Math.Cos(a));
        var (x, y) = Pixel(OracleCamera.Orbit(frame), light);
        Pixels.AssertColor(image, x, y, Blue, 0, $"marker at {light}");
    }

    [TestCase("spot-light-visualiser", 360)]
    [TestCase("spot-light-direction", 0)]
    public void SpotVisualiserSitsAtTheLight(string id, int frame)
    {
        var image = TestRender.Frame(id, frame);
        var (x, y) = Pixel(OracleCamera.Orbit(frame), new V3(0, 3, 3));
        Pixels.AssertColor(image, x, y, Yellow, 0, "light marker");
    }

    [Test]
    public void MaterialSpheresAppearRightToLeft()
    {
        var image = TestRender.Frame("material-test-unlit", 0);
        var camera = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        int[] xs = new int[3];
        for (int i = 0; i < 3; ++i)
        {
            var (x, y) = Pixel(camera, new V3(-3 + 3 * i, 1, 0));
            xs[i] = x;
            Pixels.AssertColor(image, x, y, Blue, 0, $"sphere {i + 1}");
        }
        Assert.That(xs, Is.Ordered.Descending, "sphere 1 (x = -3) is on the right, sphere 3 on the left");
    }

    [TestCase(0)]
    [TestCase(180)]
    public void HeadlightPoolStaysInTheMiddle(int frame)
    {
        var image = TestRender.Frame("moving-lights-headlight", frame);
        var camera = OracleCamera.Orbit(frame);
        // A spot at the eye pointing down the view, cutoff 20, exponent 2, white, black ambient.
        var headlight = new OracleLight
        {
            Position = (new V3(0, 0, 0), 1), Ambient = new V3(0, 0, 0), Diffuse = new V3(1, 1, 1), Specular = new V3(1, 1, 1),
            SpotCutoff = 20, SpotExponent = 2, SpotDirection = new V3(0, 0, -1),
        };
        var oracle = new GouraudOracle(camera, new LightModel(),
            OracleMesh.Plane("floor", 10, -0.01f, 6, OracleMaterial.Default, [headlight]));
        foreach (var (x, y) in new[] { (200, 235), (120, 260), (30, 280), (200, 290) })
        {
            var hit = oracle.Predict(x, y)!;
            var (r, g, b, _) = image[x, y];
            TestContext.Out.WriteLine($"headlight frame {frame}: pixel ({x},{y}) world {hit.Point}: predicted {hit.Colour.ToBytes()}, rendered ({r},{g},{b})");
            Pixels.AssertColor(image, x, y, hit.Colour.ToBytes(), 3, $"floor at {hit.Point}");
        }
    }

    [Test]
    public void TwoSidedLightingLightsTheInsideWithTheBackMaterial()
    {
        var image = TestRender.Frame("lighting-model-two-side", 0);
        var camera = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, 400, 300);
        // The ray through each centre passes the cut-off top and meets the inside of the far wall.
        var inside = Enumerable.Range(0, 3).Select(i => { var (x, y) = Pixel(camera, new V3(-3 + 3 * i, 1, 0)); return image[x, y]; }).ToArray();
        Assert.That(inside[0].B, Is.GreaterThan(inside[0].R), "one-sided: the inside uses the front (blue) material");
        foreach (var p in inside[1..])
        {
            Assert.That(p.R, Is.GreaterThan(150), "two-sided: orange back material");
            Assert.That(p.B, Is.LessThan(60), "two-sided: orange back material");
        }
    }

    [Test]
    public void GetNormalOfTheBooksTriangleIsUp()
    {
        var n = NormalsDemo.GetNormal(new Triangle(new Vector3(-3, 0, 2), new Vector3(2, 0, 0), new Vector3(-1, 0, -3)));
        Assert.That((n.X, n.Y, n.Z), Is.EqualTo((0f, 1f, 0f)));
    }
}
