using GameFramework;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>Section 1.11, part 2: outlines, shadows, reflections and motion blur.</summary>
public static class ShadowScenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("outline-hack", "1.11.7", "Outlines", "The Borderlands hack", () => new Outlines(OutlineMethod.ScaledHack), [0, 90],
            "Depth writes off, the head scaled to 1.1, unlit and black, then drawn normally: scaled about the centre, the ears' outline is thick outside and missing where they meet the head.",
            Keys: "H hack / back-face lines",
            MustDiffer: [new(90, "outline-right", 90, "the scaled copy is uneven where the back-face lines are even", MinFraction: 0.05)]),
        new("outline-right", "1.11.7", "Outlines", "Back faces as thick lines", () => new Outlines(OutlineMethod.BackFaceLines), [0, 90],
            "The head drawn, then only its back faces (CullFace Front) as 8-pixel black lines with depth test Lequal: an even outline all round, ears and snout included.",
            Keys: "H hack / back-face lines"),
        new("outline-silhouette", "1.11.7", "Outlines", "Silhouette edges from the edge list", () => new SilhouetteEdges(), [0, 90],
            "An edge list with both neighbours of every edge: edges between a triangle facing the eye and one facing away are the silhouette, drawn as black lines as the head turns."),
        new("planar-shadows", "1.11.8", "Planar Shadows", "Projected shadow with the stencil buffer", () => new PlanarShadows(), [0, 60, 150],
            "The shadow matrix (P·L)I − L⊗P flattens the head and the pillar onto the floor, drawn black at 50% only where the floor's stencil is 1 and only once; the light (the yellow ball) circles low enough to stay in view, and the shadow always falls on the far side of the head from it.",
            Keys: "S stencil on/off",
            MustDiffer: [new(150, "planar-shadows-unstencilled", 150, "without the stencil the shadow blends twice and spills off the floor", MinFraction: 0.1)], NeedsStencil: true),
        new("planar-shadows-unstencilled", "1.11.8", "Planar Shadows", "Projected shadow without the stencil", () => new PlanarShadows(useStencil: false), [150],
            "The same shadow without the stencil test: darker where flattened triangles overlap, and hanging in the air past the floor's edge.",
            Keys: "S stencil on/off", NeedsStencil: true),
        new("shadow-volumes", "1.11.9", "Stencyl Shadows", "Shadow volumes, z-fail", () => new ShadowVolumes(), [0, 240],
            "The silhouette from the light extruded to infinity and counted in the stencil buffer behind the visible surfaces (z-fail, wrapping); lit only where the count is 0. The light (the yellow ball) is up to the right: the head's shadow falls away from it over the pillar, and its ears and snout shadow its own face; at frame 240 the camera stands in the head's shadow, where (being in the shadow) it cannot see the light.",
            Keys: "Z z-fail/z-pass",
            MustDiffer: [new(240, "shadow-volumes-zpass", 240, "z-pass miscounts when the camera is inside a volume", MinFraction: 0.3)], NeedsStencil: true),
        new("shadow-volumes-zpass", "1.11.9", "Stencyl Shadows", "Shadow volumes, z-pass inside a shadow", () => new ShadowVolumes(zFail: false), [0, 240],
            "The same volumes counted in front of the surfaces (z-pass): right from outside (frame 0), inverted once the near plane cuts the volume around the camera (frame 240).",
            Keys: "Z z-fail/z-pass",
            SameAs: new("shadow-volumes", "from outside every volume z-pass and z-fail count alike: frame 0 is byte-identical, frame 240 (camera inside) is not"), NeedsStencil: true),
        new("shadow-mapping", "1.11.10", "Shadow Mapping", "Depth texture from the light, ARB_shadow compare", () => new ShadowMapping(), [0, 240],
            "The light's depth buffer copied into a depth texture, projected with eye-linear TexGen and the texture matrix; ARB_shadow marks a pixel shadowed when it is farther from the light than the stored depth. The light is the yellow ball: the shadows fall away from it, the face shadows itself as with the volumes, and outside the map the border (depth 1) counts as lit. Polygon offset keeps lit surfaces from shadowing themselves.",
            Keys: ShadowMapKeys,
            MustDiffer: [new(0, "shadow-mapping-acne", 0, "without polygon offset lit surfaces shadow themselves in stripes (acne)", MinFraction: 0.15),
                         new(0, "shadow-mapping-low-res", 0, "a 64×64 map makes the shadow's edges jagged", MinFraction: 0.005)]), // the edges only: about 0.4% of the frame
        new("shadow-mapping-acne", "1.11.10", "Shadow Mapping", "Shadow acne without polygon offset", () => new ShadowMapping(polygonOffset: false), [0],
            "The same map without polygon offset: every lit surface is compared with its own rounded depth and shadows itself in stripes and moiré.",
            Keys: ShadowMapKeys),
        new("shadow-mapping-low-res", "1.11.10", "Shadow Mapping", "A 64×64 shadow map", () => new ShadowMapping(mapSize: 64), [0],
            "The aliasing the book warns about: with a 64×64 map each texel covers a large patch of floor and the shadow's edge is a staircase.",
            Keys: ShadowMapKeys),
        new("planar-reflection", "1.11.11", "Reflections", "Stencilled planar mirror", () => new PlanarReflection(), [0, 60],
            "The world drawn mirrored by Scale(1,-1,1) with the front face flipped, the light mirrored and a clip plane at the mirror, only where the mirror's stencil is 1; then the glass at 30% and the world itself.",
            Keys: "S stencil on/off, C clip plane on/off",
            MustDiffer: [new(60, "planar-reflection-unclipped", 60, "without the stencil and the clip plane the upside-down world shows outside the mirror and the cube under it comes through", MinFraction: 0.05)], NeedsStencil: true),
        new("planar-reflection-unclipped", "1.11.11", "Reflections", "The mirror without stencil or clip plane", () => new PlanarReflection(useStencil: false, useClipPlane: false), [60],
            "The same mirror without the stencil test and the clip plane: the upside-down head hangs below the slab, and the yellow cube under the mirror is reflected up through it.",
            Keys: "S stencil on/off, C clip plane on/off", NeedsStencil: true),
        new("cube-map", "1.11.12", "Cube Mapped Reflections", "Dynamic cube map", () => new CubeMapReflections(), [0, 90],
            "Six 90° views from the ball's centre copied into a cube map every frame (CopyTexSubImage2D), then the ball drawn with ReflectionMap TexGen: it mirrors the coloured cubes on each side as the ring turns."),
        new("cube-map-sky", "1.11.12", "Cube Mapped Reflections", "Static sky cube map", () => new CubeMapReflections(dynamic: false), [0],
            "The simpler case: six sky pictures loaded once (clouds, a sun, a checked ground and each face's name in red), drawn as a sky box and reflected in the ball with the same ReflectionMap TexGen: behind the ball the sky box reads −Z, the ball shows +Z (reversed, as in any mirror) below its centre, ±X at its sides and +Y above, and the sun behind the camera."),
        new("motion-blur", "1.11.14", "Motion Blur", "The accumulation buffer, 6 frames", () => new MotionBlur(), [0, 20],
            "The scene at the times of the last 6 frames, four pictures a frame, averaged with GL.Accum(Load/Accum, 1/24) and GL.Accum(Return, 1): the fast ball is an even smear along its path (one picture a frame would strobe into six discs), the still head stays sharp.",
            Keys: MotionBlurKeys,
            MustDiffer: [new(20, "motion-blur-none", 20, "six frames averaged smear the ball; one frame is sharp", MinFraction: 0.2)]),
        new("motion-blur-none", "1.11.14", "Motion Blur", "No blur", () => new MotionBlur(frames: 1), [20],
            "The same frame drawn once: the ball is a sharp disc.",
            Keys: MotionBlurKeys),
        new("motion-blur-trail", "1.11.14", "Motion Blur", "The previous frame at 80%", () => new MotionBlur(mode: MotionBlurMode.PreviousFrame), [20],
            "The cheap alternative: the last frame copied to a texture and drawn at 80%, the next frame drawn over it, so the ball is solid where it is and older positions fade by 0.8 a frame into a long comet tail.",
            Keys: MotionBlurKeys,
            MustDiffer: [new(20, "motion-blur", 20, "the 80% feedback trail is longer and fades, the accumulated blur is even", MinFraction: 0.1)]),
    ];

    const string MotionBlurKeys = "3-8 frames blended, 1 no blur, T previous frame at 80% on/off";

    const string ShadowMapKeys = "O polygon offset on/off, R map size 512/128/64";
}
