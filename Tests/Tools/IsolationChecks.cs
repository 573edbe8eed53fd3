using GameApplication.Cli;
using GameApplication.Grading;

namespace Tests.Tools;

/// <summary>
/// A student's code runs in a process of its own: whatever one exercise does — overflow the stack, hang, allocate
/// without end, call Environment.Exit, write to a wild address, throw — that exercise fails with the reason, and
/// every other exercise is graded as if it had run alone. The checker runs in this process; the students' in theirs.
/// </summary>
public static class IsolationChecks
{
    static readonly IsolationLimits Limits = new(TimeSpan.FromSeconds(3), IsolationLimits.MinMemoryMegabytes);

    internal static (int ExitCode, string Stdout, string[] Csv) Check(string[] ids, string assembly, Isolation isolation, string name)
    {
        string report = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        var stdout = new StringWriter();
        int code = CheckCommand.Run(ids, false, assembly, false, report, Limits, isolation, stdout, new StringWriter());
        return (code, stdout.ToString(), File.ReadAllLines(Path.Combine(report, "summary.csv")));
    }

    internal static void AssertVerdicts((int ExitCode, string Stdout, string[] Csv) run)
    {
        Assert.That(run.ExitCode, Is.EqualTo(1), run.Stdout);
        var rows = run.Csv.Skip(1).Select(l => l.Split(',', 9)).ToDictionary(f => f[0]);
        Assert.Multiple(() =>
        {
            foreach (var (id, outcome, reason) in StudentAssemblies.MixedVerdicts)
            {
                Assert.That(rows.ContainsKey(id), Is.True, $"{id} is in the CSV");
                if (!rows.TryGetValue(id, out var row)) continue;
                Assert.That(row[4], Is.EqualTo(GameApplication.Grading.Outcomes.Label(outcome)), $"{id}: {string.Join(',', row)}");
                string line = run.Stdout.Split('\n').Single(l => l.Contains($"  {id} "));
                Assert.That(line, Does.Contain(reason), id);
            }
        });
    }
}

// Two fixtures, so the two checks (each waiting on processes of its own) can run beside each other and beside the
// rest; the longest fixtures of the namespace start first, so the others fill the second thread beside them.
[Order(1)]
public class IsolationPerExerciseTests
{
    [Test]
    public void EachWayOfBreakingFailsOnlyItsOwnExerciseAndTheReportIsWritten()
    {
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        // The hang comes first: in-process, its abandoned thread went on to break the exercise after it.
        string[] order = ["rotate", "polygon-modes", "polygon-smooth", "culling", "scale-quarter", "box-demo", "matrix-stack", "ortho-aspect"];
        var run = IsolationChecks.Check(order, assembly, Isolation.PerExercise, "tools-isolation-per-exercise");
        IsolationChecks.AssertVerdicts(run);
        string line = run.Stdout.Split('\n').Single(l => l.Contains("  ortho-aspect "));
        Assert.That(line, Does.Contain("(in Indexing.Render, Mixed.cs:"), "located at the student's line, not at the list's ThrowHelper");
        Assert.That(run.Stdout.Split('\n').Single(l => l.Contains("  polygon-smooth ")), Does.Contain("Recursing.Deeper"));
    }
}

[Order(1)]
public class IsolationPerStudentTests
{
    [Test]
    public void TheSameVerdictsInReverseOrderWithOneProcessPerStudent()
    {
        string assembly = StudentAssemblies.Build("Mixed", StudentAssemblies.MixedSource);
        var order = StudentAssemblies.MixedVerdicts.Select(v => v.Id).Reverse().ToArray();
        IsolationChecks.AssertVerdicts(IsolationChecks.Check(order, assembly, Isolation.PerStudent, "tools-isolation-per-student"));
    }
}
