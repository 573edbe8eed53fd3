using System.Reflection;
using System.Reflection.Metadata;
using System.Reflection.Metadata.Ecma335;
using GameFramework;

namespace GameApplication.Overlay;

/// <summary>Where a scene's code is: "GameApplication/Chapters/C04_StatesAndPrimitives/Sample.cs:31", the line of its
/// <c>Render</c> (<paramref name="What"/> = "Render") or, for a scene that draws with an inherited Render, of its class
/// declaration ("class").</summary>
/// <param name="Path">Repository-relative, with '/'.</param>
/// <param name="FullPath">The file on this machine, for an editor.</param>
public sealed record SourceLocation(string Path, int Line, string What, string FullPath)
{
    /// <summary>"path:line", the form terminals and editors make clickable.</summary>
    public override string ToString() => $"{Path}:{Line}";
}

/// <summary>
/// Where a scene's listing and its docs page are, repository-relative, printed by the window on every scene
/// switch and named in its help overlay (as <c>path:line</c>) so a student can open the code beside the running demo. The source file is read from the build's
/// own debug information (the portable PDB next to the assembly records the file of every method), so a
/// chapter file holding several scene classes is found as reliably as one named after its class; a test holds
/// every catalogue scene to an existing file that declares it.
/// </summary>
public static class SceneSource
{
    /// <summary>The assemblies whose classes the catalogue shows, each with a file of it that finds the repository root in its
    /// PDB: the chapters' scenes, and the test scenes of the student's library that the book shows as they are.</summary>
    static readonly Dictionary<Assembly, Lazy<(MetadataReaderProvider? Pdb, string? Root)>> Debug = new()
    {
        [typeof(SceneSource).Assembly] = new(() => OpenPdb(typeof(SceneSource).Assembly, "GameApplication/Program.cs")),
        [typeof(Game).Assembly] = new(() => OpenPdb(typeof(Game).Assembly, "GameFramework/Game.cs")),
    };

    /// <summary>"GameApplication/Chapters/C04_StatesAndPrimitives/Sample.cs", or null for a class from outside the repository.</summary>
    public static string? SourceFile(Type sceneType)
    {
        if (!Debug.TryGetValue(sceneType.Assembly, out var debug)) return null;
        var (pdb, root) = debug.Value;
        if (pdb == null || root == null) return null;
        var reader = pdb.GetMetadataReader();
        // The file most of the class's own methods are in (a class is one file unless it is partial).
        var votes = new Dictionary<string, int>();
        const BindingFlags all = BindingFlags.DeclaredOnly | BindingFlags.Instance | BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic;
        foreach (var method in sceneType.GetMethods(all).Cast<MethodBase>().Concat(sceneType.GetConstructors(all)))
        {
            var info = reader.GetMethodDebugInformation(MetadataTokens.MethodDefinitionHandle(method.MetadataToken));
            var document = info.Document.IsNil ? info.GetSequencePoints().Select(p => p.Document).FirstOrDefault() : info.Document;
            if (document.IsNil) continue;
            string path = reader.GetString(reader.GetDocument(document).Name).Replace('\\', '/');
            if (!path.StartsWith(root, StringComparison.Ordinal)) continue;
            votes[path[root.Length..]] = votes.GetValueOrDefault(path[root.Length..]) + 1;
        }
        if (votes.Count > 0) return votes.MaxBy(v => v.Value).Key;
        // A class with no code of its own (an empty scene) has no debug record: its namespace is its folder and
        // it names its file, the convention of the chapter folders.
        string conventional = string.Join('/', (sceneType.Namespace ?? "").Split('.')) + "/" + sceneType.Name + ".cs";
        return File.Exists(Path.Combine(root, conventional)) ? conventional : null;
    }

    /// <summary>
    /// The scene's file and the line of its own <c>Render</c> declaration (the debug information gives the line of the
    /// method's first sequence point, its opening brace or expression; the declaration is found at or just above it),
    /// or of its class declaration when it has no Render of its own; null for a class from outside the repository.
    /// </summary>
    public static SourceLocation? Locate(Type sceneType)
    {
        if (SourceFile(sceneType) is not { } file) return null;
        string root = Debug[sceneType.Assembly].Value.Root!;
        string full = System.IO.Path.Combine(root, file);
        string[] lines;
        try { lines = File.ReadAllLines(full); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { return null; }

        var render = sceneType.GetMethod(nameof(Game.Render), BindingFlags.DeclaredOnly | BindingFlags.Instance | BindingFlags.Public, Type.EmptyTypes);
        if (render != null && FirstLine(sceneType.Assembly, render) is int body)
        {
            for (int line = Math.Min(body, lines.Length); line >= Math.Max(1, body - 4); line--)
                if (lines[line - 1].Contains("Render(", StringComparison.Ordinal)) return new(file, line, "Render", full);
            return new(file, body, "Render", full);
        }
        var declaration = new System.Text.RegularExpressions.Regex($@"\bclass\s+{sceneType.Name}\b");
        int at = Array.FindIndex(lines, declaration.IsMatch);
        return at < 0 ? null : new(file, at + 1, "class", full);
    }

    /// <summary>The line of <paramref name="method"/>'s first visible sequence point.</summary>
    static int? FirstLine(Assembly assembly, MethodBase method)
    {
        var reader = Debug[assembly].Value.Pdb!.GetMetadataReader();
        var info = reader.GetMethodDebugInformation(MetadataTokens.MethodDefinitionHandle(method.MetadataToken));
        foreach (var point in info.GetSequencePoints())
            if (!point.IsHidden) return point.StartLine;
        return null;
    }

    /// <summary>The PDB of <paramref name="assembly"/> and the repository root its paths start with (found from <paramref name="anchor"/>'s path).</summary>
    static (MetadataReaderProvider?, string?) OpenPdb(Assembly assembly, string anchor)
    {
        try
        {
            string pdbPath = Path.ChangeExtension(assembly.Location, ".pdb");
            if (!File.Exists(pdbPath)) return (null, null);
            var pdb = MetadataReaderProvider.FromPortablePdbStream(File.OpenRead(pdbPath));
            var reader = pdb.GetMetadataReader();
            foreach (var handle in reader.Documents)
            {
                string path = reader.GetString(reader.GetDocument(handle).Name).Replace('\\', '/');
                if (path.EndsWith("/" + anchor, StringComparison.Ordinal)) return (pdb, path[..^anchor.Length]);
            }
            return (pdb, null);
        }
        catch (Exception e) when (e is IOException or BadImageFormatException or UnauthorizedAccessException)
        {
            return (null, null);
        }
    }

    /// <summary>"docs/chapters/1.4.md", the chapter page with the scene's picture and text.</summary>
    public static string DocsPage(SceneInfo scene) => $"docs/chapters/{scene.Chapter}.md";

    /// <summary>"path:line (Render)", or the class and its assembly for a scene from outside the repository.</summary>
    public static string Name(SourceLocation? source, Type sceneType) =>
        source != null ? $"{source} ({(source.What == "class" ? "the class" : "its Render")})" : $"{sceneType.FullName} in {sceneType.Assembly.GetName().Name}.dll";

    /// <summary>The two lines the window prints when a scene starts; the path:line is one word, so a terminal makes it a link.</summary>
    public static string Describe(SceneInfo scene, Type sceneType, SourceLocation? source) =>
        $"  source: {Name(source, sceneType)}{Environment.NewLine}" +
        $"  docs:   {DocsPage(scene)} (section {scene.Section}, picture of {scene.Id})";
}
