using GameFramework;

namespace GameApplication.Chapters.C10_Optimization;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All => [];
}
