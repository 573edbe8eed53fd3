using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C07_BlendingAndFog;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("blend-basics", "1.7.1", "Blending", "Source over destination", () => new BlendBasics(), [0],
            "SrcAlpha, OneMinusSrcAlpha: 50% blue over red gives (0.5, 0, 0.5); blue of alpha 0 to 1 across a red bar."),
        new("blend-practice-opaque", "1.7.1.1", "Challenge", "Blend practice: the lit spheres", () => new BlendPractice(BlendPracticeVersion.Opaque), [0],
            "Challenge: a solid grid and three lit opaque spheres (green far, blue left, red near) from (0,2,-7); then make blue 25% and red 50% transparent.",
            IsExercise: true),
        new("blend-practice-blended", "1.7.1.2", "Solution", "Blend practice: blended", () => new BlendPractice(BlendPracticeVersion.Blended), [0],
            "Blending on, GL.Color4 alphas 1, 0.25, 0.5, drawn far to near: green opaque, blue pale, red translucent over both.",
            IsExercise: true,
            MustDiffer: [new(0, "blend-practice-opaque", 0, "blending: blue and red let what is behind them show", MinFraction: 0.05)]),
        new("blend-practice-messed-up", "1.7.1.2", "Solution", "Blend practice: mess it up", () => new BlendPractice(BlendPracticeVersion.MessedUp), [0],
            "Mess it up: draw red, blue, green. Red blends only with the sky and floor, and its depth cuts blue and green off behind it.",
            IsExercise: true,
            MustDiffer: [new(0, "blend-practice-blended", 0, "drawn near to far, red's depth hides the spheres behind it")]),
        new("blend-intersecting", "1.7.1.3", "Issues", "Intersecting transparent planes", () => new IntersectingAlpha(), [0],
            "Two crossing translucent planes, blue drawn first: its depth hides the green half behind it, which does not show through the blue."),
        new("blend-intersecting-green-first", "1.7.1.3", "Issues", "Intersecting planes, green first", () => new IntersectingAlpha(IntersectingOrder.GreenFirst), [0],
            "The same planes, green drawn first: now the blue half behind the green is hidden instead. No order of the two whole planes is right.",
            MustDiffer: [new(0, "blend-intersecting", 0, "the other order loses the other plane's hidden half", MinFraction: 0.03)]),
        new("blend-intersecting-split", "1.7.1.3", "Issues", "Intersecting planes, split and sorted", () => new IntersectingAlpha(IntersectingOrder.Split), [0],
            "The fix: each plane cut in two where they cross and the four halves drawn far to near: every half shows through the one in front of it.",
            MustDiffer: [new(0, "blend-intersecting", 0, "split and sorted, the green half behind the blue shows through it"),
                new(0, "blend-intersecting-green-first", 0, "split and sorted, the blue half behind the green shows through it", MinFraction: 0.02)]),
        new("fog-linear", "1.7.2", "Fog", "Linear fog", () => new FogScene(FogMode.Linear), [0],
            "FogMode Linear, start 5, end 35, CadetBlue: a row of cubes fades evenly into the sky between 5 and 35 units from the eye."),
        new("fog-exp", "1.7.2", "Fog", "Exponential fog", () => new FogScene(FogMode.Exp), [0],
            "FogMode Exp, density 0.06: f = e^(-0.06 z), fog starts at the eye and thickens ever more slowly.",
            MustDiffer: [new(0, "fog-linear", 0, "exponential fog starts at the eye", MinFraction: 0.1)]),
        new("fog-exp2", "1.7.2", "Fog", "Squared exponential fog", () => new FogScene(FogMode.Exp2), [0],
            "FogMode Exp2, density 0.03: f = e^(-(0.03 z)^2), clearer than linear fog near the camera, then a fast fade; the far cubes that linear fog hides beyond 35 units still show faintly.",
            MustDiffer: [new(0, "fog-linear", 0, "squared exponential fog keeps the near floor clearer and still shows the far cubes", MinFraction: 0.02)]),
    ];
}
