using GameApplication.Chapters.C08_TextureMapping;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>
/// The textured planes steps against the maths, shared by their fixtures: points of the taxi quad and the house planes
/// are projected with Math_Implementation, and the pixel there must show the texel the book's UVs put there.
/// </summary>
public static class PlanesProbe
{
    public static readonly Matrix4 View = TexturedPlanes.View;

    public static RgbaImage Asset(string name) => Png.Read(GameFramework.TextureManager.ResolvePath("Assets/" + name));

    static readonly Lazy<RgbaImage> taxi = new(() => Asset("crazy_taxi.png")), houses = new(() => Asset("houses.png")), atlas = new(() => Asset("ui_atlas.png"));
    public static RgbaImage Taxi => taxi.Value;
    public static RgbaImage Houses => houses.Value;
    public static RgbaImage Atlas => atlas.Value;

    /// <summary>The taxi quad's point at texture coordinate (u, v): (0,0) is its top-left corner (1, 4, -2).</summary>
    public static Vector3 TaxiPoint(float u, float v) => new(1f, 4f - 4f * v, -2f + 4f * u);

    /// <summary>The world transform of house 1's plane (local x, y in -0.5..0.5), by the scene's transform chain.</summary>
    public static Matrix4 House1Model => Matrix4.Translate(TexturedPlanesWhiteHouses.House1Position) * Matrix4.AngleAxis(-130f, 0f, 1f, 0f)
        * Matrix4.Scale(0.57f, 1f, 1f) * Matrix4.Scale(3f);
    public static Matrix4 House2Model => Matrix4.Translate(TexturedPlanesWhiteHouses.House2Position) * Matrix4.AngleAxis(-130f, 0f, 1f, 0f)
        * Matrix4.Scale(0.53f, 1f, 1f) * Matrix4.Scale(3f);

    /// <summary>A point of house 1's plane near its top-left corner, where houses.png is transparent; the taxi is behind it.</summary>
    public static readonly Vector3 TransparentCorner = new(-0.5f + 12f / 186f, 0.5f - 12f / 326f, 0f);

    /// <summary>A point of house 1's plane on an opaque texel: the hut's wall, right of house 2's quad.</summary>
    public static readonly Vector3 Wall = new(-0.5f + 150f / 186f, 0.5f - 200f / 326f, 0f);

    public static (int X, int Y) Pixel(Vector3 p, Matrix4? model = null, Matrix4? view = null) => Projector.ToPixelIndex(p, view ?? View, model: model);

    public static void AssertNear(RgbaImage image, (int X, int Y) at, (byte R, byte G, byte B, byte A) texel, int tolerance, string what) =>
        Pixels.AssertColor(image, at.X, at.Y, (texel.R, texel.G, texel.B), tolerance, what);

    /// <summary>The screen corners of a house plane (the unit square under its model matrix).</summary>
    public static (float X, float Y)[] QuadOnScreen(Matrix4 model, Matrix4? view = null) =>
        new[] { (0.5f, 0.5f), (-0.5f, 0.5f), (-0.5f, -0.5f), (0.5f, -0.5f) }
            .Select(c => Projector.ToPixel(new Vector3(c.Item1, c.Item2, 0f), view ?? View, model: model)).ToArray();

    /// <summary>Whether pixel (x, y)'s centre lies inside the screen polygon.</summary>
    public static bool InsideQuad((float X, float Y)[] quad, int x, int y)
    {
        bool inside = false;
        for (int i = 0, j = quad.Length - 1; i < quad.Length; j = i++)
            if ((quad[i].Y > y + 0.5f) != (quad[j].Y > y + 0.5f) &&
                x + 0.5f < (quad[j].X - quad[i].X) * (y + 0.5f - quad[i].Y) / (quad[j].Y - quad[i].Y) + quad[i].X)
                inside = !inside;
        return inside;
    }
}
