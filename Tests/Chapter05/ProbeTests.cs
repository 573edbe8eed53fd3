using GameApplication.Chapters.C05_Transformations;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>
/// Pixel probes: a known point of each scene is projected with our own Math_Implementation matrices
/// (projection · view · model), and the rendered colour there must be the colour of what lies there.
/// </summary>
public class ProbeTests
{
    const int W = TestRender.Width, H = TestRender.Height;
    static readonly (int R, int G, int B) Red = (255, 0, 0), Green = (0, 255, 0), Blue = (0, 0, 255),
        Yellow = (255, 255, 0), Cyan = (0, 255, 255), Magenta = (255, 0, 255), Grey = (128, 128, 128);
    static readonly Vector3 Origin = new(0, 0, 0), Up = new(0, 1, 0);
    static readonly Matrix4 RobotProjection = Matrix4.Perspective(60.0f, (float)W / H, 0.01f, 1000.0f);
    static readonly Matrix4 RobotView = Matrix4.LookAt(new Vector3(10, 5, 15), Origin, Up);

    static (int X, int Y) Project(Matrix4 projectionViewModel, Vector3 point)
    {
        var ndc = Matrix4.MultiplyPoint(projectionViewModel, point);
        return TestRender.NdcToPixel(ndc.X, ndc.Y, W, H);
    }

    static void AssertNear(RgbaImage image, Matrix4 pvm, Vector3 point, (int R, int G, int B) colour, string what, int radius = 1)
    {
        var (x, y) = Project(pvm, point);
        Assert.That(Pixels.AnyNear(image, x, y, radius, colour), Is.True, $"{what}: {colour} within {radius} px of ({x},{y}), got {image[Math.Clamp(x, 0, W - 1), Math.Clamp(y, 0, H - 1)]}");
    }

    static void AssertAt(RgbaImage image, Matrix4 pvm, Vector3 point, (int R, int G, int B) colour, string what)
    {
        var (x, y) = Project(pvm, point);
        Pixels.AssertColor(image, x, y, colour, message: what);
    }

    [Test]
    public void GridAxesWithIdentityMatrices()
    {
        var image = TestRender.Frame("grid", 0);
        var identity = new Matrix4();
        AssertNear(image, identity, new Vector3(0.5f, 0, 0), Red, "X axis");
        AssertNear(image, identity, new Vector3(0, 0.5f, 0), Green, "Y axis");
        AssertNear(image, identity, new Vector3(-0.5f, 0, 0), Grey, "grid line left of the origin");
    }

    [Test]
    public void TranslatedAxes()
    {
        var image = TestRender.Frame("translate", 0);
        var model = Matrix4.Translate(new Vector3(0.5f, 0.5f, 0.5f));
        AssertNear(image, model, new Vector3(0.25f, 0, 0), Red, "X axis");
        AssertNear(image, model, new Vector3(0, 0.4f, 0), Green, "Y axis");
        AssertNear(image, model, new Vector3(-1.0f, 0, 0), Grey, "grid");
    }

    [Test]
    public void RotatedAxes()
    {
        var image = TestRender.Frame("rotate", 0);
        var model = Matrix4.AngleAxis(90, 1, 0, 0) * Matrix4.AngleAxis(180, 0, 0, 1);
        AssertNear(image, model, new Vector3(0.5f, 0, 0), Red, "X axis (points left)");
        AssertNear(image, model, new Vector3(0, 0, 0.5f), Blue, "Z axis (points down)");
        AssertNear(image, model, new Vector3(0.5f, 0, 0.25f), (95, 158, 160), "between grid lines", radius: 0);
    }

    [TestCase("scale-2", 2.0f)]
    [TestCase("scale-quarter", 0.25f)]
    public void ScaledAxisTips(string sceneId, float scale)
    {
        var image = TestRender.Frame(sceneId, 0);
        var model = Matrix4.Scale(scale);
        AssertNear(image, model, new Vector3(0.95f / Math.Max(scale, 1), 0, 0), Red, "X axis near its tip");
        AssertNear(image, model, new Vector3(0, 0.95f / Math.Max(scale, 1), 0), Green, "Y axis near its tip");
        if (scale < 1) AssertNear(image, model, new Vector3(1.3f, 0, 0), Grey, "grid just past the X tip");
    }

    [TestCase("look-at")]
    [TestCase("box-demo")]
    public void AxisTipsSeenFromLookAt(string sceneId)
    {
        var image = TestRender.Frame(sceneId, 0);
        var view = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
        AssertNear(image, view, new Vector3(0.9f, 0, 0), Red, "X tip");
        AssertNear(image, view, new Vector3(0, 0.9f, 0), Green, "Y tip");
        AssertNear(image, view, new Vector3(0, 0, 0.9f), Blue, "Z tip");
    }

    [Test]
    public void BoxDemoCubeCentre()
    {
        var image = TestRender.Frame("box-demo", 0);
        var view = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
        AssertAt(image, view * Matrix4.Translate(new Vector3(0.20f, 0, -0.25f)), Origin, Red, "cube centre");
    }

    [Test]
    public void FunctionOrderPutsTheCubesApart()
    {
        var image = TestRender.Frame("function-order", 0);
        var view = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
        // Each half is a square viewport, half the width wide and as high, centred in height: NDC maps onto that square,
        // so a unit is as long across as up (not squashed 2:1).
        Matrix4 Half(int side) => Matrix4.Translate(new Vector3(side == 0 ? -0.5f : 0.5f, 0, 0)) * Matrix4.Scale(new Vector3(0.5f, W / 2.0f / H, 1));
        var trs = Matrix4.Translate(new Vector3(0.20f, 0, -0.25f)) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.AngleAxis(73, 0, 1, 0) * Matrix4.Scale(0.15f);
        var srt = Matrix4.Scale(0.15f) * Matrix4.AngleAxis(73, 0, 1, 0) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.Translate(new Vector3(0.20f, 0, -0.25f));
        AssertAt(image, Half(0) * view * trs, Origin, Red, "right order: cube at (0.2, 0, -0.25)");
        AssertAt(image, Half(1) * view * srt, Origin, Red, "reversed: cube near the origin");
        AssertAt(image, Half(1) * view, new Vector3(0.20f, 0, -0.25f), (95, 158, 160), "reversed: nothing at (0.2, 0, -0.25)");
    }

    [Test]
    public void PerspectiveYAxisAndCube()
    {
        var image = TestRender.Frame("perspective", 0);
        var pv = Matrix4.Perspective(60, (float)W / H, 0.1f, 100) * Matrix4.LookAt(new Vector3(10, 10, 10), Origin, Up);
        AssertNear(image, pv, new Vector3(0, 0.7f, 0), Green, "Y axis");
        AssertNear(image, pv, new Vector3(-10, 0, -10), Grey, "far grid corner", radius: 2);
        AssertNear(image, pv, new Vector3(0.2f, 0, -0.25f), Red, "the tiny cube", radius: 1);
    }

    [Test]
    public void OrthoShrinksByFive()
    {
        var image = TestRender.Frame("ortho", 0);
        var pv = Matrix4.Ortho(-5, 5, -5, 5, -5, 5) * Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
        AssertNear(image, pv, new Vector3(0, 0.8f, 0), Green, "Y axis");
        AssertNear(image, pv, new Vector3(0.2f, 0, -0.25f), Red, "cube", radius: 1);
    }

    [Test]
    public void SplitScreenShowsTheRedCubeInBothViewports()
    {
        var image = TestRender.Frame("viewport", 0);
        var projection = Matrix4.Perspective(60, (W / 2f) / H, 0.1f, 100);
        foreach (var (side, eye) in new[] { (-0.5f, new Vector3(10, 10, 10)), (0.5f, new Vector3(-8, 6, 6)) })
        {
            var toWindow = Matrix4.Translate(new Vector3(side, 0, 0)) * Matrix4.Scale(new Vector3(0.5f, 1, 1));
            var pv = toWindow * projection * Matrix4.LookAt(eye, Origin, Up);
            AssertAt(image, pv, new Vector3(0, 0.5f, 0), Red, $"red cube, viewport {side}");
            AssertAt(image, pv, new Vector3(3, 0.5f, 0), Green, $"green cube, viewport {side}");
            AssertAt(image, pv, new Vector3(0, 0.5f, 3), Blue, $"blue cube, viewport {side}");
        }
    }

    static Matrix4 LimbModel(float x, float y, float degrees) =>
        Matrix4.Translate(new Vector3(-1, 1, 0)) * Matrix4.Translate(new Vector3(x, y, 0)) * Matrix4.Translate(new Vector3(0, 1, 0))
        * Matrix4.AngleAxis(degrees, 1, 0, 0) * Matrix4.Translate(new Vector3(0, -1, 0)) * Matrix4.Scale(new Vector3(0.25f, 1, 0.25f));

    // The 1.5.9 timeline: the left arm starts at -15 moving up at 50°/s, reaches +20 at t = 0.7 s
    // (frame 42), turns, and reaches -20 at t = 1.5 s (frame 90).
    [TestCase("mr-roboto", 0, -15.0f)]
    [TestCase("mr-roboto", 42, 20.0f)]
    [TestCase("mr-roboto", 90, -20.0f)]
    [TestCase("mr-roboto-custom", 42, 20.0f)]
    [TestCase("mr-roboto-lookat-custom", 90, -20.0f)]
    public void MrRobotoHeadAndSwingingHand(string sceneId, int frame, float leftArmDegrees)
    {
        var image = TestRender.Frame(sceneId, frame);
        var pv = RobotProjection * RobotView;
        AssertAt(image, pv, new Vector3(0, 5, 0), Red, "head centre");
        AssertAt(image, pv, new Vector3(0, 3.5f, 0), Green, "body centre");
        // The right arm swings opposite the left; its hand (bottom of its cube, on the side facing the
        // camera) after the pivot rotation. The left arm is partly behind the body from this camera.
        AssertAt(image, pv * LimbModel(2.0f, 2.25f, -leftArmDegrees), new Vector3(0.8f, -0.85f, 0.8f), Magenta, $"right hand at {-leftArmDegrees}°");
        // The right leg swings with the left arm; its foot is nested in it.
        var rightLeg = LimbModel(1.5f, 0.5f, leftArmDegrees);
        var rightFoot = rightLeg * Matrix4.Translate(new Vector3(0, -1, 1)) * Matrix4.Scale(new Vector3(1, 0.25f, 2));
        AssertAt(image, pv * rightFoot, new Vector3(0.5f, 0, 0.9f), Cyan, "right foot (front, outer side)");
    }

    [Test]
    public void OrthoRobotHead()
    {
        float aspect = (float)W / H;
        var pv = Matrix4.Ortho(-25 * aspect, 25 * aspect, -25, 25, -25, 25) * RobotView;
        foreach (var id in new[] { "mr-roboto-ortho", "mr-roboto-ortho-custom" })
            AssertAt(TestRender.Frame(id, 0), pv, new Vector3(0, 5, 0), Red, $"{id} head centre");
    }

    [Test]
    public void MatrixDemoCubes()
    {
        var pv = RobotProjection * Matrix4.LookAt(new Vector3(10, 4, 0), Origin, Up);
        foreach (var id in new[] { "matrix-demo", "matrix-demo-custom", "matrix-storage" })
        {
            var image = TestRender.Frame(id, 0);
            AssertAt(image, pv, new Vector3(-2, 1, 3), Red, $"{id} red cube centre");
            AssertNear(image, pv, new Vector3(0, 0.7f, 0), Green, $"{id} Y axis");
        }
    }

    [Test]
    public void OwnStackSubCubeIsRelativeToCubeTwo()
    {
        var pv = RobotProjection * Matrix4.LookAt(new Vector3(-5, 5, -2), Origin, Up);
        var model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.Scale(0.5f);
        foreach (var id in new[] { "own-stack", "own-stack-custom" })
        {
            var image = TestRender.Frame(id, 0);
            AssertAt(image, pv * model, Origin, Red, $"{id} cube 1 (and 2) centre");
            var (x, y) = Project(pv * model * model, Origin);
            if (x < W) Pixels.AssertColor(image, x, y, Blue, message: $"{id} sub-cube centre");
        }
    }

    /// <summary>Where each body of the solar system is at a time, from the layout, with our matrices.</summary>
    static List<(string Name, Vector3 Centre, float Size, (int, int, int) Colour)> Bodies(float seconds)
    {
        var sun = Matrix4.Translate(new Vector3(SolarSystemLayout.SunX, SolarSystemLayout.SunY, SolarSystemLayout.SunZ));
        var bodies = new List<(string, Vector3, float, (int, int, int))> { ("sun", Matrix4.MultiplyPoint(sun, Origin), 1.0f, Yellow) };
        var colours = new[] { (Green, Cyan), (Blue, Magenta) };
        for (int i = 0; i < SolarSystemLayout.Planets.Length; i++)
        {
            var (planet, moon) = SolarSystemLayout.Planets[i];
            var planetFrame = sun * Matrix4.AngleAxis(planet.AngleAt(seconds), 0, 1, 0) * Matrix4.Translate(new Vector3(planet.Radius, 0, 0));
            var moonFrame = planetFrame * Matrix4.AngleAxis(moon.AngleAt(seconds), 0, 1, 0) * Matrix4.Translate(new Vector3(moon.Radius, 0, 0));
            bodies.Add(($"planet {i + 1}", Matrix4.MultiplyPoint(planetFrame, Origin), planet.Size, colours[i].Item1));
            bodies.Add(($"moon {i + 1}", Matrix4.MultiplyPoint(moonFrame, Origin), moon.Size, colours[i].Item2));
        }
        return bodies;
    }

    [TestCase("solar-system", 0)]
    [TestCase("solar-system", 90)]
    [TestCase("solar-system", 300)]
    [TestCase("solar-system-custom", 90)]
    public void EachBodyIsWhereOurMatricesPutIt(string sceneId, int frame)
    {
        var image = TestRender.Frame(sceneId, frame);
        var eye = new Vector3(10, 5, 15);
        var pv = RobotProjection * RobotView;
        float pixelsPerUnitAtOne = H / 2f / MathF.Tan(MathF.PI / 6); // focal length in pixels
        var bodies = Bodies(frame / 60f);
        int checkedBodies = 0;
        foreach (var body in bodies)
        {
            var (x, y) = Project(pv, body.Centre);
            // The nearest body whose disc covers this pixel is the one that shows there.
            var front = bodies
                .Where(other =>
                {
                    var (ox, oy) = Project(pv, other.Centre);
                    float radius = other.Size * pixelsPerUnitAtOne / Vector3.Distance(eye, other.Centre);
                    return MathF.Sqrt((ox - x) * (ox - x) + (oy - y) * (oy - y)) < radius - 1.5f;
                })
                .OrderBy(other => Vector3.Distance(eye, other.Centre)).First();
            if (front.Name != body.Name) continue; // hidden behind a nearer body this frame
            Pixels.AssertColor(image, x, y, body.Colour, message: $"{body.Name} centre at frame {frame}");
            checkedBodies++;
        }
        Assert.That(checkedBodies, Is.GreaterThanOrEqualTo(4), "most bodies are in view");
    }

    [Test]
    public void PlanetsMoveBetweenFrames()
    {
        var pv = RobotProjection * RobotView;
        var at0 = Project(pv, Bodies(0)[1].Centre);
        var at90 = Project(pv, Bodies(1.5f)[1].Centre);
        Assert.That(at0, Is.Not.EqualTo(at90));
        Pixels.AssertColor(TestRender.Frame("solar-system", 90), at90.X, at90.Y, Green, message: "planet 1 moved on");
    }
    static (int Width, int Height) Extent(RgbaImage image, (int R, int G, int B) colour)
    {
        int x0 = int.MaxValue, x1 = -1, y0 = int.MaxValue, y1 = -1;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (Pixels.AnyNear(image, x, y, 0, colour))
                {
                    x0 = Math.Min(x0, x); x1 = Math.Max(x1, x); y0 = Math.Min(y0, y); y1 = Math.Max(y1, y);
                }
        return (x1 - x0 + 1, y1 - y0 + 1);
    }

    [Test]
    public void OrthoWithoutTheAspectStretchesByTheWindowShape()
    {
        var corrected = TestRender.Frame("ortho-aspect", 0);
        var stretched = TestRender.Frame("ortho-aspect", 30);
        float aspect = (float)W / H;
        var pv = Matrix4.Ortho(-10 * aspect, 10 * aspect, -10, 10, -100, 100) * Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
        AssertAt(corrected, pv, new Vector3(0, 1, 0), Red, "top of the cube");
        var (w0, h0) = Extent(corrected, Red);
        var (w1, h1) = Extent(stretched, Red);
        Assert.That(h1, Is.EqualTo(h0).Within(1), "same height");
        Assert.That((float)w1 / w0, Is.EqualTo(aspect).Within(0.05f), "wider by width / height");
        // With the aspect, the cube seen along its diagonal is as wide as 2·sqrt(2) units: 2.83 / 20 of the height.
        Assert.That(w0, Is.EqualTo(2 * MathF.Sqrt(2) / 20 * H).Within(2));
    }

    [Test]
    public void PixelPerfectSquareCoversExactlyPixelsFourToSeven()
    {
        var image = TestRender.Frame("pixel-perfect", 0);
        for (int y = 2; y < 10; y++)
            for (int x = 2; x < 10; x++)
            {
                bool inside = x >= 4 && x <= 7 && y >= 4 && y <= 7;
                Pixels.AssertColor(image, x, y, inside ? (255, 255, 255) : (95, 158, 160), message: "square 4..7");
            }
        for (int x = 19; x < 62; x++)
            Pixels.AssertColor(image, x, 90, x >= 20 && x < 60 && x % 2 == 0 ? (255, 255, 255) : (95, 158, 160), message: "1-px bars");
        Pixels.AssertColor(image, 20, 20, (255, 255, 255), message: "rectangle top-left");
        Pixels.AssertColor(image, 119, 69, (255, 255, 255), message: "rectangle bottom-right");
        Pixels.AssertColor(image, 120, 69, (95, 158, 160), message: "right of the rectangle");
    }
}
