using System.Globalization;
using GameApplication;
using GameFramework;
using GameFramework.Exercises;
using GameApplication.Grading;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;
using Tests.Support;
using GameHosting.Imaging;

namespace Tests.Window;

/// <summary>
/// <c>window &lt;exercise&gt; --assembly/--student</c>: the student's scene and the reference run in step in one window,
/// each in its own GL context with its own textures; every view is what the offscreen host renders.
/// </summary>
public class ComparisonWindowTests
{
    const int Frame = 12;

    static RgbaImage Window(string exercise, string view, params string[] student)
    {
        if (string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY")))
            Assert.Ignore("no X display (DISPLAY is not set): the window test runs under Xvfb, as .ci/run does");
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"compare-{exercise}-{view}.png");
        var result = Cli.Run(["window", exercise, .. student, "--frames", Frame.ToString(CultureInfo.InvariantCulture), "--view", view, "--screenshot", shot]);
        Assert.That(result.ExitCode, Is.Zero, result.Stdout + result.Stderr);
        TestContext.AddTestAttachment(shot, $"{exercise}, {view} view");
        return Png.Read(shot);
    }

    static string TestAssembly => typeof(ComparisonWindowTests).Assembly.Location;

    [Test]
    public void FlippedToTheReferenceTheWindowShowsTheReferencesFrame()
    {
        // A textured exercise: the student's scene loads another texture in its own context; neither may see the other's.
        var exercise = SceneCatalog.Find(StudentCheckerPlane.Id);
        var reference = Window(exercise.Id, "reference", "--assembly", TestAssembly);
        Assert.That(ImageDiff.Compare(TestRender.Frame(exercise.Id, Frame, 800, 600), reference).DifferingPixels, Is.Zero,
            "the reference in the window is the reference offscreen");
        var student = Window(exercise.Id, "student", "--assembly", TestAssembly);
        Assert.That(ImageDiff.Compare(TestRender.Frame(() => new StudentCheckerPlane(), Frame, 800, 600), student).DifferingPixels, Is.Zero,
            "the student's scene in the window is the student's offscreen");
    }

    [Test]
    public void TheDiffIsMagentaExactlyWhereStudentAndReferenceDiffer()
    {
        // The in-tree starter of an animated exercise: the reference must have run the same steps.
        var diff = Window("solar-system", "diff", "--student");
        var offscreen = ImageDiff.Compare(TestRender.Frame("solar-system", Frame, 800, 600),
            TestRender.Frame(new ExerciseDiscovery(GameApplication.Cli.CheckCommand.StarterAssembly).Find("solar-system").Create!, Frame, 800, 600));
        int magenta = 0;
        for (int y = 0; y < 600; y++) for (int x = 0; x < 800; x++) if (diff[x, y] == (255, 0, 255, 255)) magenta++;
        Assert.That(offscreen.DifferingPixels, Is.GreaterThan(1000), "the starter lacks the planets");
        Assert.That(magenta, Is.EqualTo(offscreen.DifferingPixels), "magenta pixels in the window's diff = differing pixels offscreen");
    }

    [Test]
    public void SideBySideShowsBothHalves()
    {
        var side = Window("solar-system", "side", "--student");
        Assert.That(side[400, 10], Is.EqualTo(side[10, 10]), "the band above both pictures");
        Assert.That(ImageDiff.Compare(Crop(side, 0), Crop(side, 400)).DifferingPixels, Is.GreaterThan(100),
            "left (the starter) and right (the reference) differ");
    }

    static RgbaImage Crop(RgbaImage image, int left)
    {
        var crop = new RgbaImage(400, 300);
        for (int y = 0; y < 300; y++) for (int x = 0; x < 400; x++) crop[x, y] = image[left + x, 150 + y];
        return crop;
    }
}

/// <summary>A wrong answer to the taxi-texture exercise that loads a texture of its own: the checkerboard.</summary>
[Exercise(Id)]
public sealed class StudentCheckerPlane : Game
{
    public const string Id = "textured-planes-3-taxi";
    int texture;

    public override void Initialize()
    {
        TextureManager.Instance.Initialize();
        texture = TextureManager.Instance.LoadTexture("Assets/checker.png");
    }

    public override void Render()
    {
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, TextureManager.Instance.GetGLHandle(texture));
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(0, 1); GL.Vertex2(-0.5f, -0.5f);
        GL.TexCoord2(1, 1); GL.Vertex2(0.5f, -0.5f);
        GL.TexCoord2(1, 0); GL.Vertex2(0.5f, 0.5f);
        GL.TexCoord2(0, 0); GL.Vertex2(-0.5f, 0.5f);
        GL.End();
        GL.Disable(EnableCap.Texture2D);
    }

    public override void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(texture);
        TextureManager.Instance.Shutdown();
    }
}
