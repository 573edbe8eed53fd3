using System.Reflection;
using GameApplication;
using GameFramework;

namespace Tests.Layout;

/// <summary>
/// Tests you can find from a scene: every scene class of the chapters has a fixture of its own in
/// <c>Tests/ChapterNN</c>, named for it (<c>&lt;Scene&gt;Tests</c>) and marked <c>[TestOf(typeof(Scene))]</c>, besides the
/// golden and lesson loops every scene is in. The scenes without one are listed below, each with the reason.
/// </summary>
public class SceneFixtureTests
{
    /// <summary>
    /// Scene classes without a fixture of their own, each with the reason: none today, every scene class of 1.3-1.11
    /// has one. An entry needs a reason a reader accepts; the test fails on an entry whose scene has a fixture.
    /// </summary>
    public static readonly IReadOnlyDictionary<string, string> Exemptions = new Dictionary<string, string>
    {
    };

    static IEnumerable<Type> SceneTypes() =>
        typeof(SceneCatalog).Assembly.GetTypes()
            .Where(t => t.Namespace?.StartsWith("GameApplication.Chapters", StringComparison.Ordinal) == true
                && typeof(Game).IsAssignableFrom(t) && !t.IsAbstract)
            .OrderBy(t => t.FullName, StringComparer.Ordinal);

    /// <summary>The fixtures of the chapter tests that say which scene they test.</summary>
    static Dictionary<Type, Type> FixturesByScene() =>
        typeof(SceneFixtureTests).Assembly.GetTypes()
            .Where(t => t.Namespace?.StartsWith("Tests.Chapter", StringComparison.Ordinal) == true)
            .Select(t => (Fixture: t, Of: t.GetCustomAttribute<TestOfAttribute>()))
            .Where(x => x.Of != null)
            .ToDictionary(x => SceneTypes().Single(s => s.FullName == (string)x.Of!.Properties.Get("TestOf")!), x => x.Fixture);

    [Test]
    public void EverySceneClassHasAFixtureOfItsOwn()
    {
        var fixtures = FixturesByScene();
        var problems = new List<string>();
        foreach (var scene in SceneTypes())
        {
            bool has = fixtures.TryGetValue(scene, out var fixture);
            bool exempt = Exemptions.ContainsKey(scene.Name);
            if (!has && !exempt) problems.Add($"{scene.Name} has no fixture [TestOf(typeof({scene.Name}))] in Tests/ChapterNN");
            if (has && exempt) problems.Add($"{scene.Name} has its fixture {fixture!.Name}: strike it off {nameof(Exemptions)}");
            if (has && fixture!.Name != scene.Name + "Tests") problems.Add($"{fixture!.Name} tests {scene.Name}: name it {scene.Name}Tests");
        }
        foreach (var name in Exemptions.Keys.Where(n => !SceneTypes().Any(t => t.Name == n)))
            problems.Add($"{name} is exempt but is no scene class of the chapters: strike it off");
        TestContext.Out.WriteLine(string.Join(Environment.NewLine, problems));
        Assert.That(problems, Is.Empty, string.Join(Environment.NewLine, problems));
    }
}
