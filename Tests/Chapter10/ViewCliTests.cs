using GameFramework.Imaging;
using Tests.ObjMeshes;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>`view FILE`: the viewer scene opens any OBJ given on the command line (offscreen with --out).</summary>
public class ViewCliTests
{
    [Test]
    public void Renders_a_file_given_on_the_command_line()
    {
        string dir = TestContext.CurrentContext.WorkDirectory;
        string obj = Path.Combine(dir, "quad-no-normals.obj");
        // A quad far from the origin, without normals, wound clockwise: the viewer must still frame and show it.
        File.WriteAllText(obj, "v 100 50 7\nv 100 52 7\nv 102 52 7\nv 102 50 7\nf 1 2 3 4\n");
        string png = Path.Combine(dir, "view.png");
        var result = Cli.RunInProcess("view", obj, "--out", png, "--size", "80x60");
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        var image = Png.Read(png);
        Pixels.AssertColor(image, 40, 30, (51, 204, 51), 1, "the unlit quad in the middle");
        Pixels.AssertColor(image, 1, 1, Pixels.CadetBlue, 0, "background");

        result = Cli.RunInProcess("view", TestObjectAssetTests.AssetPath, "--out", png, "--size", "80x60");
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        var (r, g, b, _) = Png.Read(png)[40, 30];
        Assert.That(g > 60 && r < 40 && b < 40, Is.True, "the lit head");
    }

    [Test]
    public void A_broken_file_is_reported_before_anything_opens()
    {
        string obj = Path.Combine(TestContext.CurrentContext.WorkDirectory, "broken-view.obj");
        File.WriteAllText(obj, "v 0 0 0\nv 1 0\n");
        var result = Cli.RunInProcess("view", obj);
        Assert.That(result.ExitCode, Is.EqualTo(2));
        Assert.That(result.Stderr.Trim(), Does.StartWith("error: ").And.Contain("broken-view.obj:2: 'v' needs 3 to 7 numbers"));
    }
}
