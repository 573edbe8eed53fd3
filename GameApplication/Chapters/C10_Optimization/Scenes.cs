using GameFramework;

namespace GameApplication.Chapters.C10_Optimization;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("draw-arrays-cube", "1.10.1.5", "DrawArrays", "Interleaved, pinned vertex array cube", () => new DrawArraysExample(), [0],
            "The coloured cube as 36 unindexed vertices in one pinned array of position+colour structs (stride 24 bytes), one GL.DrawArrays call."),
        new("draw-elements-cube", "1.10.1.7", "Example", "DrawElementsExample", () => new DrawElementsExample(), [0],
            "The coloured cube from 8 shared corners and 36 indices in client-side arrays, one GL.DrawElements call; Gouraud-blended corner colours."),
        new("vbo-cube", "1.10.2.6", "On Your Own", "VBO cube", () => new VBOExample(), [0],
            "The same cube from a vertex buffer and an index buffer in GPU memory, drawn with byte offsets; identical to the vertex-array cube.",
            IsExercise: true),
        new("obj-model", "1.10.3.2", "Test it", "OBJLoadingExample", () => new OBJLoadingExample(), [0, 180, 360],
            "The project's stand-in for the book's monkey, read from Assets/Meshes/test_object.obj into one VBO, lit green, the camera orbiting at 30°/s."),
    ];
}
