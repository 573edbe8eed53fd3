using GameFramework;

namespace GameApplication.Chapters.C09_Particles;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("snow", "1.9.2.3", "Snow Example", "Snowstorm over the textured planes", () => new SnowExample(), [150, 300, 480],
            "A particle system: 500 flakes a second born at y = 10 over x, z in [0, 10], falling 1.5-2 units/s; after ~6 s the box is full (~2900 flakes), drawn after the world and under the UI."),
    ];
}
