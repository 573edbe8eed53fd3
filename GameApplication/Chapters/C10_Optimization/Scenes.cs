using GameFramework;
using OpenTK.Input;
using GameHosting;

namespace GameApplication.Chapters.C10_Optimization;

public static class Scenes
{
    /// <summary>The camera scenes' scripted input: a left-drag of 50 px to the right (turning right 10°),
    /// then W held for 60 updates (10 units along the view), passing the head at the origin.</summary>
    public static InputScript WalkPastTheHead => new InputScript().Drag(1, 30, 200, 150, 250, 150).Hold(Key.W, 31, 90);

    /// <summary>The halfspace scene's script: turn right only 5.6° (28 px), then W for 60 updates: the walk
    /// brushes past the head's cheek, under its ear, and its centre crosses the camera plane between frames 89
    /// and 90, while the back of the head still fills the left of the screen.</summary>
    public static InputScript BrushPastTheHead => new InputScript().Drag(1, 30, 200, 150, 228, 150).Hold(Key.W, 31, 90);

    public const string CameraKeys = "W/S forward/back, A/D sideways, left-drag to look";

    public static IEnumerable<SceneInfo> All =>
    [
        new("draw-arrays-cube", "1.10.1.5", "DrawArrays", "Interleaved, pinned vertex array cube", () => new DrawArraysExample(), [0],
            "The coloured cube as 36 unindexed vertices in one pinned array of position+colour structs (stride 24 bytes), one GL.DrawArrays call.",
            SameAs: new("draw-elements-cube", "the same 12 triangles unrolled into 36 vertices: only the number of vertices sent changes, not the picture")),
        new("draw-elements-cube", "1.10.1.7", "Example", "DrawElementsExample", () => new DrawElementsExample(), [0],
            "The coloured cube from 8 shared corners and 36 indices in client-side arrays, one GL.DrawElements call; Gouraud-blended corner colours.",
            SameAs: new("draw-arrays-cube", "the same cube, only the way its vertices reach GL changes")),
        new("vbo-cube", "1.10.2.6", "On Your Own", "VBO cube", () => new VBOExample(), [0],
            "The same cube from a vertex buffer and an index buffer in GPU memory, drawn with byte offsets; identical to the vertex-array cube.",
            IsExercise: true, SameAs: new("draw-elements-cube", "the book's exercise: the final image must look identical to the vertex-array cube's")),
        new("obj-model", "1.10.3.2", "Test it", "OBJLoadingExample", () => new OBJLoadingExample(), [300, 360],
            "The project's stand-in for the book's monkey (eyes, brow, muzzle and ears), read from Assets/Meshes/test_object.obj into one VBO, lit green, the camera orbiting at 30°/s from behind the head: frame 300 sees it from the front left, frame 360 face on."),
        new("textured-model", "1.10.4.4", "Sample Usage", "TexturedModel", () => new TexturedModelExample(), [0, 60],
            "Two TexturedModels of one textured OBJ cube (quads, v/vt/vn) with the taxi texture: MeshManager and TextureManager each hold one copy with two references."),
        new("camera", "1.10.5", "Implementing a camera", "CameraExample", () => new CameraExample(), [0, 30, 60],
            "A free-look camera: start at (0,0,10) facing the head; scripted, drag right to turn 10°, then hold W for 60 frames and walk past it.",
            Keys: CameraKeys, Script: WalkPastTheHead),
        new("halfspace-culling", "1.10.5.1", "Halfspace Culling", "Camera plane test", () => new HalfspaceCullingExample(), [60, 89, 90],
            "The head is drawn only while its centre is in front of the plane through the camera (the yellow line on the map): brushing past, it is drawn at frame 89 and gone at 90, though half of it is still beside the camera.",
            Keys: CameraKeys, Script: BrushPastTheHead,
            MustDiffer: [new(90, "halfspace-culling", 89, "one frame later the centre is behind the camera plane and the half-visible head is culled", MinFraction: 0.2)]),
        new("frustum-culling", "1.10.5.2", "Frustum Culling", "25 heads, the book's centre-point test", () => new FrustumCullingExample(), [0, 60, 90],
            "25 heads, each drawn only when its centre is inside the six frustum planes (the yellow side planes on the map, culled heads red): at frame 0 the heads at x = ±8 pop out though half of each is on screen.",
            Keys: CameraKeys + ", P point/sphere test", Script: WalkPastTheHead,
            MustDiffer: [new(0, "frustum-culling-sphere", 0, "the centre-point test culls the front row's outer heads that are half on screen; the sphere test keeps them")]),
        new("frustum-culling-sphere", "1.10.5.2", "Frustum Culling", "25 heads, bounding spheres", () => new FrustumCullingExample(sphereTest: true), [0, 60],
            "The same walk, testing each head's bounding sphere against the planes instead of its centre: a head is culled only when none of it can be on screen, so nothing pops at the edges (frame 60: the head at the left edge that the centre test drops is still drawn).",
            Keys: CameraKeys + ", P point/sphere test", Script: WalkPastTheHead,
            MustDiffer: [new(60, "frustum-culling", 60, "walking on, the sphere test keeps the head at the left edge that the centre-point test drops")]),
    ];
}
