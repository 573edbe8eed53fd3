using GameFramework;

namespace GameApplication.Chapters.C06_ColorsAndLights;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All => [];
}
