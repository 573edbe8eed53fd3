using System.Globalization;
using System.Reflection;
using GameApplication.Reports;
using GameFramework.Imaging;
using GameHosting.Imaging;

namespace Tests.Support;

/// <summary>
/// Compares a render with its golden. On a mismatch it writes actual, expected and diff PNGs under the
/// test results, attaches them to the test, and adds them to an HTML page of all failures of the run.
/// </summary>
public static class GoldenComparer
{
    public const string BlessCommand = "dotnet run --project GameApplication -- render {0} --out Tests/Goldens";

    /// <summary>Tests/Goldens in the source tree this test assembly was built from.</summary>
    public static string GoldenRoot { get; } = typeof(GoldenComparer).Assembly
        .GetCustomAttributes<AssemblyMetadataAttribute>()
        .Single(a => a.Key == "GoldenRoot").Value!;

    public static string FailureRoot =>
        Path.Combine(TestContext.CurrentContext.WorkDirectory, "golden-failures");

    static readonly Dictionary<string, List<(string Name, string Message, string Actual, string Expected, string Diff)>> Reports = [];

    /// <summary>Asserts that <paramref name="actual"/> matches the golden at <paramref name="goldenPath"/>.</summary>
    public static void AssertMatches(string sceneId, int frame, RgbaImage actual, string goldenPath,
        int channelTolerance = ImageDiff.DefaultChannelTolerance, double maxFraction = ImageDiff.DefaultMaxFraction,
        string? failureRoot = null)
    {
        failureRoot ??= FailureRoot;
        string name = $"{sceneId}-frame-{frame}";
        if (!File.Exists(goldenPath))
        {
            string written = Write(failureRoot, name, "actual", actual);
            TestContext.AddTestAttachment(written, "actual render");
            Assert.Fail($"no golden {goldenPath} for {sceneId} frame {frame}. Look at {written}; if it shows what the section teaches, bless it with: {string.Format(CultureInfo.InvariantCulture, BlessCommand, sceneId)}");
        }
        var expected = Png.Read(goldenPath);
        var result = ImageDiff.Compare(expected, actual, channelTolerance);
        if (ImageDiff.Passes(result, maxFraction)) return;

        string actualPath = Write(failureRoot, name, "actual", actual);
        string expectedPath = Write(failureRoot, name, "expected", expected);
        string diffPath = result.DiffImage != null ? Write(failureRoot, name, "diff", result.DiffImage) : expectedPath;
        foreach (var (path, what) in new[] { (actualPath, "actual"), (expectedPath, "expected"), (diffPath, "diff") })
            TestContext.AddTestAttachment(path, what);
        string message = string.Create(CultureInfo.InvariantCulture, $"{sceneId} frame {frame} differs from its golden: {result.Describe()} (allowed: channel delta {channelTolerance}, fraction {maxFraction:P3})");
        string page = AddToReport(failureRoot, name, message, actualPath, expectedPath, diffPath);
        Assert.Fail($"{message}. Side by side: {page}. If the change is intended, look at the new render and re-bless: {string.Format(CultureInfo.InvariantCulture, BlessCommand, sceneId)}");
    }

    static string Write(string root, string name, string kind, RgbaImage image)
    {
        string path = Path.Combine(root, $"{name}.{kind}.png");
        PngWriter.Write(path, image);
        return path;
    }

    static string AddToReport(string root, string name, string message, string actual, string expected, string diff)
    {
        lock (Reports)
        {
            if (!Reports.TryGetValue(root, out var failures)) Reports[root] = failures = [];
            failures.Add((name, message, actual, expected, diff));
            var html = new HtmlPage("Golden failures").Heading(1, $"{failures.Count} golden failure(s)");
            foreach (var f in failures)
                html.Heading(2, f.Name).Paragraph(f.Message)
                    .Raw(HtmlPage.Figure(Path.GetFileName(f.Actual), "actual", "actual"))
                    .Raw(HtmlPage.Figure(Path.GetFileName(f.Expected), "expected", "expected"))
                    .Raw(HtmlPage.Figure(Path.GetFileName(f.Diff), "diff (magenta = differs)", "diff"));
            string page = html.Write(Path.Combine(root, "index.html"));
            return page;
        }
    }
}
