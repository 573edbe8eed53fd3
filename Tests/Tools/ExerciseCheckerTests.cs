using GameApplication.Grading;
using GameFramework.Exercises;
using GameFramework.Imaging;
using Tests.Support;
using static Tests.Tools.ExerciseTestScenes;

namespace Tests.Tools;

public class ExerciseCheckerTests
{
    static readonly TimeSpan Timeout = ExerciseChecker.DefaultTimeout;

    [Test]
    public void TheReferencePassesAgainstItself()
    {
        var result = ExerciseChecker.Check(Exercise, new(Id, "reference", Exercise.Create, null), Timeout);
        Assert.Multiple(() =>
        {
            Assert.That(result.Passed, Is.True, result.Describe());
            Assert.That(result.MatchingFraction, Is.EqualTo(1.0));
            Assert.That(result.WorstDelta, Is.Zero);
            Assert.That(result.Frames.Select(f => f.Frame), Is.EqualTo(new[] { 0, 5 }), "every golden frame is compared");
        });
    }

    [Test]
    public void AStudentsAnswerFoundByItsAttributePasses()
    {
        var student = new ExerciseDiscovery(typeof(ExerciseTestScenes).Assembly).Find(Id);
        Assert.That(student.Problem, Is.Null);
        var result = ExerciseChecker.Check(Exercise, student, Timeout);
        Assert.That(result.Passed, Is.True, result.Describe());
        Assert.That(result.StudentName, Does.EndWith(nameof(StudentAnswer)));
    }

    [Test]
    public void AnUntouchedStarterFails()
    {
        var result = ExerciseChecker.Check(Exercise, Student<UntouchedStarter>(), Timeout);
        Assert.Multiple(() =>
        {
            Assert.That(result.Passed, Is.False);
            Assert.That(result.Failure, Is.Null, "it renders; it is just not the answer");
            Assert.That(result.MatchingFraction, Is.LessThan(0.5), "the whole lit quad is missing");
            Assert.That(result.Describe(), Does.Contain("matching").And.Contain("worst delta"));
        });
    }

    [Test]
    public void TheLightInTheWrongPlaceFailsWithADiffWhereTheLightShouldBe()
    {
        var result = ExerciseChecker.Check(Exercise, Student<WrongLight>(), Timeout);
        Assert.That(result.Passed, Is.False, result.Describe());
        var frame = result.Frames[0];
        var diff = frame.Diff!.DiffImage!;
        // The reference's bright spot is under the light at x = -0.5 (a quarter across); the wrong one's at
        // x = +0.5. Both places differ; the centre, equally far from both lights, matches.
        var (left, y) = TestRender.NdcToPixel(LightX, 0, ExerciseChecker.Width, ExerciseChecker.Height);
        var (right, _) = TestRender.NdcToPixel(-LightX, 0, ExerciseChecker.Width, ExerciseChecker.Height);
        var (centre, _) = TestRender.NdcToPixel(0, 0, ExerciseChecker.Width, ExerciseChecker.Height);
        Pixels.AssertColor(diff, left, y, (255, 0, 255), 0, "diff under the reference's light");
        Pixels.AssertColor(diff, right, y, (255, 0, 255), 0, "diff under the wrong light");
        Assert.That(diff[centre, y], Is.Not.EqualTo(((byte)255, (byte)0, (byte)255, (byte)255)), "the centre is lit the same by both");
        var (r, _, _, _) = frame.Reference![left, y];
        var (r2, _, _, _) = frame.Student![left, y];
        Assert.That(r, Is.GreaterThan(r2 + 50), "the reference is brighter under its light than the wrong attempt");
    }

    [Test]
    public void AThrowingSceneIsReportedWithItsReason()
    {
        var result = ExerciseChecker.Check(Exercise, Student<Throwing>(), Timeout);
        Assert.Multiple(() =>
        {
            Assert.That(result.Passed, Is.False);
            Assert.That(result.Failure, Does.Contain("InvalidOperationException").And.Contain("student bug in Update"));
            Assert.That(result.Frames.All(f => f.Reference != null && f.Student == null), Is.True, "the report still shows the reference");
        });
    }

    [Test]
    public void AGLErrorIsAFailure()
    {
        var result = ExerciseChecker.Check(Exercise, Student<LeavesGLError>(), Timeout);
        Assert.That(result.Passed, Is.False);
        Assert.That(result.Failure, Does.Contain("OpenGL error").And.Contain("InvalidEnum"));
    }

    [Test]
    public void AConstructorThatThrowsIsReportedByItsOwnException()
    {
        var result = ExerciseChecker.Check(Exercise, new(Id, "ctor", () => throw new ArgumentException("bad start"), null), Timeout);
        Assert.That(result.Failure, Does.Contain("ArgumentException").And.Contain("bad start"));
    }

    [Test]
    public void AHangingSceneTimesOutAndTheCheckerGoesOn()
    {
        Hanging.Release.Reset();
        try
        {
            var hung = ExerciseChecker.Check(Exercise, Student<Hanging>(), TimeSpan.FromSeconds(1));
            var thrown = ExerciseChecker.Check(Exercise, Student<Throwing>(), Timeout);
            var next = ExerciseChecker.Check(Exercise, new(Id, "reference", Exercise.Create, null), Timeout);
            Assert.Multiple(() =>
            {
                Assert.That(hung.Passed, Is.False);
                Assert.That(hung.Failure, Does.Contain("timed out").And.Contain("1 s"));
                Assert.That(thrown.Failure, Does.Contain("student bug"));
                Assert.That(next.Passed, Is.True, "the checker still renders after a hung and a throwing scene: " + next.Describe());
            });
        }
        finally
        {
            Hanging.Release.Set(); // lets the abandoned thread finish
        }
    }

    [Test]
    public void AMissingImplementationIsAFailureWithTheReason()
    {
        var student = new ExerciseDiscovery(typeof(ExerciseTestScenes).Assembly).Find("tools-test-nobody-did-this");
        var result = ExerciseChecker.Check(Exercise, student, Timeout);
        Assert.That(result.Passed, Is.False);
        Assert.That(result.Failure, Does.Contain("no class in Tests is marked [Exercise(\"tools-test-nobody-did-this\")]"));
    }

    [Test]
    public void TheReportShowsStudentReferenceDiffAndTheSummary()
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, "tools-check-report");
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        var results = new[]
        {
            ExerciseChecker.Check(Exercise, new(Id, "reference", Exercise.Create, null), Timeout),
            ExerciseChecker.Check(Exercise, Student<WrongLight>(), Timeout),
            ExerciseChecker.Check(Exercise, Student<Throwing>(), Timeout),
        };
        string page = CheckReport.Write(folder, "test report", results);
        string html = File.ReadAllText(page);
        Assert.Multiple(() =>
        {
            Assert.That(html, Does.Contain("1 of 3 exercise(s) pass"));
            Assert.That(html, Does.Contain("9.9.1 Test lighting"), "the prompt names the book section");
            Assert.That(html, Does.Contain("white point light at (-0.5, 0, 0.5)"), "the prompt is the scene's Teaches");
            Assert.That(html, Does.Contain("student bug in Update"));
            foreach (var kind in new[] { "student", "reference", "diff" })
            {
                Assert.That(html, Does.Contain($"src=\"{Id}/frame-5.{kind}.png\""));
                Assert.That(File.Exists(Path.Combine(folder, Id, $"frame-5.{kind}.png")), Is.True, kind);
            }
        });
        var csv = File.ReadAllLines(Path.Combine(folder, "summary.csv"));
        Assert.That(csv, Is.EqualTo(new[]
        {
            "exercise,section,student,result,matching,worst_delta,reason",
            $"{Id},9.9.1,reference,PASS,1.000000,0,",
            $"{Id},9.9.1,WrongLight,FAIL,{results[1].MatchingFraction.ToString("0.000000", System.Globalization.CultureInfo.InvariantCulture)},{results[1].WorstDelta},",
            $"{Id},9.9.1,Throwing,FAIL,,,threw InvalidOperationException: student bug in Update (in Throwing.Update)",
        }));
        var diff = Png.Read(Path.Combine(folder, Id, "frame-0.diff.png"));
        var (x, y) = TestRender.NdcToPixel(LightX, 0, ExerciseChecker.Width, ExerciseChecker.Height);
        Pixels.AssertColor(diff, x, y, (255, 0, 255), 0, "the last written diff is the wrong light's");
    }
}
