using System.Reflection;
using System.Reflection.Metadata;
using System.Reflection.Metadata.Ecma335;
using GameFramework;

namespace GameApplication.Overlay;

/// <summary>
/// Where a scene's listing and its docs page are, repository-relative, printed by the window on every scene
/// switch so a student can open the code beside the running demo. The source file is read from the build's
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

    /// <summary>The two lines the window prints when a scene starts.</summary>
    public static string Describe(SceneInfo scene, Type sceneType) =>
        $"  source: {SourceFile(sceneType) ?? $"{sceneType.FullName} in {sceneType.Assembly.GetName().Name}.dll"}{Environment.NewLine}" +
        $"  docs:   {DocsPage(scene)} (section {scene.Section}, picture of {scene.Id})";
}
