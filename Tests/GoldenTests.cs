using GameApplication;
using Tests.Support;

namespace Tests;

/// <summary>Every scene of the catalogue, at each of its golden frames, against Tests/Goldens/&lt;id&gt;/frame-&lt;N&gt;.png.</summary>
public class GoldenTests
{
    public static IEnumerable<TestCaseData> Cases() =>
        SceneCatalog.All.SelectMany(scene => scene.GoldenFrames.Select(frame =>
            new TestCaseData(scene.Id, frame).SetName($"Golden({scene.Id}, frame {frame})")));

    // One run per scene renders all its golden frames, as `render` does when blessing them.
    static readonly Dictionary<string, Lazy<IReadOnlyList<(int Frame, GameFramework.Imaging.RgbaImage Image)>>> Runs = [];

    static GameFramework.Imaging.RgbaImage Render(string sceneId, int frame)
    {
        var scene = SceneCatalog.Find(sceneId);
        if (!Runs.TryGetValue(sceneId, out var run))
            Runs[sceneId] = run = new(() => GameHosting.OffscreenHost.Render(scene.Create, scene.GoldenFrames,
                TestRender.GoldenWidth, TestRender.GoldenHeight, scene.Script, scene.EveryFrame));
        return run.Value.Single(r => r.Frame == frame).Image; // a GL error in any frame fails every frame of the scene
    }

    [TestCaseSource(nameof(Cases))]
    public void MatchesGolden(string sceneId, int frame)
    {
        var actual = Render(sceneId, frame);
        var golden = GoldenComparer.AssertMatches(sceneId, frame, actual,
            Path.Combine(GoldenComparer.GoldenRoot, sceneId, $"frame-{frame}.png"));
        GoldenComparer.AssertEmptyFrameFails(sceneId, frame, golden);
    }

    [Test]
    public void EverySceneHasAGoldenFrame()
    {
        var without = SceneCatalog.All.Where(s => s.GoldenFrames.Length == 0).Select(s => s.Id).ToList();
        Assert.That(without, Is.Empty, "scenes without golden frames");
    }

    [Test]
    public void NoGoldenFolderWithoutAScene()
    {
        var ids = SceneCatalog.All.Select(s => s.Id).ToHashSet();
        var orphans = Directory.GetDirectories(GoldenComparer.GoldenRoot).Select(Path.GetFileName).Where(d => !ids.Contains(d!)).ToList();
        Assert.That(orphans, Is.Empty, "golden folders whose scene no longer exists");
    }
}
