using System.Globalization;
using System.Text.RegularExpressions;
using GameApplication;
using GameApplication.Cli;
using Microsoft.Playwright;
using Tests.Support;

namespace Tests.Tools;

/// <summary>
/// The HTML pages the tools write, opened in a real browser (Playwright for .NET driving the system's Chromium, as
/// Debian's chromium package installs it; .ci/run installs it): every image has loaded, every link resolves, the
/// summary's counts match the rows, and a screenshot of each page is attached to the test.
/// </summary>
[Order(2)] // the longest fixtures of the namespace start first, so the others fill the second thread beside them
public class BrowserPageTests
{
    static readonly string[] Candidates = ["/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/lib/chromium/chromium"];

    static string Chromium() =>
        Candidates.FirstOrDefault(File.Exists)
        ?? throw new IgnoreException("no Chromium installed (`apt-get install chromium`, as .ci/run does): the HTML pages are not opened in a browser");

    // One Playwright driver and one Chromium for the fixture: starting them is most of what a page costs.
    IPlaywright? playwright;
    IBrowser? browser;

    [OneTimeSetUp]
    public async Task StartTheBrowser()
    {
        string chromium = Chromium();
        playwright = await Playwright.CreateAsync();
        browser = await playwright.Chromium.LaunchAsync(new() { ExecutablePath = chromium, Headless = true, Args = ["--no-sandbox"] });
    }

    [OneTimeTearDown]
    public async Task StopTheBrowser()
    {
        if (browser != null) await browser.DisposeAsync();
        playwright?.Dispose();
    }

    async Task<T> WithPage<T>(string file, string name, Func<IPage, Task<T>> check, bool hasImages = true)
    {
        var browser = this.browser!;
        await using var context = await browser.NewContextAsync(new() { ViewportSize = new() { Width = 1280, Height = 900 } });
        var page = await context.NewPageAsync();
        await page.GotoAsync(new Uri(file).AbsoluteUri, new() { WaitUntil = WaitUntilState.Load });
        string shot = Path.Combine(TestContext.CurrentContext.WorkDirectory, $"browser-{name}.png");
        await page.ScreenshotAsync(new() { Path = shot, FullPage = true });
        TestContext.AddTestAttachment(shot, $"{name} in Chromium");

        int images = await page.EvaluateAsync<int>("() => document.images.length");
        var broken = await page.EvaluateAsync<string[]>("() => [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'))");
        if (hasImages) Assert.That(images, Is.GreaterThan(0), $"{name} has pictures");
        Assert.That(broken, Is.Empty, $"{name}: images that did not load");
        await AssertLinksResolve(context, page, name);
        return await check(page);
    }

    /// <summary>Every link to a file points at one that exists, and every #fragment at an element of that page.</summary>
    static async Task AssertLinksResolve(IBrowserContext context, IPage page, string name)
    {
        var links = await page.EvaluateAsync<string[]>("() => [...document.querySelectorAll('a[href]')].map(a => a.href)");
        var problems = new List<string>();
        var checkedPages = new Dictionary<string, IPage>();
        foreach (var link in links.Distinct())
        {
            var uri = new Uri(link);
            if (uri.Scheme != "file") continue; // the pages link only their own files; nothing on the network is fetched here
            string path = Uri.UnescapeDataString(uri.AbsolutePath);
            if (!File.Exists(path)) { problems.Add($"{link}: no such file"); continue; }
            if (uri.Fragment.Length <= 1 || !path.EndsWith(".html", StringComparison.Ordinal)) continue;
            if (!checkedPages.TryGetValue(path, out var target))
            {
                target = await context.NewPageAsync();
                await target.GotoAsync(new Uri(path).AbsoluteUri);
                checkedPages[path] = target;
            }
            string id = Uri.UnescapeDataString(uri.Fragment[1..]);
            if (!await target.EvaluateAsync<bool>("id => document.getElementById(id) !== null", id)) problems.Add($"{link}: no element #{id}");
        }
        Assert.That(links, Is.Not.Empty, $"{name} has links");
        Assert.That(problems, Is.Empty, $"{name}: links that do not resolve");
    }

    static string Folder(string name)
    {
        string folder = Path.Combine(TestContext.CurrentContext.WorkDirectory, name);
        if (Directory.Exists(folder)) Directory.Delete(folder, recursive: true);
        return folder;
    }

    [Test]
    public async Task TheGalleryInABrowser()
    {
        string outDir = Folder("browser-gallery");
        // A few scenes of three chapters, with a docs folder of their pages, so the cards' links have somewhere to go.
        var scenes = new[] { "primitives-sample", "culling", "mr-roboto", "snow" }.Select(SceneCatalog.Find).ToList();
        Assert.That(GalleryCommand.Run(outDir, Path.Combine(Repository.Root(), "docs", "chapters"), scenes, TextWriter.Null, TextWriter.Null), Is.Zero);
        int cards = await WithPage(Path.Combine(outDir, "index.html"), "gallery", async page =>
        {
            string summary = await page.InnerTextAsync("body > p");
            int claimed = int.Parse(Regex.Match(summary, @"^(\d+) scenes").Groups[1].Value, CultureInfo.InvariantCulture);
            int shown = await page.Locator("div.card").CountAsync();
            Assert.That(shown, Is.EqualTo(claimed), "the summary's count of scenes = the cards");
            return shown;
        });
        Assert.That(cards, Is.EqualTo(scenes.Count));
    }

    [Test]
    public async Task TheRosterAndACheckReportInABrowser()
    {
        // The class of ClassRosterTests (alice passes both exercises, bob fails one, carol breaks both, dave handed in nothing).
        var (result, outDir) = ClassRosterTests.Roster;
        Assert.That(result.ExitCode, Is.EqualTo(1), result.Stdout + result.Stderr);

        await WithPage(Path.Combine(outDir, "index.html"), "roster", async page =>
        {
            int rows = await page.Locator("tr.student-row").CountAsync();
            int complete = int.Parse(await page.InnerTextAsync("#complete"), CultureInfo.InvariantCulture);
            int allPass = await page.EvaluateAsync<int>("() => [...document.querySelectorAll('tr.student-row')].filter(r => r.querySelectorAll('td:not(.student):not(.passed):not(.pass)').length === 0).length");
            Assert.That(rows, Is.EqualTo(4), "one row per student, the one who handed in nothing too");
            Assert.That(complete, Is.EqualTo(allPass), "the summary's 'passed every exercise' = rows whose every cell is a pass");
            var passed = await page.EvaluateAsync<string[]>("() => [...document.querySelectorAll('td.passed')].map(t => t.textContent)");
            var passCells = await page.EvaluateAsync<int[]>("() => [...document.querySelectorAll('tr.student-row')].map(r => r.querySelectorAll('td.pass').length)");
            Assert.That(passed, Is.EqualTo(passCells.Select(n => $"{n}/2").ToArray()), "each row's passed count = its PASS cells");
            return 0;
        }, hasImages: false); // the roster is a table of verdicts; its links lead to the reports' pictures
        // A student's check report, reached from the roster's link.
        await WithPage(Path.Combine(outDir, "alice", "index.html"), "check-report", async page =>
        {
            string summary = await page.InnerTextAsync("h1 + p");
            var m = Regex.Match(summary, @"^(\d+) of (\d+) exercise");
            int rows = await page.Locator("table.summary tr:has(td)").CountAsync();
            int passRows = await page.Locator("table.summary td.pass").CountAsync();
            Assert.That(int.Parse(m.Groups[2].Value, CultureInfo.InvariantCulture), Is.EqualTo(rows), "the summary's count of exercises = the table's rows");
            Assert.That(int.Parse(m.Groups[1].Value, CultureInfo.InvariantCulture), Is.EqualTo(passRows), "the summary's passes = the PASS rows");
            Assert.That(await page.TitleAsync(), Is.EqualTo("alice"), "the report is titled with the student's name");
            // Frames at 1:1; a click zooms, a second click zooms back; the slider uncovers the reference.
            var frame = page.Locator("figure.compare img.over").First;
            Assert.That(await frame.EvaluateAsync<double>("i => i.width"), Is.EqualTo(800), "a frame is shown at its own size");
            await frame.ClickAsync();
            Assert.That(await frame.EvaluateAsync<double>("i => i.width"), Is.EqualTo(1600), "a click zooms the frame");
            await frame.ClickAsync();
            Assert.That(await frame.EvaluateAsync<double>("i => i.width"), Is.EqualTo(800), "a second click zooms back");
            await page.Locator("figure.compare input[type=range]").First.FillAsync("25");
            Assert.That(await frame.EvaluateAsync<string>("i => getComputedStyle(i).clipPath"), Does.Contain("75%"), "the slider uncovers the reference's right three quarters");
            return 0;
        });
    }

    /// <summary>
    /// A class's roster of all 31 exercises (merged from result files: nothing is rendered) fits a 1280-px screen: no
    /// sideways scrolling, every outcome told apart, the names kept at the left when a narrower window scrolls.
    /// </summary>
    [Test]
    public async Task TheRosterOfAllExercisesFits1280Pixels()
    {
        string artifacts = Folder("browser-roster-31"), outDir = Path.Combine(artifacts, "roster");
        var outcomes = Enum.GetValues<GameApplication.Grading.Outcome>();
        string[] students = ["alice", "bob", "Carolina Fernández-Whitaker", "dave"];
        for (int s = 0; s < students.Length; s++)
        {
            var exercises = CheckCommand.Exercises.Select((e, i) => new GameApplication.Grading.ExerciseSummary(e.Id, e.Section, e.SectionTitle, e.Title, e.Teaches, e.Keys,
                "Student.X", outcomes[(i + s) % outcomes.Length], "exact", "detail", null, null, null, [])).ToList();
            string dir = Path.Combine(artifacts, students[s]);
            Directory.CreateDirectory(dir);
            GameApplication.Grading.StudentResult.Of(students[s], "X.dll", null, exercises).Write(dir);
            File.WriteAllText(Path.Combine(dir, "index.html"), "<!doctype html>" + string.Concat(exercises.Select(e => $"<p id=\"{e.Id}\">")));
        }
        Assert.That(Cli.RunInProcess("check", "--merge", artifacts, "--out", outDir).ExitCode, Is.Zero);
        await WithPage(Path.Combine(outDir, "index.html"), "roster-31", async page =>
        {
            int width = await page.EvaluateAsync<int>("() => document.documentElement.scrollWidth");
            Assert.That(width, Is.LessThanOrEqualTo(1280), "the roster of 31 exercises does not scroll sideways at 1280 px");
            var kinds = await page.EvaluateAsync<string[]>("() => [...new Set([...document.querySelectorAll('tr.student-row td[data-outcome]')].map(t => t.dataset.outcome))]");
            Assert.That(kinds, Is.EquivalentTo(outcomes.Select(GameApplication.Grading.Outcomes.Label)), "every outcome shows as itself");
            await page.SetViewportSizeAsync(700, 900);
            await page.EvaluateAsync("() => document.querySelector('.scroll').scrollLeft = 400");
            double left = await page.EvaluateAsync<double>("() => document.querySelector('tr.student-row td.student').getBoundingClientRect().left");
            Assert.That(left, Is.LessThan(40), "the student's name stays at the left when the table scrolls");
            return 0;
        }, hasImages: false);
    }
}
