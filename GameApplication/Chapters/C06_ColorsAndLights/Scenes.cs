using GameFramework;

namespace GameApplication.Chapters.C06_ColorsAndLights;

public static class Scenes
{
    const string Exercises = "Programming Exercises";
    const string Directional = "Directional Light";
    const string Point = "Point Light";
    const string Spot = "Spot Light";

    const string Moving = "Moving and Rotating";
    const string TestScene = "Test Scene";
    const string AmbientDiffuse = "Ambient and Diffuse";
    const string Specular = "Specular";
    const string Tracking = "Color Tracking";
    const string Model = "The Lighting Model";

    public static IEnumerable<SceneInfo> All =>
    [
        new("using-colors", "1.6.1", "Using Colors", "Color3, Color4 and secondary colour", () => new UsingColors(), [0],
            "Orange from Color3; Color4 with alpha 0.25 still hides the white bar (no blending); ColorSum adds the secondary (0,0,0.5) to (0.5,0,0): purple."),
        new("shading-models", "1.6.2", "Shading", "Smooth and flat shading", () => new ShadingModels(), [0],
            "One triangle with a colour per vertex: smooth (Gouraud) blends red, green and blue; flat fills it with its last vertex's colour, blue."),
        new("shading-triangle", "1.6.2.1", "On Your Own", "The smooth triangle", () => new ShadingTriangle(), [0],
            "A big right-angled triangle before a camera at (0,0,30): red, green and blue corners blend smoothly; the grid is edge-on."),
        new("shading-triangle-flat", "1.6.2.1", "On Your Own", "The triangle, flat", () => new ShadingTriangle(OpenTK.Graphics.OpenGL.ShadingModel.Flat), [0],
            "Exercise: change the triangle's shading model from smooth to flat. The whole triangle takes its last vertex's colour: pure blue.",
            IsExercise: true),
        new("moving-lights-headlight", "1.6.4.5", Moving, "Perspective light (headlight)", () => new HeadlightScene(), [0, 180],
            "A spot light set at the eye while the modelview is the identity, before the view: it moves with the camera like a headlight, its pool always mid-screen."),
        new("moving-lights-flashlight", "1.6.4.5", Moving, "Dynamic light (flashlight)", () => new FlashlightScene(), [0, 120],
            "A spot light positioned inside a body-arm-flashlight hierarchy: the parents' transforms carry it, and the pool sweeps as the body turns and the arm swings."),
        new("lighting-scene-static", "1.6.5", Exercises, "Test scene (static camera)", () => new StaticLightingScene(), [0],
            "The unlit test scene from (0,5,10): green torus, red sphere, blue cube on a solid grey grid, all flat colours."),
        new("lighting-scene", "1.6.5", Exercises, "Test scene (orbiting camera)", () => new LightingScene(), [0, 90],
            "The unlit test scene with the camera orbiting the origin at 30°/s, 25° up; every light demo starts from it."),

        new("directional-one-light", "1.6.5.1", Directional, "Adding one light", () => new DirectionalOneLight(), [0, 90],
            "A blue directional light set in Initialize (eye space): everything is blue, GL.Color is ignored, the floor stays (10,10,253) as the camera orbits."),
        new("directional-light-direction", "1.6.5.1", Directional, "Light direction", () => new DirectionalLightDirection(), [0],
            "The same light from below: the floor gets only the ambient (10,10,61); undersides are lit; no shadows."),
        new("directional-two-lights", "1.6.5.1", Directional, "Two lights", () => new DirectionalTwoLights(), [0],
            "Blue from above, red from below: tops blue, bottoms red, magenta in between; the red ambient tints the floor (61,10,253)."),
        new("directional-three-lights", "1.6.5.1", Directional, "On your own: a green light", () => new DirectionalThreeLights(), [0],
            "Exercise: add Light2, green, pointing straight left (1,0,0,0). Faces toward the screen's right turn green; the floor only gains green ambient (61,61,253).",
            IsExercise: true),
        new("directional-dynamic", "1.6.5.1", Directional, "Dynamic lights", () => new DirectionalDynamic(), [0, 360, 1080],
            "A still camera; the red light circles vertically and the green horizontally (set after the view: world space). Debug lines at the upper left show their directions."),
        new("directional-independent-broken", "1.6.5.1", Directional, "Independently lit objects (Light1 left purple)", () => new DirectionalIndependent(fixRed: false), [0],
            "Lights enabled per object, Light1 recycled as purple for the cube but not reset: the torus is lit purple instead of red."),
        new("directional-independent", "1.6.5.1", Directional, "Independently lit objects", () => new DirectionalIndependent(), [0, 360],
            "Torus lit only by red, sphere only by green, cube by blue and a static purple, the floor by blue and purple (61,10,255)."),

        new("point-light-initialize", "1.6.5.2", Point, "Position set in Initialize", () => new PointLightScene(PointLightStep.PositionInInitialize), [0],
            "A yellow point light set in Initialize sits one unit above the camera (eye space): the whole scene is lit."),
        new("point-light-render", "1.6.5.2", Point, "Position set in Render", () => new PointLightScene(PointLightStep.PositionInRender), [0],
            "Set after the view the light is at world (0,1,0), but its yellow ambient turns everything mustard."),
        new("point-light-black-ambient", "1.6.5.2", Point, "Black ambient", () => new PointLightScene(PointLightStep.BlackAmbient), [0],
            "Black ambient: the two-triangle floor is nearly black, because its far vertices see the light at a grazing angle."),
        new("point-light-subdivided", "1.6.5.2", Point, "Subdivided floor", () => new PointLightScene(PointLightStep.SubdividedFloor), [0],
            "grid.Render(4): 256 quads give per-vertex lighting enough vertices to show a light pool; the cube, with the light on its face plane, is black."),
        new("point-light", "1.6.5.2", Point, "The point light", () => new PointLightScene(PointLightStep.CubeLit), [0, 180, 540],
            "Exercise: one yellow point light at (0.5,1,0.5) set after the view, black ambient, a floor subdivided 4 times: a yellow pool, the cube's +X face dim yellow.",
            IsExercise: true),
        new("point-attenuation-neutral", "1.6.5.2", Point, "Attenuation (0.25, 0.25, 0)", () => new PointLightScene(PointLightStep.CubeLit, [0.25f, 0.25f, 0.0f]), [0],
            "Attenuation 1/(0.25+0.25d): twice as bright at d=1, the same at d=3: the pool barely changes, its centre a bit brighter."),
        new("point-attenuation-dim", "1.6.5.2", Point, "Attenuation (0.25, 0.25, 0.25)", () => new PointLightScene(PointLightStep.CubeLit, [0.25f, 0.25f, 0.25f]), [0],
            "Adding a quadratic term: about the same reach, much dimmer (1.33 at d=1, 0.31 at d=3)."),
        new("point-attenuation-huge", "1.6.5.2", Point, "Attenuation (0.01, 0.1, 0)", () => new PointLightScene(PointLightStep.CubeLit, [0.01f, 0.1f, 0.0f]), [0],
            "Factors near 0 make a huge light: about 9× at d=1, 2× at d=5, a large saturated yellow area."),
        new("point-attenuation-tuner", "1.6.5.2", Point, "Finding good attenuation (optional tool)", () => new AttenuationTuner(), [0, 60],
            "Hold keys to change the constant, linear and quadratic attenuation and watch the pool; bars in the corner show the three factors. Frame 60 is scripted: constant down to 0.5, linear up to 0.2.",
            Keys: AttenuationTuner.KeyHelp,
            Script: new InputScript().Hold(OpenTK.Input.Key.E, 1, 50).Hold(OpenTK.Input.Key.F, 1, 20)),
        new("local-light-attached", "1.6.5.2", Point, "Local light", () => new LocalLightSample(orbit: false), [0],
            "A blue Light1 positioned inside the sphere's matrices, at sphere-local (-2,0,-2), enabled only for the sphere; blue over yellow makes white."),
        new("local-light-orbit", "1.6.5.2", Point, "Local light orbiting the sphere", () => new LocalLightSample(), [0, 20, 120],
            "LocalLightSample: the blue light circles the sphere at 90°/s with a small unlit blue marker; the sphere is subdivided 5 times."),

        new("spot-light-point", "1.6.5.3", Spot, "Point light at (0, 3, 3)", () => new SpotLightScene(SpotLightStep.PointLight), [0],
            "The spot demo's light before the spot parameters: a yellow point light at (0,3,3) over a floor subdivided 8 times."),
        new("spot-light-cone", "1.6.5.3", Spot, "Cutoff and exponent", () => new SpotLightScene(SpotLightStep.Cone), [0, 360],
            "SpotCutoff 15 (a 30° cone), SpotExponent 5, direction (0,-1,0) set in Initialize (eye space): one soft yellow blob that circles as the camera orbits."),
        new("spot-light-visualiser", "1.6.5.3", Spot, "Visualising the light", () => new SpotLightScene(SpotLightStep.Visualiser), [360],
            "Exercise: draw the light as a small unlit yellow sphere at (0,3,3) and a 1.25-unit line along its direction.",
            IsExercise: true),
        new("spot-light-direction", "1.6.5.3", Spot, "Direction (-2, -1, -3)", () => new SpotLightScene(SpotLightStep.NewDirection), [0, 360],
            "The spot turned to (-2,-1,-3) so it lights geometry other than the floor; the line drifts away from the real beam as the camera turns."),
        new("spot-light-world-direction", "1.6.5.3", Spot, "Direction set after the view", () => new SpotLightScene(SpotLightStep.WorldDirection), [180, 360],
            "The fix for the drift: SpotDirection (0,-1,0) set after the view, like the position, is a world direction: the blob stays under the light at (0,0,3) as the camera orbits."),

        new("material-test-unlit", "1.6.7.1", TestScene, "Material test scene (unlit)", () => new MaterialTestScene(lit: false), [0],
            "Three solid blue spheres at x=-3, 0, 3 seen from (0,5,-7): sphere 1 on the right, sphere 3 on the left."),
        new("material-test", "1.6.7.1", TestScene, "Material test scene (lit)", () => new MaterialTestScene(), [0],
            "A light from (0,1,1) with red ambient, blue diffuse, white specular: each sphere shades from (61,10,214) at the upper front to dark maroon (61,10,10)."),
        new("material-colors", "1.6.7.2", AmbientDiffuse, "MaterialColors", () => new MaterialColors(), [0],
            "Sphere 1 (right) all ambient: flat (255,51,51); sphere 2 all diffuse: shaded blue to black; sphere 3 both white: salmon to magenta."),
        new("material-colors-defaults", "1.6.7.2", AmbientDiffuse, "MaterialColors with the defaults", () => new MaterialColors(defaults: true), [0],
            "Sphere 3 with the material defaults, ambient 0.2 and diffuse 0.8, looks like the test scene's spheres."),
        new("material-specular", "1.6.7.3", Specular, "Shininess 0, 16, 128", () => new MaterialSpecular(), [0],
            "White material specular: shininess 0 makes the whole lit half of sphere 1 white, 16 a broad highlight, 128 a tiny one."),
        new("material-specular-green-light", "1.6.7.3", Specular, "Green specular light", () => new MaterialSpecular(SpecularStep.GreenLight), [0],
            "Exercise, part 1: make the light's specular green. The highlights turn green (sphere 1's lit half green-cyan).",
            IsExercise: true),
        new("material-specular-colour", "1.6.7.3", Specular, "Material specular black, half, white", () => new MaterialSpecular(SpecularStep.GreenLightSpecularColour), [0],
            "Exercise, part 2: shininess 16 on all, material specular black, 0.5 and white: no highlight on the right, half and full green toward the left.",
            IsExercise: true),
        new("color-tracking-ambient-diffuse", "1.6.7.4", Tracking, "Example 1: AmbientAndDiffuse", () => new ColorTrackingDemo(ColorTrackingExample.AmbientAndDiffuse), [0],
            "GL.Color sets ambient and diffuse: under red-ambient, blue-diffuse light the red sphere is flat (255,0,0), the green flat (0,51,0), the blue shaded."),
        new("color-tracking-diffuse", "1.6.7.4", Tracking, "Example 2: Diffuse", () => new ColorTrackingDemo(ColorTrackingExample.DiffuseOnly), [0],
            "Ambient fixed at 0.2 and GL.Color tracking only the diffuse: red and green spheres dark maroon (61,10,10), the blue one shaded blue."),
        new("color-tracking-white-light", "1.6.7.4", Tracking, "Example 3: a white light", () => new ColorTrackingDemo(ColorTrackingExample.WhiteLight), [0],
            "A white light and the colour in the material: red, green and blue spheres shaded from 0.4 to full colour, with white highlights."),

        new("normals-face-vertex", "1.6.8", "Normals", "Face and vertex normals", () => new NormalsDemo(), [0],
            "Face normals from GetNormal's cross product shade each face flat; per-vertex (averaged) normals make the same cube and sphere look soft."),

        new("lighting-model-ambient", "1.6.9", Model, "Global ambient under water", () => new LightingModelDemo(LightModelOption.UnderWaterAmbient), [0],
            "LightModelAmbient (0,0.2,0.3) on the centre and left spheres: their dark sides turn sea-blue; the right one keeps the 0.2 grey default."),
        new("lighting-model-local-viewer", "1.6.9", Model, "Local viewer", () => new LightingModelDemo(LightModelOption.LocalViewer), [0],
            "LightModelLocalViewer on the centre and left spheres: highlights computed toward the real eye, so they shift toward the camera."),
        new("lighting-model-two-side", "1.6.9", Model, "Two-sided lighting", () => new LightingModelDemo(LightModelOption.TwoSide), [0],
            "Spheres cut open at y=1.3: one-sided lighting lights the inside with the outside's normals; two-sided lights it with the back material (orange) and flipped normals."),
        new("lighting-model-separate-specular", "1.6.9", Model, "Separate specular colour", () => new LightingModelDemo(LightModelOption.SeparateSpecular), [0],
            "Checker-textured spheres: with a single colour the texture darkens the highlight; with SeparateSpecularColor it is added after texturing and stays white."),

        new("lighting-review", "1.6.10", "Lighting Review", "Good settings", () => new LightingReview(), [0, 360],
            "The review's starting point: a white light from (1,1,0), ColorMaterial(AmbientAndDiffuse), white specular: green torus, red sphere, blue cube, lit with highlights."),
    ];
}
