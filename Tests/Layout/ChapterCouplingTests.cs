using System.Text.RegularExpressions;
using GameFramework;
using Tests.Support;

namespace Tests.Layout;

/// <summary>
/// No chapter imports another chapter's scene classes: a scene file reads alone, and what more than one chapter
/// needs lives where the book's shared code lives (GameFramework, e.g. <see cref="AssetPaths"/>), or in a helper of
/// the chapter that introduces it. The test scans every chapter source for a mention of another chapter's
/// namespace (a using, an alias, a qualified name) and fails unless it names one of the shared helpers below.
/// </summary>
public partial class ChapterCouplingTests
{
    /// <summary>
    /// The chapter helpers later chapters may name, and why (none may be a scene). None today: the 1.5 grid and
    /// 1.8's LoadGLTexture, which later chapters use, are GameFramework's.
    /// </summary>
    public static readonly IReadOnlyDictionary<string, string> SharedHelpers = new Dictionary<string, string>();

    [GeneratedRegex(@"\b(?:GameApplication\.)?(?:Chapters\.)?(C\d\d_[A-Za-z]+)(?:\.([A-Za-z_]\w*))?")]
    private static partial Regex ChapterReference();

    [GeneratedRegex(@"//.*?$|/\*.*?\*/|""(?:\\.|[^""\\])*""", RegexOptions.Multiline | RegexOptions.Singleline)]
    private static partial Regex CommentsAndStrings();

    public static IEnumerable<string> Violations(string chapter, string source)
    {
        string code = CommentsAndStrings().Replace(source, "");
        foreach (Match m in ChapterReference().Matches(code))
        {
            string other = m.Groups[1].Value;
            if (other == chapter) continue;
            string name = m.Groups[2].Success ? $"{other}.{m.Groups[2].Value}" : other;
            if (!SharedHelpers.ContainsKey(name)) yield return name;
        }
    }

    [Test]
    public void NoChapterNamesAnotherChaptersSceneClasses()
    {
        string root = Path.Combine(Repository.Root(), "GameApplication", "Chapters");
        var files = Directory.GetFiles(root, "*.cs", SearchOption.AllDirectories);
        Assert.That(files, Has.Length.GreaterThan(100));
        var problems = new List<string>();
        foreach (var file in files)
        {
            string chapter = Path.GetFileName(Path.GetDirectoryName(file)!);
            foreach (var name in Violations(chapter, File.ReadAllText(file)).Distinct())
                problems.Add($"{Path.GetRelativePath(Repository.Root(), file)} names {name}: move what it needs to GameFramework or write it out");
        }
        Assert.That(problems, Is.Empty, string.Join(Environment.NewLine, problems));
    }

    [TestCase("C11_AdvancedTopics", "using GameApplication.Chapters.C10_Optimization;\nclass A { }", "C10_Optimization")]
    [TestCase("C11_AdvancedTopics", "class A { string p = C10_Optimization.OBJLoadingExample.ModelPath; }", "C10_Optimization.OBJLoadingExample")]
    [TestCase("C09_Particles", "class A : GameApplication.Chapters.C08_TextureMapping.TexturedPlanesUI { }", "C08_TextureMapping.TexturedPlanesUI")]
    public void The_scan_finds_an_import(string chapter, string source, string expected) =>
        Assert.That(Violations(chapter, source), Is.EqualTo(new[] { expected }));

    [TestCase("C09_Particles", "using GameFramework;\nclass A { Grid grid = new Grid(true); }")]
    [TestCase("C09_Particles", "// derived from C08_TextureMapping.TexturedPlanesUI once\nnamespace GameApplication.Chapters.C09_Particles;")]
    public void The_scan_passes_framework_code_comments_and_the_own_chapter(string chapter, string source) =>
        Assert.That(Violations(chapter, source), Is.Empty);
}
