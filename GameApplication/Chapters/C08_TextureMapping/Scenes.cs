using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All => [];
}
