using System.Text.RegularExpressions;
using GameApplication;
using GameFramework;
using Tests.Support;

namespace Tests.Layout;

/// <summary>The rules of docs/conventions.md that a source scan or the catalogue can check.</summary>
public partial class ConventionTests
{
    static string Root => Repository.Root();

    static IEnumerable<string> Sources(string folder) =>
        Directory.GetFiles(Path.Combine(Root, folder), "*.cs", SearchOption.AllDirectories)
            .Where(f => !f.Contains($"{Path.DirectorySeparatorChar}obj{Path.DirectorySeparatorChar}", StringComparison.Ordinal)
                && !f.Contains($"{Path.DirectorySeparatorChar}bin{Path.DirectorySeparatorChar}", StringComparison.Ordinal));

    [GeneratedRegex(@"//.*?$|/\*.*?\*/", RegexOptions.Multiline | RegexOptions.Singleline)]
    private static partial Regex Comments();

    static string Code(string file) => Comments().Replace(File.ReadAllText(file), "");

    static string Relative(string file) => Path.GetRelativePath(Root, file).Replace('\\', '/');

    /// <summary>"Deterministic: time only from Update(dTime), randomness from a seeded Random, input from InputManager."</summary>
    [GeneratedRegex(@"DateTime\.(Utc)?Now|\bStopwatch\b|Environment\.TickCount|new Random\(\s*\)|Random\.Shared|\bKeyboard\.GetState\b|\bMouse\.GetState\b|Console\.ReadKey")]
    private static partial Regex NonDeterministic();

    public static IEnumerable<string> NonDeterministicCalls(string code) => NonDeterministic().Matches(code).Select(m => m.Value);

    [Test]
    public void Scenes_and_the_students_framework_classes_take_time_randomness_and_input_only_from_the_host()
    {
        var files = Sources("GameApplication/Chapters")
            .Concat(Sources("GameFramework/Particles"))
            .Append(Path.Combine(Root, "GameFramework", "Camera.cs"))
            .Append(Path.Combine(Root, "GameFramework", "Primitives.cs"));
        var problems = files.SelectMany(f => NonDeterministicCalls(Code(f)).Select(call => $"{Relative(f)}: {call}")).ToList();
        Assert.That(problems, Is.Empty, "time only from Update(dTime), randomness from a seeded Random, input from InputManager:"
            + Environment.NewLine + string.Join(Environment.NewLine, problems));
    }

    [TestCase("float t = (float)DateTime.Now.TimeOfDay.TotalSeconds;", "DateTime.Now")]
    [TestCase("var r = new Random();", "new Random()")]
    [TestCase("if (Keyboard.GetState()[Key.A]) { }", "Keyboard.GetState")]
    public void The_determinism_scan_finds(string code, string expected) =>
        Assert.That(NonDeterministicCalls(code), Is.EqualTo(new[] { expected }));

    [Test]
    public void The_determinism_scan_passes_a_seeded_random_and_dTime() =>
        Assert.That(NonDeterministicCalls("var r = new Random(seed); angle += 30f * dTime;"), Is.Empty);

    /// <summary>"The action writes to the invocation's Output/Error writers, never to Console."</summary>
    [Test]
    public void Commands_write_to_the_invocations_writers_not_to_the_console()
    {
        var commands = Sources("GameApplication/Cli").Where(f => f.EndsWith("Command.cs", StringComparison.Ordinal)).ToList();
        Assert.That(commands, Has.Count.GreaterThan(5));
        var problems = commands.Where(f => Code(f).Contains("Console.", StringComparison.Ordinal)).Select(Relative).ToList();
        Assert.That(problems, Is.Empty, "commands that write to Console: " + string.Join(", ", problems));
    }

    [GeneratedRegex(@"""[^""\n]*(?<![\w-])--[a-z][\w-]*")]
    private static partial Regex CommandLineOption();

    /// <summary>GameFramework "never names a command-line option": a student's framework knows nothing of the CLI.</summary>
    [Test]
    public void GameFramework_never_names_a_command_line_option()
    {
        var problems = Sources("GameFramework")
            .SelectMany(f => CommandLineOption().Matches(Code(f)).Select(m => $"{Relative(f)}: {m.Value}")).ToList();
        Assert.That(problems, Is.Empty, string.Join(Environment.NewLine, problems));
    }

    [Test]
    public void The_option_scan_finds_an_option_in_a_message() =>
        Assert.That(CommandLineOption().IsMatch("throw new ArgumentException(\"use --frames N\");"), Is.True);

    /// <summary>Scenes the catalogue does not list, and why.</summary>
    public static readonly IReadOnlyDictionary<string, string> SceneClassesOutsideTheCatalogue = new Dictionary<string, string>
    {
        ["ObjViewer"] = "`view FILE` shows any OBJ file in it; it has no fixed picture to list",
    };

    /// <summary>"One Game subclass per demo or exercise, in its chapter's folder; the chapter's Scenes.cs lists them."</summary>
    [Test]
    public void Every_scene_class_of_the_chapters_is_in_the_catalogue()
    {
        var listed = SceneCatalog.All.Select(s => s.Create().GetType()).ToHashSet();
        var scenes = typeof(SceneCatalog).Assembly.GetTypes()
            .Where(t => t.Namespace?.StartsWith("GameApplication.Chapters", StringComparison.Ordinal) == true
                && typeof(Game).IsAssignableFrom(t) && !t.IsAbstract);
        var unlisted = scenes.Where(t => !listed.Contains(t)).Select(t => t.Name).Order(StringComparer.Ordinal).ToList();
        Assert.That(unlisted.Except(SceneClassesOutsideTheCatalogue.Keys), Is.Empty, "scene classes no Scenes.cs lists");
        Assert.That(SceneClassesOutsideTheCatalogue.Keys.Except(unlisted), Is.Empty, "listed after all: strike them off");
    }
}
