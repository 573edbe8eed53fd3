using System.CommandLine;
using System.Text.RegularExpressions;
using GameFramework;

namespace GameApplication.Cli;

/// <summary>
/// <c>docs [--root DIR]</c>: the docs' pictures are the goldens themselves, linked by relative path, so
/// <c>render --all --out Tests/Goldens</c> regenerates them all. This command checks that every link of the
/// README and docs pages (pictures and pages) resolves and that every scene is pictured on its chapter page.
/// </summary>
public static partial class DocsCommand
{
    public static Command Build()
    {
        var root = new Option<string>("--root") { Description = "The repository folder (holding README.md and docs/).", DefaultValueFactory = _ => "." };
        var command = new Command("docs", "Check the docs: every linked picture and page exists, every scene is pictured on its chapter page (docs/chapters/<chapter>.md).") { root };
        command.SetAction(r => Run(r.GetValue(root)!, r.InvocationConfiguration.Output));
        return command;
    }

    public static int Run(string root, TextWriter stdout)
    {
        var problems = Check(root, SceneCatalog.All, out int pages, out int pictures);
        foreach (var problem in problems) stdout.WriteLine(problem);
        stdout.WriteLine(problems.Count == 0
            ? $"docs: {pages} pages, {pictures} pictures, every link resolves and every scene is pictured"
            : $"docs: {problems.Count} problem(s) in {pages} pages; pictures come from the goldens (`render --all --out Tests/Goldens`)");
        return problems.Count == 0 ? 0 : 1;
    }

    [GeneratedRegex(@"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+""[^""]*"")?\s*\)|<img\s[^>]*src=""([^""]+)""")]
    private static partial Regex LinkPattern();

    /// <summary>The problems found, one line each, "file:line: what".</summary>
    /// <exception cref="UserError"><paramref name="root"/> has no docs folder.</exception>
    public static List<string> Check(string root, IEnumerable<SceneInfo> scenes, out int pages, out int pictures)
    {
        string docs = Path.Combine(root, "docs");
        if (!Directory.Exists(docs))
            throw new UserError($"{Path.GetFullPath(root)}: no docs/ folder here; run from the repository root or give --root");
        var files = Directory.GetFiles(docs, "*.md", SearchOption.AllDirectories).Order(StringComparer.Ordinal).ToList();
        string readme = Path.Combine(root, "README.md");
        if (File.Exists(readme)) files.Insert(0, readme);

        var problems = new List<string>();
        var linked = new Dictionary<string, HashSet<string>>(); // page -> full paths of its links
        pictures = 0;
        foreach (var file in files)
        {
            var targets = linked[Path.GetFullPath(file)] = [];
            var lines = File.ReadAllLines(file);
            bool inCode = false;
            for (int i = 0; i < lines.Length; i++)
            {
                if (lines[i].TrimStart().StartsWith("```", StringComparison.Ordinal)) inCode = !inCode;
                if (inCode) continue;
                foreach (Match m in LinkPattern().Matches(lines[i]))
                {
                    string target = m.Groups[1].Success ? m.Groups[1].Value : m.Groups[2].Value;
                    if (target.StartsWith('#') || target.Contains("://") || target.StartsWith("mailto:", StringComparison.Ordinal)) continue;
                    string path = Uri.UnescapeDataString(target.Split('#')[0]);
                    string full = Path.GetFullPath(Path.Combine(Path.GetDirectoryName(Path.GetFullPath(file))!, path));
                    targets.Add(full);
                    bool isPicture = m.Value.StartsWith('!') || m.Value.StartsWith("<img", StringComparison.Ordinal);
                    if (isPicture) pictures++;
                    if (!File.Exists(full) && !Directory.Exists(full))
                        problems.Add($"{Path.GetRelativePath(root, file)}:{i + 1}: {(isPicture ? "picture" : "link")} {target} does not exist");
                }
            }
        }
        pages = files.Count;

        foreach (var scene in scenes)
        {
            string page = Path.Combine(docs, "chapters", scene.Chapter + ".md");
            string golden = Path.GetFullPath(Path.Combine(root, "Tests", "Goldens", scene.Id));
            if (!linked.TryGetValue(Path.GetFullPath(page), out var targets))
                problems.Add($"docs/chapters/{scene.Chapter}.md: missing (the chapter page of {scene.Id})");
            else if (!targets.Any(t => t.StartsWith(golden + Path.DirectorySeparatorChar, StringComparison.Ordinal)))
                problems.Add($"docs/chapters/{scene.Chapter}.md: no picture of {scene.Id} (link ../../Tests/Goldens/{scene.Id}/frame-{scene.GoldenFrames.FirstOrDefault()}.png)");
        }
        return problems;
    }
}
