using GameFramework;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("primitives-sample", "1.4.9", "Quadrilaterals and Polygons", "Sample", () => new Sample(), [0],
            "All primitive types at once: 16 points, 16 back-facing triangles, a quad grid, triangle strips and a fan (outlines)."),
    ];
}
