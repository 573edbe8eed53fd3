using GameFramework;

namespace GameApplication.Overlay;

/// <summary>
/// Where a scene's listing and its docs page are, repository-relative, printed by the window on every scene
/// switch so a student can open the code beside the running demo. The source file follows from the scene
/// class: its namespace is its folder under the repository and its (outermost) class names the file; a test
/// holds every catalogue scene to an existing file and page.
/// </summary>
public static class SceneSource
{
    /// <summary>"GameApplication/Chapters/C04_StatesAndPrimitives/Sample.cs", or null for a class from outside the repository.</summary>
    public static string? SourceFile(Type sceneType)
    {
        var type = sceneType;
        while (type.DeclaringType != null) type = type.DeclaringType;
        if (type.Assembly != typeof(SceneSource).Assembly || type.Namespace == null) return null;
        string name = type.Name.Split('`')[0];
        return string.Join('/', type.Namespace.Split('.')) + "/" + name + ".cs";
    }

    /// <summary>"docs/chapters/1.4.md", the chapter page with the scene's picture and text.</summary>
    public static string DocsPage(SceneInfo scene) => $"docs/chapters/{scene.Chapter}.md";

    /// <summary>The two lines the window prints when a scene starts.</summary>
    public static string Describe(SceneInfo scene, Type sceneType) =>
        $"  source: {SourceFile(sceneType) ?? $"{sceneType.FullName} in {sceneType.Assembly.GetName().Name}.dll"}{Environment.NewLine}" +
        $"  docs:   {DocsPage(scene)} (### `{scene.Id}`)";
}
