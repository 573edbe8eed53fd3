using GameApplication.Chapters.C05_Transformations;
using MyExercises;
using GameApplication.Grading;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;
using GameHosting.Imaging;

namespace Tests.Tools;

/// <summary>
/// The rubric exercises: for each, a right answer written differently from the reference (other places, other call
/// order) passes every item, and a subtly wrong one fails the item named for its mistake. Frames are rendered as the
/// checker renders them: 800x600, the exercise's golden frames and script.
/// </summary>
public class RubricTests
{
    static IReadOnlyList<RubricItem> Judge(string exerciseId, Func<Game> create)
    {
        var exercise = GameApplication.SceneCatalog.Find(exerciseId);
        var frames = OffscreenHost.Render(create, exercise.GoldenFrames, 800, 600, exercise.Script);
        var items = Rubric.For(exerciseId)!(frames);
        foreach (var (frame, image) in frames)
        {
            string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"rubric-{TestContext.CurrentContext.Test.Name}-{frame}.png".Replace('"', '\''));
            PngWriter.Write(shot, image);
            TestContext.AddTestAttachment(shot, $"the student's frame {frame}");
        }
        TestContext.Out.WriteLine(string.Join("\n", items.Select(i => $"{(i.Passed ? "pass" : "FAIL")} {i.Name}: {i.Detail}")));
        return items;
    }

    static void AssertPasses(IReadOnlyList<RubricItem> items) =>
        Assert.That(items.Where(i => !i.Passed).Select(i => $"{i.Name}: {i.Detail}"), Is.Empty);

    static void AssertFailsOnly(IReadOnlyList<RubricItem> items, string item) =>
        Assert.That(items.Where(i => !i.Passed).Select(i => i.Name), Is.EqualTo(new[] { item }), string.Join("; ", items.Select(i => $"{i.Name}: {i.Detail}")));

    [Test]
    public void TheRubricExercisesAreTheDocumentedOnes()
    {
        Assert.That(Rubric.Exercises, Is.EquivalentTo(GameApplication.Cli.CheckCommand.Exercises.Select(e => e.Id).Where(id => Rubric.For(id) != null)));
        string doc = File.ReadAllText(Path.Combine(Support.Repository.Root(), "docs", "exercises.md"));
        foreach (var exercise in GameApplication.Cli.CheckCommand.Exercises)
            Assert.That(doc, Does.Contain($"| `{exercise.Id}` |").And.Match($@"\| `{exercise.Id}` \|[^\n]*\| {(Rubric.For(exercise.Id) != null ? "rubric" : "exact")} \|"),
                $"docs/exercises.md says how {exercise.Id} is judged");
    }

    static void AssertFails(IReadOnlyList<RubricItem> items, string item) =>
        Assert.That(items.Where(i => !i.Passed).Select(i => i.Name), Does.Contain(item), string.Join("; ", items.Select(i => $"{i.Name}: {i.Detail}")));

    [TestCase("matrix-stack")]
    [TestCase("parent-child")]
    [TestCase("ortho-aspect")]
    [TestCase("polygon-modes")]
    [TestCase("culling")]
    [TestCase("polygon-smooth")]
    [TestCase("solar-system")]
    [TestCase("solar-system-custom")]
    public void TheReferencePassesItsRubricAndTheEmptyStarterFails(string id)
    {
        AssertPasses(Judge(id, GameApplication.SceneCatalog.Find(id).Create));
        var starter = new ExerciseDiscovery(GameApplication.Cli.CheckCommand.StarterAssembly).Find(id);
        Assert.That(Judge(id, starter.Create!).Any(i => !i.Passed), Is.True, "the untouched starter");
    }

    // ---- matrix-stack

    /// <summary>Three cubes elsewhere, in another order, with other turns: green first, then blue, then red.</summary>
    public class CubesElsewhere(float blueScale = 0.05f, bool blueOnGreen = false) : MatrixStackExercise
    {
        public override void Render()
        {
            base.Render();
            Cube(-0.3f, 0.25f, -0.1f, 10, 0.045f, 0, 1, 0);
            if (blueOnGreen) Cube(-0.28f, 0.27f, -0.05f, 60, blueScale, 0, 0, 1); // the mistake: one place for two cubes
            else Cube(0.3f, 0.2f, 0.25f, 60, blueScale, 0, 0, 1);
            Cube(0.1f, -0.25f, 0.3f, 5, 0.05f, 1, 0, 0);
        }

        static void Cube(float x, float y, float z, float turn, float scale, float r, float g, float b)
        {
            GL.PushMatrix();
            GL.Translate(x, y, z);
            GL.Rotate(turn, 0.0f, 1.0f, 0.0f);
            GL.Scale(scale, scale, scale);
            GL.Color3(r, g, b);
            DrawCube();
            GL.PopMatrix();
        }
    }

    [Test]
    public void MatrixStackCubesElsewherePass() => AssertPasses(Judge("matrix-stack", () => new CubesElsewhere()));

    [Test]
    public void MatrixStackACubeTooLargeFailsSmall() => AssertFailsOnly(Judge("matrix-stack", () => new CubesElsewhere(blueScale: 0.09f)), "small");

    [Test]
    public void MatrixStackTwoCubesInOnePlaceFailDifferentPlaces() =>
        AssertFailsOnly(Judge("matrix-stack", () => new CubesElsewhere(blueOnGreen: true)), "different places");

    // ---- parent-child

    /// <summary>Earth elsewhere on its orbit, drawn before Mars; its moon on another side; optionally the moon in the sun's frame.</summary>
    public class SolarElsewhere(bool moonInSunFrame = false) : GridScaffold
    {
        protected override void RenderScene()
        {
            GL.PushMatrix(); // sun
            GL.Translate(0.0f, 2.0f, 0.0f);
            Body(1.0f, 1.0f, 1.0f, 0.0f);

            GL.PushMatrix(); // earth first, on another angle and radius
            GL.Rotate(160.0f, 0.0f, 1.0f, 0.0f);
            GL.Translate(4.5f, 0.0f, 0.0f);
            Body(0.5f, 0.1f, 0.2f, 0.9f);
            if (!moonInSunFrame) Moon();
            GL.PopMatrix();
            if (moonInSunFrame) Moon(); // the mistake: the moon's Translate is taken from the sun

            GL.PushMatrix(); // mars
            GL.Rotate(30.0f, 0.0f, 1.0f, 0.0f);
            GL.Translate(6.0f, 0.0f, 0.0f);
            Body(0.5f, 0.8f, 0.2f, 0.1f);
            GL.PushMatrix(); GL.Rotate(90.0f, 0.0f, 1.0f, 0.0f); GL.Translate(1.0f, 0.0f, 0.0f); Body(0.15f, 0.7f, 0.7f, 0.7f); GL.PopMatrix();
            GL.PushMatrix(); GL.Rotate(250.0f, 0.0f, 1.0f, 0.0f); GL.Translate(1.5f, 0.0f, 0.0f); Body(0.12f, 1.0f, 1.0f, 1.0f); GL.PopMatrix();
            GL.PopMatrix();
            GL.PopMatrix();
        }

        static void Moon()
        {
            GL.PushMatrix();
            GL.Rotate(40.0f, 0.0f, 1.0f, 0.0f);
            GL.Translate(1.1f, 0.0f, 0.0f);
            Body(0.15f, 0.85f, 0.85f, 0.85f);
            GL.PopMatrix();
        }

        static void Body(float size, float r, float g, float b)
        {
            GL.PushMatrix();
            GL.Scale(size, size, size);
            GL.Color3(r, g, b);
            Primitives.DrawSphere(1);
            GL.PopMatrix();
        }
    }

    [Test]
    public void ParentChildEarthElsewherePasses() => AssertPasses(Judge("parent-child", () => new SolarElsewhere()));

    [Test]
    public void ParentChildMoonOutsideEarthsFrameFailsTheMoon() =>
        AssertFailsOnly(Judge("parent-child", () => new SolarElsewhere(moonInSunFrame: true)), "the moon");

    // ---- ortho-aspect

    /// <summary>A green cube, bigger and turned otherwise, corrected through top and bottom instead of left and right.</summary>
    public class OtherCube(bool wrongWay = false) : MatrixScene
    {
        bool useAspect = true;
        Grid grid = null!;

        public override void Initialize() { grid = new Grid(); GL.Enable(EnableCap.DepthTest); }

        public override void Update(float dTime)
        {
            if (Input.KeyPressed(Key.A)) useAspect = !useAspect;
        }

        public override void Render()
        {
            float aspect = Width / (float)Height;
            GL.MatrixMode(MatrixMode.Projection);
            GL.LoadIdentity();
            if (!useAspect) GL.Ortho(-10, 10, -10, 10, -100, 100);
            else if (wrongWay) GL.Ortho(-10 / aspect, 10 / aspect, -10, 10, -100, 100); // the mistake: height / width
            else GL.Ortho(-10, 10, -10 / aspect, 10 / aspect, -100, 100);
            GL.MatrixMode(MatrixMode.Modelview);
            GL.LoadIdentity();
            LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
            grid.Render();
            GL.Rotate(20.0f, 0.0f, 1.0f, 0.0f);
            GL.Scale(1.5f, 1.5f, 1.5f);
            GL.Color3(0.1f, 0.9f, 0.2f);
            DrawCube();
        }
    }

    [Test]
    public void OrthoAspectCorrectedThroughTopAndBottomPasses() => AssertPasses(Judge("ortho-aspect", () => new OtherCube()));

    [Test]
    public void OrthoAspectHeightOverWidthFailsAspect() => AssertFailsOnly(Judge("ortho-aspect", () => new OtherCube(wrongWay: true)), "aspect");

    // ---- polygon-modes

    /// <summary>Five squares in a column or a diamond ring, of other sizes, wound either way, in the book's order of modes.</summary>
    public class FiveSquares(bool clockwise = false, int count = 5, bool noModes = false, bool diamonds = false) : Game
    {
        public override void Render()
        {
            (MaterialFace Face, PolygonMode Mode)[] modes =
            [
                (MaterialFace.Front, PolygonMode.Line), (MaterialFace.Back, PolygonMode.Point), (MaterialFace.FrontAndBack, PolygonMode.Fill),
                (MaterialFace.Back, PolygonMode.Line), (MaterialFace.FrontAndBack, PolygonMode.Line),
            ];
            GL.Color3(1.0f, 0.9f, 0.2f);
            for (int i = 0; i < count; i++)
            {
                if (!noModes) GL.PolygonMode(modes[i].Face, modes[i].Mode);
                float x = diamonds ? 0.6f * MathF.Cos(i * 1.25f) : 0.3f * (i % 2) - 0.15f, y = diamonds ? 0.6f * MathF.Sin(i * 1.25f) : 0.8f - 0.38f * i;
                float r = 0.08f + 0.02f * i;
                var corners = diamonds
                    ? new[] { (x + r, y), (x, y + r), (x - r, y), (x, y - r) }
                    : [(x - r, y - r), (x + r, y - r), (x + r, y + r), (x - r, y + r)];
                if (clockwise) Array.Reverse(corners);
                GL.Begin(PrimitiveType.Polygon);
                foreach (var (cx, cy) in corners) GL.Vertex3(cx, cy, 0.0f);
                GL.End();
            }
            GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Fill);
            GL.Color3(1.0f, 1.0f, 1.0f);
        }
    }

    [Test]
    public void PolygonModesSquaresInAColumnPass() => AssertPasses(Judge("polygon-modes", () => new FiveSquares()));

    [Test]
    public void PolygonModesClockwiseSquaresPass() => AssertPasses(Judge("polygon-modes", () => new FiveSquares(clockwise: true)));

    [Test]
    public void PolygonModesDiamondsPass() => AssertPasses(Judge("polygon-modes", () => new FiveSquares(diamonds: true)));

    [Test]
    public void PolygonModesFourSquaresFailFiveSquares() => AssertFails(Judge("polygon-modes", () => new FiveSquares(count: 4)), "five squares");

    [Test]
    public void PolygonModesWithoutModesFailModesInOrder() => AssertFailsOnly(Judge("polygon-modes", () => new FiveSquares(noModes: true)), "modes in order");

    // ---- culling

    /// <summary>A small orange counter-clockwise triangle up and to the right; optionally wound clockwise or with culling never enabled.</summary>
    public class CulledTriangle(bool clockwise = false, bool cullingOn = true) : Game
    {
        bool frontClockwise;

        public override void Update(float dTime)
        {
            if (Input.KeyPressed(Key.Space)) frontClockwise = !frontClockwise;
        }

        public override void Render()
        {
            if (cullingOn) GL.Enable(EnableCap.CullFace);
            GL.FrontFace(frontClockwise ? FrontFaceDirection.Cw : FrontFaceDirection.Ccw);
            GL.Color3(1.0f, 0.5f, 0.0f);
            GL.Begin(PrimitiveType.Triangles);
            var corners = new[] { (0.2f, 0.1f), (0.8f, 0.3f), (0.4f, 0.7f) };
            if (clockwise) Array.Reverse(corners);
            foreach (var (x, y) in corners) GL.Vertex3(x, y, 0.0f);
            GL.End();
            GL.FrontFace(FrontFaceDirection.Ccw);
            GL.Disable(EnableCap.CullFace);
            GL.Color3(1.0f, 1.0f, 1.0f);
        }
    }

    [Test]
    public void CullingAnotherTrianglePasses() => AssertPasses(Judge("culling", () => new CulledTriangle()));

    [Test]
    public void CullingWithoutCullFaceFailsCulled() => AssertFailsOnly(Judge("culling", () => new CulledTriangle(cullingOn: false)), "culled");

    [Test]
    public void CullingAClockwiseTriangleFailsTriangleShows() => AssertFails(Judge("culling", () => new CulledTriangle(clockwise: true)), "triangle shows");

    // ---- polygon-smooth

    /// <summary>Two green triangles of other shapes, low and high; optionally both on the left, or squares.</summary>
    public class TwoTriangles(bool bothLeft = false, bool squares = false) : Game
    {
        public override void Render()
        {
            GL.Color3(0.2f, 0.9f, 0.3f);
            GL.Disable(EnableCap.PolygonSmooth);
            Shape(bothLeft ? -0.9f : -0.7f, -0.6f);
            if (!GL.IsEnabled(EnableCap.PolygonSmooth)) GL.Enable(EnableCap.PolygonSmooth);
            GL.Enable(EnableCap.Blend);
            GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
            Shape(bothLeft ? -0.4f : 0.3f, 0.1f);
            GL.Disable(EnableCap.Blend);
            GL.Disable(EnableCap.PolygonSmooth);
            GL.Color3(1.0f, 1.0f, 1.0f);
        }

        void Shape(float x, float y)
        {
            GL.Begin(squares ? PrimitiveType.Quads : PrimitiveType.Triangles);
            GL.Vertex3(x, y, 0.0f);
            GL.Vertex3(x + 0.3f, y, 0.0f);
            GL.Vertex3(x + 0.3f, y + 0.5f, 0.0f);
            if (squares) GL.Vertex3(x, y + 0.5f, 0.0f);
            GL.End();
        }
    }

    [Test]
    public void PolygonSmoothOtherTrianglesPass() => AssertPasses(Judge("polygon-smooth", () => new TwoTriangles()));

    [Test]
    public void PolygonSmoothBothOnTheLeftFailLeftAndRight() => AssertFailsOnly(Judge("polygon-smooth", () => new TwoTriangles(bothLeft: true)), "left and right");

    [Test]
    public void PolygonSmoothSquaresFailTwoTriangles() => AssertFailsOnly(Judge("polygon-smooth", () => new TwoTriangles(squares: true)), "two triangles");

    // ---- solar-system

    /// <summary>
    /// A solar system of its own: an orange sun, three planets of other colours, sizes and speeds, a moon each, seen from
    /// another camera over a grid drawn here. The mistakes: a sun that drifts, one planet only, nothing moving.
    /// </summary>
    public class OwnSolarSystem(bool sunDrifts = false, int planets = 3, bool still = false) : Game
    {
        float seconds;

        public override void Initialize() => GL.Enable(EnableCap.DepthTest);

        public override void Update(float dTime)
        {
            if (!still) seconds += dTime;
        }

        public override void Render()
        {
            GL.MatrixMode(MatrixMode.Projection);
            GL.LoadIdentity();
            var projection = OpenTK.Matrix4.CreatePerspectiveFieldOfView(MathF.PI / 4, Width / (float)Height, 0.1f, 100.0f);
            GL.LoadMatrix(ref projection);
            GL.MatrixMode(MatrixMode.Modelview);
            var view = OpenTK.Matrix4.LookAt(new OpenTK.Vector3(0, 9, 12), OpenTK.Vector3.Zero, OpenTK.Vector3.UnitY);
            GL.LoadMatrix(ref view);

            GL.Color3(0.5f, 0.5f, 0.5f);
            GL.Begin(PrimitiveType.Lines);
            for (int i = -10; i <= 10; i++)
            {
                GL.Vertex3(i, 0.0f, -10.0f); GL.Vertex3(i, 0.0f, 10.0f);
                GL.Vertex3(-10.0f, 0.0f, i); GL.Vertex3(10.0f, 0.0f, i);
            }
            GL.End();

            GL.PushMatrix();
            GL.Translate(sunDrifts ? seconds * 0.4f : 0.0f, 1.0f, 0.0f);
            Body(1.2f, 1.0f, 0.55f, 0.1f);
            (float Radius, float Speed, float Size, float R, float G, float B)[] orbits =
                [(3.0f, 50.0f, 0.4f, 0.9f, 0.2f, 0.9f), (5.0f, 30.0f, 0.55f, 0.2f, 0.5f, 1.0f), (7.0f, 20.0f, 0.5f, 0.9f, 0.1f, 0.1f)];
            foreach (var o in orbits.Take(planets))
            {
                GL.PushMatrix();
                GL.Rotate(o.Speed * seconds + o.Radius * 40.0f, 0.0f, 1.0f, 0.0f);
                GL.Translate(o.Radius, 0.0f, 0.0f);
                Body(o.Size, o.R, o.G, o.B);
                GL.Rotate(120.0f * seconds + 80.0f, 0.0f, 1.0f, 0.0f);
                GL.Translate(o.Size * 2.2f, 0.0f, 0.0f);
                Body(o.Size * 0.35f, 0.9f, 0.9f, 0.9f);
                GL.PopMatrix();
            }
            GL.PopMatrix();
            GL.Color3(1.0f, 1.0f, 1.0f);
        }

        static void Body(float size, float r, float g, float b)
        {
            GL.PushMatrix();
            GL.Scale(size, size, size);
            GL.Color3(r, g, b);
            Primitives.DrawSphere(2);
            GL.PopMatrix();
        }
    }

    [TestCase("solar-system")]
    [TestCase("solar-system-custom")]
    public void SolarSystemOfItsOwnPasses(string id) => AssertPasses(Judge(id, () => new OwnSolarSystem()));

    [Test]
    public void SolarSystemADriftingSunFailsStationarySun() => AssertFailsOnly(Judge("solar-system", () => new OwnSolarSystem(sunDrifts: true)), "one stationary sun");

    [Test]
    public void SolarSystemOnePlanetFailsPlanetsWithMoons() => AssertFailsOnly(Judge("solar-system", () => new OwnSolarSystem(planets: 1)), "planets with moons");

    [Test]
    public void SolarSystemStandingStillFailsOrbits() => AssertFailsOnly(Judge("solar-system", () => new OwnSolarSystem(still: true)), "orbits");
}
