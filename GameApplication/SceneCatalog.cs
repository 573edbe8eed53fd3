using GameFramework;

namespace GameApplication;

/// <summary>Every scene of the companion in book order. Each chapter folder lists its own in its Scenes.cs.</summary>
public static class SceneCatalog
{
    public static readonly IReadOnlyList<SceneInfo> All = Build();

    static IReadOnlyList<SceneInfo> Build()
    {
        var all = Chapters.C03_Window.Scenes.All
            .Concat(Chapters.C04_StatesAndPrimitives.Scenes.All)
            .Concat(Chapters.C05_Transformations.Scenes.All)
            .Concat(Chapters.C06_ColorsAndLights.Scenes.All)
            .Concat(Chapters.C07_BlendingAndFog.Scenes.All)
            .Concat(Chapters.C08_TextureMapping.Scenes.All)
            .Concat(Chapters.C09_Particles.Scenes.All)
            .Concat(Chapters.C10_Optimization.Scenes.All)
            .Concat(Chapters.C11_AdvancedTopics.SurfaceScenes.All)
            .Concat(Chapters.C11_AdvancedTopics.ShadowScenes.All)
            .ToList();
        var duplicate = all.GroupBy(s => s.Id).FirstOrDefault(g => g.Count() > 1);
        if (duplicate != null) throw new InvalidOperationException($"scene id '{duplicate.Key}' is used twice");
        return all;
    }

    /// <exception cref="UserError">No scene has that id.</exception>
    public static SceneInfo Find(string id) =>
        All.FirstOrDefault(s => s.Id == id)
        ?? throw new UserError($"unknown scene '{id}': run `dotnet run --project GameApplication -- list` to see the ids");

    public static int IndexOf(SceneInfo scene) => All.ToList().IndexOf(scene);
}
