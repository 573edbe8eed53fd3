using System.Text.RegularExpressions;
using GameApplication;
using GameApplication.Overlay;
using GameFramework;
using GameHosting;
using OpenTK.Input;

namespace Tests.Window;

/// <summary>The window's host logic without a window: the fixed-step loop, help text, browser, keys, source files.</summary>
public class WindowHostTests
{
    sealed class Counter : Game
    {
        public readonly List<float> Steps = [];
        public readonly List<bool> SawA = [];
        public override void Update(float dTime) { Steps.Add(dTime); SawA.Add(Input.KeyDown(Key.A)); }
    }

    static (FixedStepLoop Loop, Counter Game) NewLoop()
    {
        var game = new Counter();
        var driver = new SceneDriver(game);
        game.Input = driver.Input; // what Start does, without the GL it also needs
        return (new FixedStepLoop(driver), game);
    }

    static InputFrame None() => new();

    [Test]
    public void RealTimeBecomesWholeFixedSteps()
    {
        var (loop, game) = NewLoop();
        for (int i = 0; i < 60; i++) loop.Advance(1 / 60.0, None);
        Assert.That(game.Steps, Has.Count.EqualTo(60).And.All.EqualTo(1f / 60f));
        loop.Advance(0.5 / 60, None);
        Assert.That(loop.Frame, Is.EqualTo(60), "half a step is not a step");
        loop.Advance(0.5 / 60, None);
        Assert.That(loop.Frame, Is.EqualTo(61));
    }

    [Test]
    public void PausedRunsNothingAndAStepIsExactlyOne()
    {
        var (loop, game) = NewLoop();
        loop.Paused = true;
        Assert.That(loop.Advance(10, None), Is.Zero);
        loop.RequestStep();
        Assert.That(loop.Advance(10, None), Is.EqualTo(1));
        Assert.That(loop.Advance(10, None), Is.Zero);
        loop.Paused = false;
        Assert.That(loop.Advance(1 / 60.0, None), Is.EqualTo(1), "time spent paused is not owed afterwards");
        Assert.That(game.Steps, Is.All.EqualTo(1f / 60f));
    }

    [Test]
    public void SlowMotionIsAQuarterAsManyFullSteps()
    {
        var (loop, game) = NewLoop();
        loop.SlowMotion = true;
        for (int i = 0; i < 60; i++) loop.Advance(1 / 60.0, None);
        Assert.That(game.Steps, Has.Count.EqualTo(15).And.All.EqualTo(1f / 60f));
    }

    [Test]
    public void AStallCatchesUpABoundedNumberOfSteps()
    {
        var (loop, _) = NewLoop();
        Assert.That(loop.Advance(3.0, None), Is.EqualTo(FixedStepLoop.MaxCatchUpSteps));
        Assert.That(loop.Advance(0.001, None), Is.Zero, "the rest of the stall is dropped");
    }

    [Test]
    public void EachStepAsksForItsOwnInput()
    {
        var (loop, game) = NewLoop();
        int asked = 0;
        InputFrame Next() { var f = new InputFrame(); if (asked++ == 0) f.Keys.Add(Key.A); return f; }
        loop.Advance(3 / 60.0, Next);
        Assert.That(game.SawA, Is.EqualTo(new[] { true, false, false }), "a tap reaches one step only");
    }

    [Test]
    public void HostKeysAreNoCatalogueScenesKeys()
    {
        // Every key a scene or the framework's camera reads, from the sources the catalogue is built from.
        string root = RepositoryRoot();
        var files = Directory.EnumerateFiles(Path.Combine(root, "GameApplication", "Chapters"), "*.cs", SearchOption.AllDirectories)
            .Concat(Directory.EnumerateFiles(Path.Combine(root, "Exercises"), "*.cs"))
            .Append(Path.Combine(root, "GameFramework", "Camera.cs"));
        var sceneKeys = new SortedSet<string>();
        foreach (var file in files)
        {
            if (Path.GetFileName(file) == "ObjViewer.cs") continue; // `view FILE`, outside the catalogue: Right is paused-only
            foreach (Match m in Regex.Matches(File.ReadAllText(file), @"\bKey\.(\w+)")) sceneKeys.Add(m.Groups[1].Value);
        }
        Assert.That(sceneKeys, Does.Contain("Space").And.Contain("A"), "the scan finds the scenes' keys");
        var hostKeys = GameApplication.WindowExtras.HostControls.HostOnlyKeys.Select(k => k.ToString()).Append("Right");
        Assert.That(sceneKeys.Intersect(hostKeys), Is.Empty, "keys both a scene and the window would act on");
        Assert.That(SceneCatalog.All.Select(s => s.Keys).Where(k => Regex.IsMatch(k, @"\b(F\d+|Tab|PageUp|PageDown|Pause|Right)\b|(^|[\s,;:/])\.($|[\s,;:/])")), Is.Empty,
            "a scene's documented keys name a window key");
    }

    [Test]
    public void EverySceneMapsToItsSourceFileAndDocsPage()
    {
        string root = RepositoryRoot();
        var problems = new List<string>();
        foreach (var scene in SceneCatalog.All)
        {
            var source = SceneSource.SourceFile(scene.Create().GetType());
            if (source == null || !File.Exists(Path.Combine(root, source))) problems.Add($"{scene.Id}: no source file {source}");
            else if (!File.ReadAllText(Path.Combine(root, source)).Contains($"class {scene.Create().GetType().Name}"))
                problems.Add($"{scene.Id}: {source} does not declare {scene.Create().GetType().Name}");
            // The page exists; that it pictures every scene is the docs check's job (`docs`, RepositoryDocsTests).
            if (!File.Exists(Path.Combine(root, SceneSource.DocsPage(scene)))) problems.Add($"{scene.Id}: no {SceneSource.DocsPage(scene)}");
        }
        Assert.That(problems, Is.Empty);
        Assert.That(SceneSource.SourceFile(SceneCatalog.Find("primitives-sample").Create().GetType()),
            Is.EqualTo("GameApplication/Chapters/C04_StatesAndPrimitives/Sample.cs"));
        // A file of several scene classes, not named after any of them.
        Assert.That(SceneSource.SourceFile(SceneCatalog.Find("using-colors").Create().GetType()),
            Is.EqualTo("GameApplication/Chapters/C06_ColorsAndLights/Colors.cs"));
    }

    [Test]
    public void HelpShowsSectionSceneTeachesKeysAndStatus()
    {
        var scene = SceneCatalog.Find("culling");
        var lines = HelpScreen.Lines(scene, "15/140", new HostStatus(42, 59.6, Paused: true, SlowMotion: false), GameApplication.WindowExtras.HostControls.KeyTable, 60)
            .Select(l => l.Text).ToList();
        string all = string.Join("\n", lines);
        Assert.Multiple(() =>
        {
            Assert.That(lines[0], Is.EqualTo("1.4.7 Polygons"));
            Assert.That(all, Does.Contain("Culling and winding: try it (exercise)").And.Contain("[culling, 15/140]"));
            Assert.That(string.Join(" ", lines), Does.Contain("enable culling and draw a counter-clockwise triangle"));
            Assert.That(all, Does.Contain("Scene keys: Space: toggle FrontFace"));
            Assert.That(all, Does.Contain("F3 or Pause").And.Contain("F2 or Tab"));
            Assert.That(lines[^1], Does.StartWith("frame 42  60 fps  PAUSED"));
            Assert.That(lines, Has.All.Property("Length").LessThanOrEqualTo(60));
        });
    }

    [Test]
    public void BrowserFiltersByIdTitleAndSectionAndOpensTheHighlighted()
    {
        var all = SceneCatalog.All;
        var browser = new SceneBrowser(all);
        browser.Open(SceneCatalog.IndexOf(SceneCatalog.Find("culling")));
        Assert.That(browser.Highlighted, Is.EqualTo(SceneCatalog.IndexOf(SceneCatalog.Find("culling"))));
        foreach (char c in "snow") browser.Type(c);
        Assert.That(browser.Matches.Select(i => all[i].Id), Is.EqualTo(new[] { "snow" }));
        Assert.That(browser.Highlighted, Is.EqualTo(SceneCatalog.IndexOf(SceneCatalog.Find("snow"))));
        for (int i = 0; i < 4; i++) browser.Backspace();
        foreach (char c in "MR.ROBOTO") browser.Type(c); // titles, any case
        Assert.That(browser.Matches.Select(i => all[i].Title), Has.All.Contains("Mr.Roboto"));
        Assert.That(browser.Matches, Has.Count.GreaterThan(3));
        browser.Open(0);
        foreach (char c in "1.9") browser.Type(c);
        Assert.That(browser.Matches.Select(i => all[i].Section), Has.All.StartsWith("1.9"));
        browser.Open(0);
        foreach (char c in "fog") browser.Type(c);
        browser.Move(+1);
        Assert.That(all[browser.Highlighted!.Value].Id, Is.EqualTo("fog-exp"));
        browser.Move(+100);
        Assert.That(all[browser.Highlighted!.Value].Id, Is.EqualTo("fog-exp2"));
        var text = browser.Lines(30, 66, GameApplication.Cli.GalleryCommand.ChapterTitles).Select(l => l.Text).ToList();
        Assert.That(text, Does.Contain("1.7 Blending and Fog").And.Contain("  1.7.2 Fog"));
        Assert.That(text.Single(l => l.StartsWith('>')), Does.Contain("fog-exp2"));
        foreach (char c in "zzz") browser.Type(c);
        Assert.That(browser.Highlighted, Is.Null);
    }

    [Test]
    public void BrowserScrollsToKeepTheHighlightedSceneInView()
    {
        var browser = new SceneBrowser(SceneCatalog.All);
        browser.Open(SceneCatalog.All.Count - 1);
        var lines = browser.Lines(20, 80, GameApplication.Cli.GalleryCommand.ChapterTitles);
        Assert.That(lines, Has.Count.LessThanOrEqualTo(20));
        Assert.That(lines.Count(l => l.Text.StartsWith('>')), Is.EqualTo(1));
    }

    static string RepositoryRoot() => Tests.Support.Repository.Root();
}
