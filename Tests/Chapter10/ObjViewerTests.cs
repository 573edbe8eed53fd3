using GameApplication.Chapters.C10_Optimization;
using GameApplication.Cli;
using GameFramework;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.ObjMeshes;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>
/// The OBJ viewer (`view FILE`): any OBJ given on the command line, framed, shaded (normals smoothed by angle when
/// the file has none), seen from its front first; broken and empty files are reported before anything opens.
/// </summary>
[TestOf(typeof(ObjViewer))]
public class ObjViewerTests
{
    static readonly string MeshFolder = Path.Combine(AppContext.BaseDirectory, "ObjMeshes", "Meshes");

    static string Work(string name) => Path.Combine(TestContext.CurrentContext.WorkDirectory, name);

    static RgbaImage View(string path, int frame = 0) =>
        TestRender.Frame(() => new ObjViewer(path, ViewCommand.Framed(ObjLoader.Load(path))), frame);

    /// <summary>Where the viewer's camera at frame 0 (orbit 0, 25° up, 2.5 bounding radii away on the +Z side) puts a
    /// point of the file, by our own maths: the mesh's box centred and scaled to a radius of 1.</summary>
    static (int X, int Y) PixelOf(ObjMesh mesh, Vector3 point)
    {
        var p = mesh.Positions;
        var min = new Vector3(float.MaxValue, float.MaxValue, float.MaxValue);
        var max = new Vector3(float.MinValue, float.MinValue, float.MinValue);
        for (int i = 0; i < p.Length; i += 3)
        {
            min = new Vector3(MathF.Min(min.X, p[i]), MathF.Min(min.Y, p[i + 1]), MathF.Min(min.Z, p[i + 2]));
            max = new Vector3(MathF.Max(max.X, p[i]), MathF.Max(max.Y, p[i + 1]), MathF.Max(max.Z, p[i + 2]));
        }
        var centre = (min + max) * 0.5f;
        float radius = (max - min).Length * 0.5f, e = 25 * MathF.PI / 180;
        var eye = new Vector3(0, MathF.Sin(e), MathF.Cos(e)) * 2.5f;
        var viewProjection = Matrix4.Perspective(60, 400 / 300f, 0.01f, 100) * Matrix4.LookAt(eye, Vector3.Zero, Vector3.UnitY);
        var ndc = Matrix4.MultiplyPoint(viewProjection, (point - centre) * (1 / radius));
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    /// <summary>The viewer's light on the default material: 0.2 × 0.2 global ambient in every channel, plus the green
    /// light's ambient (× 0.2) and diffuse (× 0.8 × N·L) in green, L the eye-space direction (0, 0.5, 0.5).</summary>
    static (int R, int G, int B) Lit(Vector3 eyeSpaceNormal)
    {
        float nDotL = MathF.Max(0, Vector3.Dot(eyeSpaceNormal, new Vector3(0, 0.5f, 0.5f)) / new Vector3(0, 0.5f, 0.5f).Length);
        int ambient = (int)MathF.Round(0.04f * 255);
        return (ambient, (int)MathF.Round((0.04f + 0.2f + 0.8f * nDotL) * 255), ambient);
    }

    static bool IsBackground(RgbaImage image, (int X, int Y) at)
    {
        var (r, g, b, _) = image[at.X, at.Y];
        return (r, g, b) == ((byte)Pixels.CadetBlue.R, (byte)Pixels.CadetBlue.G, (byte)Pixels.CadetBlue.B);
    }

    [Test]
    public void Starts_in_front_of_the_model()
    {
        // The block's tower stands on its left (-X) half: seen from the front (+Z) it is on the left of the picture,
        // from the back on the right.
        string path = Path.Combine(MeshFolder, "l-block.obj");
        var mesh = ObjLoader.Load(path);
        var image = View(path);
        var tower = PixelOf(mesh, new Vector3(-0.5f, 1.6f, 0.5f));
        var besideTower = PixelOf(mesh, new Vector3(0.5f, 1.6f, 0.5f));
        Assert.That(IsBackground(image, tower), Is.False, $"the tower's front at {tower}: {image[tower.X, tower.Y]}");
        Assert.That(IsBackground(image, besideTower), Is.True, $"nothing right of the tower at {besideTower}: {image[besideTower.X, besideTower.Y]}");
        // The front face is lit as a face whose normal is +Z seen from 25° above (so it is the front, not the back).
        float e = 25 * MathF.PI / 180;
        Pixels.AssertColor(image, tower.X, tower.Y, Lit(new Vector3(0, -MathF.Sin(e), MathF.Cos(e))), 2, "the tower's front face");
    }

    [Test]
    public void A_file_without_normals_is_shaded_face_by_face()
    {
        // Without normals every face had the one current normal and the cube was a one-colour silhouette.
        string path = Path.Combine(MeshFolder, "cube.obj");
        var mesh = ObjLoader.Load(path);
        Assert.That(mesh.HasNormals, Is.False);
        var image = View(path);
        float e = 25 * MathF.PI / 180;
        var front = PixelOf(mesh, new Vector3(0, 0, 1));
        var top = PixelOf(mesh, new Vector3(0, 1, 0));
        // In eye space the front normal (0, 0, 1) tilts to (0, -sin 25°, cos 25°), the top one (0, 1, 0) to (0, cos 25°, sin 25°).
        var (frontColour, topColour) = (Lit(new Vector3(0, -MathF.Sin(e), MathF.Cos(e))), Lit(new Vector3(0, MathF.Cos(e), MathF.Sin(e))));
        Assert.That(topColour.G - frontColour.G, Is.GreaterThan(100), "the two faces differ visibly by our maths");
        Pixels.AssertColor(image, front.X, front.Y, frontColour, 2, "the front face");
        Pixels.AssertColor(image, top.X, top.Y, topColour, 2, "the top face");
    }

    [Test]
    public void Renders_a_file_given_on_the_command_line()
    {
        string obj = Work("quad-no-normals.obj");
        // A quad far from the origin, without normals, wound clockwise seen from +Z: the viewer must still frame it and
        // light it (the side it shows gets the reversed normal).
        File.WriteAllText(obj, "v 100 50 7\nv 100 52 7\nv 102 52 7\nv 102 50 7\nf 1 2 3 4\n");
        string png = Work("view.png");
        var result = Cli.RunInProcess("view", obj, "--out", png, "--size", "80x60");
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        Assert.That(result.Stderr, Is.Empty);
        var image = Png.Read(png);
        float e = 25 * MathF.PI / 180;
        Pixels.AssertColor(image, 40, 30, Lit(new Vector3(0, -MathF.Sin(e), MathF.Cos(e))), 2, "the quad in the middle, facing the camera");
        Pixels.AssertColor(image, 1, 1, Pixels.CadetBlue, 0, "background");

        result = Cli.RunInProcess("view", TestObjectAssetTests.AssetPath, "--out", png, "--size", "80x60");
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        var (r, g, b, _) = Png.Read(png)[40, 30];
        Assert.That(g > 60 && r < 40 && b < 40, Is.True, "the lit head");
    }

    [Test]
    public void A_broken_file_is_reported_before_anything_opens()
    {
        string obj = Work("broken-view.obj");
        File.WriteAllText(obj, "v 0 0 0\nv 1 0\n");
        var result = Cli.RunInProcess("view", obj);
        Assert.That(result.ExitCode, Is.EqualTo(2));
        Assert.That(result.Stderr.Trim(), Does.StartWith("error: ").And.Contain("broken-view.obj:2: 'v' needs 3 to 7 numbers"));
    }

    [TestCase("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "3 vertices")]
    [TestCase("", "0 vertices")]
    [TestCase("v 0 0 0\nv 1 0 0\nl 1 2\n", "2 vertices")]
    public void A_file_without_faces_is_an_error_and_writes_no_picture(string text, string counts)
    {
        string obj = Work("no-faces.obj"), png = Work("no-faces.png");
        File.WriteAllText(obj, text);
        File.Delete(png);
        var result = Cli.RunInProcess("view", obj, "--out", png);
        Assert.That(result.ExitCode, Is.EqualTo(2), "nothing to show is bad input for the viewer");
        var lines = result.Stderr.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.That(lines[^1], Is.EqualTo($"error: {obj}: no faces to show ({counts}, 0 triangles)"));
        Assert.That(File.Exists(png), Is.False, "no blank picture");
        Assert.That(result.Stdout, Is.Empty);
    }

    [Test]
    public void An_unknown_statement_is_a_warning_and_the_mesh_is_shown()
    {
        string obj = Work("with-vw.obj"), png = Work("with-vw.png");
        File.WriteAllText(obj, "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvw 0.5\nf 1 2 3\n");
        var result = Cli.RunInProcess("view", obj, "--out", png, "--size", "80x60");
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        Assert.That(result.Stderr.Trim(), Is.EqualTo($"warning: {obj}:4: 'vw' is no statement this reader knows: skipped"));
        Assert.That(IsBackground(Png.Read(png), (40, 30)), Is.False, "the triangle is drawn");
    }
}
