using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

public static class Scenes
{
    const string PlanesSection = "1.8.9", PlanesTitle = "Putting it all together";

    /// <summary>S7's cut: the part of the far house behind the near one's transparent corner, about 0.4% of the
    /// 800x600 frame (as small as in the book's Chapter7_tex7.png).</summary>
    const double CutFraction = 0.005; // of the drawn pixels: the cut is a strip of one house (measured 0.8 %)

    static SceneInfo Planes(string id, Func<Game> create, string title, string teaches, bool exercise = false,
        string section = PlanesSection, string sectionTitle = PlanesTitle, LessonDifference[]? mustDiffer = null, Twin? sameAs = null) =>
        new(id, section, sectionTitle, title, create, [0], teaches, IsExercise: exercise, MustDiffer: mustDiffer, SameAs: sameAs);

    public static IEnumerable<SceneInfo> All =>
    [
        new("texture-objects", "1.8.4", "Texture Binding", "Texture objects, binding and deleting", () => new TextureObjects(), [0],
            "LoadGLTexture in Initialize, bind before drawing, DeleteTexture in Shutdown: taxi (Nearest), checkerboard (Linear), the taxi modulated by blue, and a quad with texture 0 bound showing its vertex colour."),
        new("texture-filters", "1.8.6", "Min & Mag Filters", "Nearest, Linear and a mipmapped filter side by side", () => new TextureFilters(), [0],
            "Each panel labelled with its filter. Top, MAG NEAREST and MAG LINEAR: the taxi's cab magnified (square texels vs blur). Bottom, MIN NEAREST, MIN LINEAR and MIN LINEAR MIPMAP LINEAR: the checkerboard minified about 10 texels to a pixel; Nearest and Linear both break it into black-and-white moiré, only the mipmapped filter gives the even grey it averages to. The labels are textured quads from one atlas, magnified with Nearest."),
        Planes("textured-planes-1-grid", () => new TexturedPlanes(), "Textured planes S1: the grid",
            "The solid grid from (-7,5,-7), drawn without depth test: the diamond floor with the axes at the centre."),
        Planes("textured-planes-2-white-quad", () => new TexturedPlanesWhiteQuad(), "Textured planes S2: a white quad",
            "Two triangles on the plane x = 1 facing the camera; Texture2D is on but nothing is bound, so the quad is white."),
        Planes("textured-planes-3-taxi", () => new TexturedPlanesTaxi(), "Textured planes S3: the taxi texture",
            "On your own: load crazy_taxi.png, bind it before GL.Begin and give each vertex a UV so the picture is upright and unmirrored.", exercise: true),
        Planes("textured-planes-4-white-houses", () => new TexturedPlanesWhiteHouses(), "Textured planes S4: two house planes",
            "Two scaled, rotated unit squares, drawn with texturing off; the further one first."),
        Planes("textured-planes-5-houses", () => new TexturedPlanesHouses(), "Textured planes S5: houses from one atlas",
            "On your own: texture both houses from houses.png with normalised atlas UVs; without blending the transparent texels show black.", exercise: true),
        Planes("textured-planes-6-blended", () => new TexturedPlanesBlended(), "Textured planes S6: blending",
            "GL.Blend with SrcAlpha, OneMinusSrcAlpha: the houses' surroundings become transparent."),
        Planes("textured-planes-7-wrong-order", () => new TexturedPlanesWrongOrder(), "Textured planes S7: the wrong order",
            "On your own: draw the nearer house first; its transparent texels still write depth and cut the far house off.", exercise: true,
            mustDiffer: [new(0, "textured-planes-6-blended", 0, "drawn nearest first, the near house's transparent texels cut the far house away", CutFraction)]),
        Planes("textured-planes-8-sorted", () => new TexturedPlanesSorted(), "Textured planes: sorted far to near",
            "The fix for S7 that does not depend on how the code is ordered: S7's list, nearest house first, sorted by distance to the camera every frame and drawn furthest first, gives S6's picture again.",
            mustDiffer: [new(0, "textured-planes-7-wrong-order", 0, "sorting S7's list far to near stops the near house cutting the far one", CutFraction)],
            sameAs: new("textured-planes-6-blended", "sorting S7's nearest-first list draws the houses in S6's order: the sort, not the order of the code, decides")),
        new("mipmap-checkerboard", "1.8.10", "Mip Mapping", "Without and with mipmaps", () => new Mipmapping(), [0],
            "A checkerboard floor receding to the horizon: left without mipmaps (moiré and noise far away), right LinearMipmapLinear with GL.GenerateMipmap (fades smoothly to grey)."),
        Planes("textured-planes-mipmapped", () => new TexturedPlanesMipmapped(), "Textured planes with mipmaps",
            "Follow along: LinearMipmapLinear and GL.GenerateMipmap on the taxi and houses textures, seen from three times the book's distance so that they are minified (from the book's camera mipmaps change nothing visible): the taxi's picture and the huts' stripes stay smooth where Linear alone breaks them into sparkle.", exercise: true,
            section: "1.8.10", sectionTitle: "Mip Mapping",
            mustDiffer: [new(0, "textured-planes-6-blended", 0, "the follow-along is seen from afar, where its textures are minified and mipmaps show (its own fixture compares it with the lesson taken out)")]),
        new("texture-wrap-modes", "1.8.11", "Texture Parameters", "Wrap modes with UVs -2..2", () => new WrapModes(), [0],
            "The taxi with UVs from -2 to 2 under Repeat (4x4 tiles), MirroredRepeat (flipped tiles), ClampToEdge (smeared edges) and ClampToBorder (orange border)."),
        Planes("textured-planes-repeat", () => new TexturedPlanesRepeat(), "Textured planes: repeat the taxi",
            "On your own, on the mipmapped scene: taxi UVs from -2 to 2 with Repeat on S and T tile the picture 4x4; the houses are unchanged.", exercise: true,
            section: "1.8.11", sectionTitle: "Texture Parameters"),
        Planes("textured-planes-ui", () => new TexturedPlanesUI(), "Implementing a simple UI",
            "On your own: RenderWorld, clear depth, pixel-perfect ortho, then the atlas's health bar top-left and Home, Help, FB anchored bottom-right.", exercise: true,
            section: "1.8.12.1", sectionTitle: "Implementing a simple UI"),
        new("sorting-unsorted", "1.8.13", "Sorting Objects", "Transparent objects in tree order", () => new SortingObjects(sorted: false), [0, 120],
            "The scene graph's two passes without sorting: the huts were added front to back, so the nearest is drawn first and its transparent texels write depth that cuts the huts behind it away, from the left (frame 0) and from the front (frame 120)."),
        new("sorting-sorted", "1.8.13", "Sorting Objects", "Transparent objects sorted far to near", () => new SortingObjects(sorted: true), [0, 120],
            "Opaque pass, then the transparent render commands bubble-sorted by distance to the camera (from the inverse view matrix), furthest first: every hut shows through the others' transparent texels.",
            MustDiffer: [new(0, "sorting-unsorted", 0, "sorted far to near, no hut is cut by a nearer one drawn first"),
                         new(120, "sorting-unsorted", 120, "sorted far to near, no hut is cut by a nearer one drawn first", MinFraction: 0.03)]),
    ];
}
