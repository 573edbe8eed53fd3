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
}
