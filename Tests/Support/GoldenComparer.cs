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
    public const string BlessCommand = "dotnet run --project GameApplication -- render {0} --out Tests/Goldens --compression small";

    /// <summary>Tests/Goldens in the source tree this test assembly was built from.</summary>
    public static string GoldenRoot { get; } = typeof(GoldenComparer).Assembly
        .GetCustomAttributes<AssemblyMetadataAttribute>()
        .Single(a => a.Key == "GoldenRoot").Value!;

    public static string FailureRoot =>
        Path.Combine(TestContext.CurrentContext.WorkDirectory, "golden-failures");

    static readonly Dictionary<string, List<(string Name, string Message, string Actual, string Expected, string Diff)>> Reports = [];

    /// <summary>Asserts that <paramref name="actual"/> matches the golden at <paramref name="goldenPath"/>.</summary>
    /// <returns>The golden.</returns>
    public static RgbaImage AssertMatches(string sceneId, int frame, RgbaImage actual, string goldenPath,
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
        int allowed = AllowedPixels(expected, actual, result, maxFraction);
        if (result.SizeMismatch == null && result.DifferingPixels <= allowed) return expected;

        string actualPath = Write(failureRoot, name, "actual", actual);
        string expectedPath = Write(failureRoot, name, "expected", expected);
        string diffPath = result.DiffImage != null ? Write(failureRoot, name, "diff", result.DiffImage) : expectedPath;
        foreach (var (path, what) in new[] { (actualPath, "actual"), (expectedPath, "expected"), (diffPath, "diff") })
            TestContext.AddTestAttachment(path, what);
        string message = string.Create(CultureInfo.InvariantCulture, $"{sceneId} frame {frame} differs from its golden: {result.Describe()} (allowed: channel delta {channelTolerance}, {allowed} pixels)");
        string page = AddToReport(failureRoot, name, message, actualPath, expectedPath, diffPath);
        Assert.Fail($"{message}. Side by side: {page}. If the change is intended, look at the new render and re-bless: {string.Format(CultureInfo.InvariantCulture, BlessCommand, sceneId)}");
        return expected;
    }

    /// <summary>
    /// Asserts that a frame of only the golden's background (what a scene draws when its lesson's code is gone) does not
    /// pass as the golden, unless the golden is that frame (the cleared window of clear-window and its twins).
    /// </summary>
    public static void AssertEmptyFrameFails(string sceneId, int frame, RgbaImage golden)
    {
        var empty = new RgbaImage(golden.Width, golden.Height);
        System.Runtime.InteropServices.MemoryMarshal.Cast<byte, uint>(empty.Pixels.AsSpan()).Fill(Visible.Background(golden));
        var diff = ImageDiff.Compare(golden, empty);
        if (diff.DifferingPixels == 0) return;
        Assert.That(diff.DifferingPixels, Is.GreaterThan(AllowedPixels(golden, empty, diff)),
            $"{sceneId} frame {frame}: a frame of only its background colour passes as this golden, which draws {diff.DifferingPixels} pixels");
    }

    /// <summary>The share of the drawn pixels (those not the background in either image) that may differ.</summary>
    public const double DrawnFraction = 0.004;

    /// <summary>
    /// How many pixels may differ: <paramref name="maxFraction"/> of the frame, but never more than
    /// <see cref="DrawnFraction"/> of the pixels that differ from the background (the golden's most common colour,
    /// the clear colour of a sparse frame) in either image. So a frame that lost what a sparse golden draws (the one
    /// pixel of `point`, a few lines) fails, however few pixels that is.
    /// </summary>
    public static int AllowedPixels(RgbaImage expected, RgbaImage actual, DiffResult result, double maxFraction = ImageDiff.DefaultMaxFraction)
    {
        int ofFrame = (int)(maxFraction * result.TotalPixels);
        if (result.SizeMismatch != null || result.DifferingPixels == 0) return ofFrame; // identical: nothing to count
        int drawn = Visible.Drawn(expected, actual, Visible.Background(expected));
        return Math.Min(ofFrame, (int)(DrawnFraction * drawn));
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
