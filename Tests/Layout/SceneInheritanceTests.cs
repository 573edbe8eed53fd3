using GameApplication;
using GameFramework;

namespace Tests.Layout;

/// <summary>
/// A scene file reads like its book listing, top to bottom: a scene derives from <see cref="Game"/> (depth 1), or
/// from one shared base where the book itself builds on an earlier listing (depth 2; docs/conventions.md, "Scenes
/// stand alone"). Every scene class of the chapters is listed with its depth; the test fails on one deeper than
/// that, or on a depth-2 scene whose base is not one of the shared bases below.
/// </summary>
public class SceneInheritanceTests
{
    public const int MaxDepth = 2;

    /// <summary>The bases the book builds on, and where it says so; each one's header says it too.</summary>
    public static readonly IReadOnlyDictionary<string, string> SharedBases = new Dictionary<string, string>
    {
        ["MatrixScene"] = "1.5.3: every transformation sample starts from the grid scene with the LookAt and Perspective helpers",
        ["LightingScene"] = "1.6.5: \"make a new scene for each sub-section\" from the orbiting test scene",
        ["MaterialTestScene"] = "1.6.7.1: the material demos start from the book's test scene for materials",
        ["CameraExample"] = "1.10.5.1-1.10.5.2: the culling examples are the camera example of 1.10.5 with a culling test added",
        ["MrRoboto"] = "1.5.10: \"change the projection of Mr.Roboto\", \"replace the existing LookAt in Mr.Roboto with yours\"",
    };

    /// <summary>Scenes deeper than <see cref="MaxDepth"/>, each with the reason; an entry that is no longer deep fails the test.</summary>
    public static readonly IReadOnlyDictionary<string, string> Exemptions = new Dictionary<string, string>
    {
    };

    static IEnumerable<Type> SceneTypes() =>
        typeof(SceneCatalog).Assembly.GetTypes()
            .Where(t => t.Namespace?.StartsWith("GameApplication.Chapters", StringComparison.Ordinal) == true && typeof(Game).IsAssignableFrom(t))
            .OrderBy(t => t.FullName, StringComparer.Ordinal);

    static int Depth(Type type)
    {
        int depth = 0;
        for (var t = type; t != typeof(Game); t = t.BaseType!) depth++;
        return depth;
    }

    [Test]
    public void EveryChapterSceneIsAtMostOneSharedBaseAwayFromGame()
    {
        var types = SceneTypes().ToList();
        Assert.That(types, Has.Count.GreaterThan(100), "the scene classes of the chapters were found");
        var listing = types.Select(t => $"{Depth(t)} {t.Name} : {t.BaseType!.Name}").ToList();
        TestContext.Out.WriteLine(string.Join(Environment.NewLine, listing));
        var problems = new List<string>();
        foreach (var type in types)
        {
            int depth = Depth(type);
            bool exempt = Exemptions.ContainsKey(type.Name);
            if (depth > MaxDepth && !exempt) problems.Add($"{type.Name} is {depth} deep ({Chain(type)}): write it out in full, from Game or one shared base");
            if (depth <= MaxDepth && exempt) problems.Add($"{type.Name} is exempt but only {depth} deep: strike it off {nameof(Exemptions)}");
            if (depth == MaxDepth && !SharedBases.ContainsKey(type.BaseType!.Name))
                problems.Add($"{type.Name} derives from {type.BaseType.Name}, which is not a shared base the book builds on ({nameof(SharedBases)})");
        }
        // A shared base lives in its chapter or, where the exercises start from it too, in GameFramework.
        var bases = types.Concat(typeof(Game).Assembly.GetTypes().Where(t => typeof(Game).IsAssignableFrom(t))).ToList();
        foreach (var name in SharedBases.Keys.Where(n => !bases.Any(t => t.Name == n)))
            problems.Add($"shared base {name} is no scene class any more: strike it off");
        Assert.That(problems, Is.Empty, string.Join(Environment.NewLine, problems));
    }

    static string Chain(Type type)
    {
        var names = new List<string>();
        for (var t = type; t != typeof(Game); t = t.BaseType!) names.Add(t.Name);
        return string.Join(" : ", names) + " : Game";
    }
}
