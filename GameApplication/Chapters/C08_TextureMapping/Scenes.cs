using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

public static class Scenes
{
    const string PlanesSection = "1.8.9", PlanesTitle = "Putting it all together";

    static SceneInfo Planes(string id, TexturedPlanesStage stage, string title, string teaches, bool exercise = false,
        string section = PlanesSection, string sectionTitle = PlanesTitle) =>
        new(id, section, sectionTitle, title, () => new TexturedPlanes(stage), [0], teaches, IsExercise: exercise);

    public static IEnumerable<SceneInfo> All =>
    [
        Planes("textured-planes-1-grid", TexturedPlanesStage.Grid, "Textured planes S1: the grid",
            "The solid grid from (-7,5,-7), drawn without depth test: the diamond floor with the axes at the centre."),
        Planes("textured-planes-2-white-quad", TexturedPlanesStage.WhiteQuad, "Textured planes S2: a white quad",
            "Two triangles on the plane x = 1 facing the camera; Texture2D is on but nothing is bound, so the quad is white."),
        Planes("textured-planes-3-taxi", TexturedPlanesStage.Taxi, "Textured planes S3: the taxi texture",
            "On your own: load crazy_taxi.png, bind it before GL.Begin and give each vertex a UV so the picture is upright and unmirrored.", exercise: true),
        Planes("textured-planes-4-white-houses", TexturedPlanesStage.WhiteHouses, "Textured planes S4: two house planes",
            "Two scaled, rotated unit squares, drawn with texturing off; the further one first."),
        Planes("textured-planes-5-houses", TexturedPlanesStage.TexturedHouses, "Textured planes S5: houses from one atlas",
            "On your own: texture both houses from houses.png with normalised atlas UVs; without blending the transparent texels show black.", exercise: true),
        Planes("textured-planes-6-blended", TexturedPlanesStage.Blended, "Textured planes S6: blending",
            "GL.Blend with SrcAlpha, OneMinusSrcAlpha: the houses' surroundings become transparent."),
        Planes("textured-planes-7-wrong-order", TexturedPlanesStage.WrongOrder, "Textured planes S7: the wrong order",
            "On your own: draw the nearer house first; its transparent texels still write depth and cut the far house off.", exercise: true),
        Planes("textured-planes-8-sorted", TexturedPlanesStage.Sorted, "Textured planes: sorted far to near",
            "The fix for S7 for any camera: sort the transparent houses by distance to the camera and draw the furthest first."),
        Planes("textured-planes-mipmapped", TexturedPlanesStage.Mipmapped, "Textured planes with mipmaps",
            "Follow along: LinearMipmapLinear and GL.GenerateMipmap on the taxi and houses textures.", exercise: true,
            section: "1.8.10", sectionTitle: "Mip Mapping"),
        Planes("textured-planes-repeat", TexturedPlanesStage.Repeat, "Textured planes: repeat the taxi",
            "On your own: taxi UVs from -2 to 2 with Repeat on S and T tile the picture 4x4; the houses are unchanged.", exercise: true,
            section: "1.8.11", sectionTitle: "Texture Parameters"),
        Planes("textured-planes-ui", TexturedPlanesStage.UI, "Implementing a simple UI",
            "On your own: RenderWorld, clear depth, pixel-perfect ortho, then the atlas's health bar top-left and Home, Help, FB anchored bottom-right.", exercise: true,
            section: "1.8.12.1", sectionTitle: "Implementing a simple UI"),
    ];
}
