using System.Globalization;
using GameApplication.Grading;
using GameFramework.Imaging;
using static Tests.Tools.ExerciseTestScenes;
using GameHosting.Imaging;

namespace Tests.Tools;

/// <summary>What the checker prints and writes reads the same on a German machine (decimal comma, "98,750 %").</summary>
[SetCulture("de-DE"), SetUICulture("de-DE")]
public class LocaleTests
{
    [Test]
    public void TheCultureReallyIsGerman() =>
        Assert.That((0.5).ToString("P1", CultureInfo.CurrentCulture), Is.EqualTo("50,0 %"), "the test would prove nothing under another culture");

    [Test]
    public void VerdictsReportAndCsvUseAPointAndNoSpaceBeforePercent()
    {
        var reference = ExerciseChecker.RenderOnOwnThread(Exercise.Create, [0, 5], null, IsolationLimits.DefaultTimeout);
        var wrong = ExerciseChecker.RenderOnOwnThread(() => new WrongLight(), [0, 5], null, IsolationLimits.DefaultTimeout);
        var result = ExerciseChecker.Judge(Exercise, "WrongLight", reference, wrong);
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, "tools-locale-report");
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        string html = File.ReadAllText(CheckReport.Write(folder, "locale", [result]));
        string csv = File.ReadAllText(Path.Combine(folder, "summary.csv"));
        Assert.Multiple(() =>
        {
            Assert.That(ExerciseResult.Percent(0.98765), Is.EqualTo("98.765%"));
            Assert.That(result.Describe(), Does.Match(@"^\d+\.\d{3}% matching, worst delta \d+ at \(\d+,\d+\) in frame \d+$"));
            Assert.That(result.Frames[0].Diff!.Describe(), Does.Match(@"pixels differ \(\d+\.\d{3}%\)"));
            Assert.That(html, Does.Contain($"at most {ImageDiff.DefaultMaxFraction * 100:0.0}%".Replace(',', '.')).And.Not.Contain(",0 %"));
            Assert.That(html, Does.Contain(ExerciseResult.Percent(result.MatchingFraction)));
            Assert.That(csv, Does.Match(@"WrongLight,FAIL,exact,0\.\d{6},\d+,"));
        });
    }
}
