using GameApplication.Grading;
using GameFramework.Exercises;
using GameFramework.Imaging;
using Tests.Support;
using static Tests.Tools.ExerciseTestScenes;

namespace Tests.Tools;

public class ExerciseCheckerTests
{
    [Test]
    public void AStudentsAnswerFoundByItsAttributePasses()
    {
        var student = new ExerciseDiscovery(typeof(ExerciseTestScenes).Assembly).Find(Id);
        Assert.That(student.Problem, Is.Null);
        var result = ExerciseTestScenes.Check(student.Name, student.Create!);
        Assert.Multiple(() =>
        {
            Assert.That(result.Passed, Is.True, result.Describe());
            Assert.That(result.StudentName, Does.EndWith(nameof(StudentAnswer)));
            Assert.That(result.Frames.Select(f => f.Frame), Is.EqualTo(new[] { 0, 5 }), "every golden frame is compared");
        });
    }

    [Test]
    public void AnUntouchedStarterFails()
    {
        var result = Check<UntouchedStarter>();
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
        var result = Check<WrongLight>();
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
        var result = Check<Throwing>();
        Assert.Multiple(() =>
        {
            Assert.That(result.Passed, Is.False);
            Assert.That(result.Failure, Does.StartWith("threw InvalidOperationException: student bug in Update (in Throwing.Update, ExerciseTestScenes.cs:"));
            Assert.That(result.Frames.All(f => f.Reference != null && f.Student == null), Is.True, "the report still shows the reference");
        });
    }

    [Test]
    public void AGLErrorIsAFailure()
    {
        var result = Check<LeavesGLError>();
        Assert.That(result.Passed, Is.False);
        Assert.That(result.Failure, Does.Contain("OpenGL error").And.Contain("InvalidEnum"));
    }

    [Test]
    public void AConstructorThatThrowsIsReportedByItsOwnException()
    {
        var result = ExerciseTestScenes.Check("ctor", () => throw new ArgumentException("bad start"));
        Assert.That(result.Failure, Does.Contain("ArgumentException").And.Contain("bad start"));
    }

    [Test]
    public void OurOwnSceneThatHangsTimesOut()
    {
        // The references and the gallery render our scenes on a thread of their own with a time limit; a
        // student's scene never runs that way (IsolationChecks).
        Hanging.Release.Reset();
        try
        {
            var hung = ExerciseChecker.RenderOnOwnThread(() => new Hanging(), [0], null, TimeSpan.FromSeconds(1));
            Assert.That(hung.Failure, Does.Contain("timed out").And.Contain("1 s"));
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
        var result = ExerciseChecker.Judge(Exercise, student.Name, Render(Exercise.Create), new(null, student.Problem));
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
            Check<StudentAnswer>(),
            Check<WrongLight>(),
            Check<Throwing>(),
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
            "exercise,section,student,class,result,judged,matching,worst_delta,detail",
            $"{Id},9.9.1,test report,StudentAnswer,PASS,exact,{results[0].MatchingFraction.ToString("0.000000", System.Globalization.CultureInfo.InvariantCulture)},{results[0].WorstDelta},",
            $"{Id},9.9.1,test report,WrongLight,FAIL,exact,{results[1].MatchingFraction.ToString("0.000000", System.Globalization.CultureInfo.InvariantCulture)},{results[1].WorstDelta},{GameApplication.Reports.Csv.Field(results[1].Describe())}",
            $"{Id},9.9.1,test report,Throwing,CRASHED,exact,,,\"{results[2].Failure}\"",
        }));
        var diff = Png.Read(Path.Combine(folder, Id, "frame-0.diff.png"));
        var (x, y) = TestRender.NdcToPixel(LightX, 0, ExerciseChecker.Width, ExerciseChecker.Height);
        Pixels.AssertColor(diff, x, y, (255, 0, 255), 0, "the last written diff is the wrong light's");
    }
}
