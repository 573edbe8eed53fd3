using GameFramework;

namespace GameApplication.Chapters.C09_Particles;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All => [];
}
