using Tests.Support;

namespace Tests.ObjMeshes;

/// <summary>`obj-info` as a user runs it: counts for a good file, one error line and exit code 2 for a bad one.</summary>
public class ObjInfoCliTests
{
    [Test]
    public void Prints_the_counts_of_the_stand_in_head()
    {
        var result = Cli.RunInProcess("obj-info", TestObjectAssetTests.AssetPath);
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        Assert.That(result.Stdout, Does.Contain("vertices:            514"));
        Assert.That(result.Stdout, Does.Contain("triangles:           996 (from 996 faces)"));
        Assert.That(result.Stderr, Is.Empty);
    }

    [TestCase("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "broken.obj:3: vertex index 3 is out of range")]
    [TestCase("v 0 0 0\nvt 0.5\nv 1 0 oops\n", "broken.obj:3: 'oops' is not a number")]
    public void A_broken_file_gives_one_error_line_and_exit_code_2(string text, string expected)
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "broken.obj");
        File.WriteAllText(path, text);
        var result = Cli.RunInProcess("obj-info", path);
        Assert.That(result.ExitCode, Is.EqualTo(2));
        Assert.That(result.Stdout, Is.Empty);
        var lines = result.Stderr.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.That(lines, Has.Length.EqualTo(1), result.Stderr);
        Assert.That(lines[0], Does.StartWith("error: ").And.Contain(expected));
    }

    [Test]
    public void A_missing_file_exits_2()
    {
        var result = Cli.RunInProcess("obj-info", "no-such-file.obj");
        Assert.That(result.ExitCode, Is.EqualTo(2));
        Assert.That(result.Stderr.Trim(), Is.EqualTo("error: no-such-file.obj: no such OBJ file"));
    }

    static string Write(string name, string text)
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        File.WriteAllText(path, text);
        return path;
    }

    [Test]
    public void A_file_without_faces_prints_its_counts_and_warns_that_there_is_nothing_to_draw()
    {
        string path = Write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
        var result = Cli.RunInProcess("obj-info", path);
        Assert.That(result.ExitCode, Is.EqualTo(0), "a file of points is valid OBJ, and its counts are the answer");
        Assert.That(result.Stdout, Does.Contain("triangles:           0 (from 0 faces)"));
        Assert.That(result.Stderr.Trim(), Is.EqualTo($"warning: {path}: no faces: nothing to draw"));
    }

    [Test]
    public void Skipped_statements_and_mixed_faces_are_one_warning_line_each_and_the_mesh_is_read()
    {
        string path = Write("warnings.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvw 1\nvw 2\nl 1 2\nf 1//1 2//1 3\n");
        var result = Cli.RunInProcess("obj-info", path);
        Assert.That(result.ExitCode, Is.EqualTo(0), result.Stderr);
        Assert.That(result.Stdout, Does.Contain("triangles:           1 (from 1 faces)"));
        Assert.That(result.Stderr.Split('\n', StringSplitOptions.RemoveEmptyEntries), Is.EqualTo(new[]
        {
            $"warning: {path}:5: 'vw' is no statement this reader knows: skipped, and 1 more unknown statement line(s) after it",
            $"warning: {path}:7: 'l' is not drawn (only faces are)",
            $"warning: {path}:8: the face corner '3' is not of the form of the file's first (v//vn): 1 corner(s) without a normal take their triangle's face normal",
        }));
    }
}
