using GameApplication;
using GameApplication.Overlay;
using GameFramework;
using GradingWorker;
using OpenTK.Graphics.OpenGL;
using Tests.Tools;

namespace Tests.Window;

/// <summary>
/// The comparison window's live verdict, read back from the lines the overlay drew: a right and a wrong student of
/// an exercise judged exactly (matching % and PASS/FAIL) and of one judged by a rubric (each item PASS/FAIL), the
/// verdict being the checker's own (<see cref="GameApplication.Grading.ExerciseChecker.Judge"/>).
/// </summary>
// The window runs its scenes in this process with the process's one texture and mesh manager: it runs alone.
[NonParallelizable]
public class LiveVerdictTests
{
    static ExerciseImplementation Starter(string id) => new ExerciseDiscovery(GameApplication.Cli.CheckCommand.StarterAssembly).Find(id);

    /// <summary>The window on <paramref name="exerciseId"/> with <paramref name="student"/>, side by side at frame 0: the lines the overlay drew, and the verdict behind them.</summary>
    static (IReadOnlyList<OverlayLine> Shown, GameApplication.Grading.ExerciseResult? Result) SideBySide(string exerciseId, ExerciseImplementation student)
    {
        TestWindow.RequireDisplay();
        Assert.That(student.Create, Is.Not.Null, student.Problem);
        using var window = TestWindow.Started(MainGameWindow.OpenComparison(SceneCatalog.Find(exerciseId), student));
        try
        {
            window.Comparison!.View = CompareView.Side;
            window.RenderGame();
            window.DrawOverlay();
            GameHosting.GLCheck.ThrowIfError("the comparison and its overlay");
            var shown = window.Overlay.Shown;
            TestContext.Out.WriteLine(string.Join(Environment.NewLine, shown.Select(l => l.Text)));
            return (shown, window.Comparison.Judgement.Result);
        }
        finally
        {
            window.StopScene();
            window.Comparison?.Dispose();
        }
    }

    /// <summary>The lines on screen as one text, spaces collapsed (a verdict wraps over lines at the window's width).</summary>
    static string Text(IReadOnlyList<OverlayLine> shown) => System.Text.RegularExpressions.Regex.Replace(string.Join(" ", shown.Select(l => l.Text)), @"\s+", " ");

    [Test]
    public void AnExactExerciseShowsItsMatchingPercentAndPassOrFail()
    {
        var (right, rightResult) = SideBySide("scale-quarter", new ExerciseImplementation("scale-quarter", "RightScale", () => new RightScaleQuarter(), null));
        Assert.That(Text(right), Does.Contain("PASS frame 0: 100.000% of pixels match the reference (the check needs 99.900%)"));
        Assert.That(right.Single(l => l.Text.StartsWith("PASS", StringComparison.Ordinal)).Color.G, Is.GreaterThan(200), "in green");
        Assert.That(rightResult!.Passed, Is.True);

        var (wrong, wrongResult) = SideBySide("scale-quarter", Starter("scale-quarter")); // the starter does not scale
        Assert.That(Text(wrong), Does.Match(@"FAIL frame 0: \d+\.\d{3}% of pixels match the reference"));
        Assert.That(Text(wrong), Does.Not.Contain("PASS"));
        Assert.That(wrongResult!.Passed, Is.False);
        Assert.That(Text(wrong), Does.Contain(GameApplication.Grading.ExerciseResult.Percent(wrongResult.MatchingFraction)), "the checker's figure");
    }

    [Test]
    public void ARubricExerciseShowsEachItemPassOrFail()
    {
        string squares = StudentAssemblies.Build("VerdictSquares",
            "using GameFramework;\nusing GameFramework.Exercises;\nusing OpenTK.Graphics.OpenGL;\nnamespace VerdictSquares;\n" + StudentAssemblies.Squares);
        var (right, rightResult) = SideBySide("polygon-modes", new ExerciseDiscovery(ExerciseDiscovery.LoadAssembly(squares)).Find("polygon-modes"));
        Assert.That(rightResult!.Rubric, Is.Not.Empty.And.All.Matches<GameApplication.Grading.RubricItem>(i => i.Passed));
        Assert.That(Text(right), Does.Contain($"PASS rubric at frames 0: {rightResult.Rubric!.Count}/{rightResult.Rubric.Count} items"));
        foreach (var item in rightResult.Rubric) Assert.That(Text(right), Does.Contain($"- PASS {item.Name}:"), "each item on a line of its own");
        Assert.That(Text(right), Does.Not.Contain("FAIL"));

        var (wrong, wrongResult) = SideBySide("polygon-modes", Starter("polygon-modes"));
        Assert.That(wrongResult!.Passed, Is.False);
        Assert.That(Text(wrong), Does.Contain("FAIL rubric at frames 0: "));
        foreach (var item in wrongResult.Rubric!) Assert.That(Text(wrong), Does.Contain($"- {(item.Passed ? "PASS" : "FAIL")} {item.Name}:"));
        Assert.That(Text(wrong), Does.Contain("(shown only: the rubric judges)"), "the diff is only shown");
    }

    [Test]
    public void ARunningSceneIsJudgedEveryFewFramesAndAPausedOneAtEveryStep()
    {
        var same = new GameFramework.Imaging.RgbaImage(8, 6);
        var other = new GameFramework.Imaging.RgbaImage(8, 6);
        Array.Fill(other.Pixels, (byte)255);
        var verdict = new LiveVerdict(SceneCatalog.Find("scale-quarter"), "x");
        verdict.Judge(0, same, same, running: true);
        Assert.That(verdict.Lines.Single().Text, Does.StartWith("PASS  frame 0: 100.000%"));
        verdict.Judge(1, other, same, running: true);
        Assert.That(verdict.Lines.Single().Text, Does.StartWith("PASS  frame 0:"), "running: not judged again one frame later");
        verdict.Judge(LiveVerdict.RunningEvery, other, same, running: true);
        Assert.That(verdict.Lines.Single().Text, Does.StartWith($"FAIL  frame {LiveVerdict.RunningEvery}: 0.000%"));
        verdict.Judge(LiveVerdict.RunningEvery + 1, same, same);
        Assert.That(verdict.Lines.Single().Text, Does.StartWith($"PASS  frame {LiveVerdict.RunningEvery + 1}:"), "paused: every step");
    }

    [Test]
    public void ARubricReadingTwoFramesWaitsForBoth()
    {
        // culling is judged on frames 0 and 30: at frame 0 alone there is no verdict yet, only what is missing.
        var (shown, result) = SideBySide("culling", Starter("culling"));
        Assert.That(result, Is.Null);
        Assert.That(Text(shown), Does.Contain("rubric judged at frames 0, 30: frame 30 not shown yet"));
    }
}

/// <summary>A right answer to scale-quarter written from its prompt ("scale the grid by 0.25"), not from the reference.</summary>
public sealed class RightScaleQuarter : MatrixScene
{
    Grid grid = null!;

    public override void Initialize() => grid = new Grid();

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        GL.Scale(0.25f, 0.25f, 0.25f);
        grid.Render();
    }
}
