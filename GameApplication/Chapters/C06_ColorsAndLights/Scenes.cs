using GameFramework;

namespace GameApplication.Chapters.C06_ColorsAndLights;

public static class Scenes
{
    const string Exercises = "Programming Exercises";
    const string Directional = "Directional Light";
    const string Point = "Point Light";
    const string Spot = "Spot Light";

    public static IEnumerable<SceneInfo> All =>
    [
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
        new("point-light", "1.6.5.2", Point, "The point light", () => new PointLightScene(PointLightStep.CubeLit), [0, 180],
            "Exercise: one yellow point light at (0.5,1,0.5) set after the view, black ambient, a floor subdivided 4 times: a yellow pool, the cube's +X face dim yellow.",
            IsExercise: true),
        new("point-attenuation-neutral", "1.6.5.2", Point, "Attenuation (0.25, 0.25, 0)", () => new PointLightScene(PointLightStep.CubeLit, [0.25f, 0.25f, 0.0f]), [0],
            "Attenuation 1/(0.25+0.25d): twice as bright at d=1, the same at d=3: the pool barely changes, its centre a bit brighter."),
        new("point-attenuation-dim", "1.6.5.2", Point, "Attenuation (0.25, 0.25, 0.25)", () => new PointLightScene(PointLightStep.CubeLit, [0.25f, 0.25f, 0.25f]), [0],
            "Adding a quadratic term: about the same reach, much dimmer (1.33 at d=1, 0.31 at d=3)."),
        new("point-attenuation-huge", "1.6.5.2", Point, "Attenuation (0.01, 0.1, 0)", () => new PointLightScene(PointLightStep.CubeLit, [0.01f, 0.1f, 0.0f]), [0],
            "Factors near 0 make a huge light: about 9× at d=1, 2× at d=5, a large saturated yellow area."),
        new("local-light-attached", "1.6.5.2", Point, "Local light", () => new LocalLightSample(orbit: false), [0],
            "A blue Light1 positioned inside the sphere's matrices, at sphere-local (-2,0,-2), enabled only for the sphere; blue over yellow makes white."),
        new("local-light-orbit", "1.6.5.2", Point, "Local light orbiting the sphere", () => new LocalLightSample(), [0, 40, 120],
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
    ];
}
