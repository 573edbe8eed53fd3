using GameFramework;

namespace GameApplication.Chapters.C07_BlendingAndFog;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All => [];
}
