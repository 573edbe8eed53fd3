using GameApplication;
using GameApplication.Cli;
using Tests.Support;

namespace Tests.Tools;

/// <summary>The check command's usage errors, run in this process: a child process would add nothing.</summary>
public class CheckCliTests
{
    static void AssertUserError(Cli.Result result, string mentions)
    {
        Assert.Multiple(() =>
        {
            Assert.That(result.ExitCode, Is.EqualTo(2), result.Stderr);
            Assert.That(result.Stderr, Does.Contain(mentions));
            Assert.That(result.Stderr, Does.Not.Contain("   at "), "no stack trace");
        });
    }

    [Test]
    public void AMissingAssemblyIsNamed()
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "missing-student.dll");
        AssertUserError(Cli.RunInProcess("check", "--all", "--assembly", path), path);
    }

    [Test]
    public void AFileThatIsNotAnAssemblyIsNamed()
    {
        string path = Path.Combine(TestContext.CurrentContext.WorkDirectory, "readme-not-a-dll.dll");
        File.WriteAllText(path, "not a dll");
        var result = Cli.RunInProcess("check", "--all", "--assembly", path);
        AssertUserError(result, path);
        Assert.That(result.Stderr, Does.Contain("not a .NET assembly"));
    }

    [Test]
    public void AnUnknownIdOrADemoIsAUserError()
    {
        AssertUserError(Cli.RunInProcess("check", "no-such-exercise"), "unknown scene 'no-such-exercise'");
        AssertUserError(Cli.RunInProcess("check", "primitives-sample"), "'primitives-sample' is a demo, not an exercise");
    }

    [Test]
    public void IdsAndAllTogetherAreRefused() =>
        AssertUserError(Cli.RunInProcess("check", "--all", "primitives-sample"), "not both");

}
