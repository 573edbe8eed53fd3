using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All => [];
}
