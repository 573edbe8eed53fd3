using GameApplication.Chapters.C08_TextureMapping;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>
/// The textured planes stages against the maths: points of the taxi quad and the house planes are projected
/// with Math_Implementation and the pixel there must show the texel the book's UVs put there.
/// </summary>
[TestFixture]
public sealed class TexturedPlanesTests
{
    static readonly Matrix4 View = TexturedPlanes.View;
    static RgbaImage taxi = null!, houses = null!, atlas = null!;

    [OneTimeSetUp]
    public void ReadAssets()
    {
        taxi = Png.Read(GameFramework.TextureManager.ResolvePath("Assets/crazy_taxi.png"));
        houses = Png.Read(GameFramework.TextureManager.ResolvePath("Assets/houses.png"));
        atlas = Png.Read(GameFramework.TextureManager.ResolvePath("Assets/ui_atlas.png"));
    }

    /// <summary>The taxi quad's point at texture coordinate (u, v): (0,0) is its top-left corner (1, 4, -2).</summary>
    static Vector3 TaxiPoint(float u, float v) => new(1f, 4f - 4f * v, -2f + 4f * u);

    /// <summary>The world point of house 1's plane at local (x, y) in -0.5..0.5, by the scene's transform chain.</summary>
    static Matrix4 House1Model => Matrix4.Translate(TexturedPlanesWhiteHouses.House1Position) * Matrix4.AngleAxis(-130f, 0f, 1f, 0f)
        * Matrix4.Scale(0.57f, 1f, 1f) * Matrix4.Scale(3f);
    static Matrix4 House2Model => Matrix4.Translate(TexturedPlanesWhiteHouses.House2Position) * Matrix4.AngleAxis(-130f, 0f, 1f, 0f)
        * Matrix4.Scale(0.53f, 1f, 1f) * Matrix4.Scale(3f);

    static (int X, int Y) Pixel(Vector3 p, Matrix4? model = null) => Projector.ToPixelIndex(p, View, model: model);

    static void AssertNear(RgbaImage image, (int X, int Y) at, (byte R, byte G, byte B, byte A) texel, int tolerance, string what) =>
        Pixels.AssertColor(image, at.X, at.Y, (texel.R, texel.G, texel.B), tolerance, what);

    [Test]
    public void WhiteQuadCornersAreWhereTheBooksScreenshotHasThem()
    {
        // The corners measured on the book's 800x600 Chapter7_tex2.png (1.8.9, S2), halved: TL (273,105), TR (433,90), BR (428,262), BL (295,316).
        var tl = Projector.ToPixel(TaxiPoint(0, 0), View);
        var tr = Projector.ToPixel(TaxiPoint(1, 0), View);
        var br = Projector.ToPixel(TaxiPoint(1, 1), View);
        var bl = Projector.ToPixel(TaxiPoint(0, 1), View);
        Assert.That(new[] { tl.X, tl.Y, tr.X, tr.Y, br.X, br.Y, bl.X, bl.Y },
            Is.EqualTo(new[] { 136.5f, 52.5f, 216.5f, 45f, 214f, 131f, 147.5f, 158f }).Within(3f));
        var image = TestRender.Frame("textured-planes-2-white-quad", 0);
        Pixels.AssertColor(image, Pixel(TaxiPoint(0.5f, 0.5f)).X, Pixel(TaxiPoint(0.5f, 0.5f)).Y, Pixels.White, 0, "quad centre");
    }

    [TestCase(0.5f, 0.72f, "the yellow cab at the bottom")]
    [TestCase(0.1f, 0.05f, "the sky top left")]
    [TestCase(0.9f, 0.12f, "the fare panel top right")]
    [TestCase(0.5f, 0.1f, "the green arrow top centre")]
    public void TaxiIsUprightAndUnmirroredOnTheQuad(float u, float v, string what)
    {
        var image = TestRender.Frame("textured-planes-3-taxi", 0);
        var texel = taxi[(int)(u * 256), (int)(v * 256)];
        AssertNear(image, Pixel(TaxiPoint(u, v)), texel, 40, what);
    }

    [Test]
    public void TransparentHouseTexelsAreBlackWithoutBlendingAndSeeThroughWithIt()
    {
        // A point near house 1's top-left corner, where houses.png is transparent; the taxi is behind it.
        var local = new Vector3(-0.5f + 12f / 186f, 0.5f - 12f / 326f, 0f);
        Assert.That(houses[12, 12].A, Is.Zero);
        var at = Pixel(local, House1Model);
        var noBlend = TestRender.Frame("textured-planes-5-houses", 0);
        var blended = TestRender.Frame("textured-planes-6-blended", 0);
        var taxiOnly = TestRender.Frame("textured-planes-3-taxi", 0);
        Pixels.AssertColor(noBlend, at.X, at.Y, (0, 0, 0), 0, "S5: alpha 0 texels are (0,0,0)");
        var behind = taxiOnly[at.X, at.Y];
        Pixels.AssertColor(blended, at.X, at.Y, (behind.R, behind.G, behind.B), 1, "S6: the taxi shows through");
        // An opaque texel (the hut's wall, right of house 2's quad) draws the same with and without blending.
        var wall = new Vector3(-0.5f + 150f / 186f, 0.5f - 200f / 326f, 0f);
        var d = Pixel(wall, House1Model);
        Assert.That(InsideQuad(QuadOnScreen(House2Model), d.X, d.Y), Is.False, "the probe is clear of house 2's plane");
        var (r, g, b, _) = noBlend[d.X, d.Y];
        Assert.That(r, Is.GreaterThan(b + 30), $"brown wood: {(r, g, b)}");
        Pixels.AssertColor(blended, d.X, d.Y, (r, g, b), 0, "opaque texels ignore blending");
    }

    /// <summary>The screen corners of a house plane (the unit square under its model matrix).</summary>
    static (float X, float Y)[] QuadOnScreen(Matrix4 model) =>
        new[] { (0.5f, 0.5f), (-0.5f, 0.5f), (-0.5f, -0.5f), (0.5f, -0.5f) }
            .Select(c => Projector.ToPixel(new Vector3(c.Item1, c.Item2, 0f), View, model: model)).ToArray();

    static bool InsideQuad((float X, float Y)[] quad, int x, int y)
    {
        bool inside = false;
        for (int i = 0, j = quad.Length - 1; i < quad.Length; j = i++)
            if ((quad[i].Y > y + 0.5f) != (quad[j].Y > y + 0.5f) &&
                x + 0.5f < (quad[j].X - quad[i].X) * (y + 0.5f - quad[i].Y) / (quad[j].Y - quad[i].Y) + quad[i].X)
                inside = !inside;
        return inside;
    }

    [Test]
    public void WrongOrderCutsTheFarHouseOnlyInsideTheNearQuadAndSortingRestoresIt()
    {
        var right = TestRender.Frame("textured-planes-6-blended", 0);
        var wrong = TestRender.Frame("textured-planes-7-wrong-order", 0);
        var sorted = TestRender.Frame("textured-planes-8-sorted", 0);
        Assert.That(sorted.SameAs(right), Is.True, "sorting by distance draws house 1 (8.5 away) before house 2 (6.4 away), as S6");
        Assert.That(Vector3.Distance(TexturedPlanes.CameraPosition, TexturedPlanesWhiteHouses.House1Position),
            Is.GreaterThan(Vector3.Distance(TexturedPlanes.CameraPosition, TexturedPlanesWhiteHouses.House2Position)));

        var nearQuad = QuadOnScreen(House2Model);
        int differing = 0, outside = 0;
        for (int y = 0; y < right.Height; y++)
            for (int x = 0; x < right.Width; x++)
                if (right[x, y] != wrong[x, y])
                {
                    differing++;
                    if (!InsideQuad(nearQuad, x, y)) outside++;
                }
        Assert.That(differing, Is.GreaterThan(300), "the brown hut loses a visible part");
        Assert.That(outside, Is.LessThanOrEqualTo(differing / 50), "differences lie inside the green hut's quad (edge pixels aside)");
    }

    [Test]
    public void RepeatTilesTheTaxiFourByFour()
    {
        var image = TestRender.Frame("textured-planes-repeat", 0);
        var houseQuads = new[] { House1Model, House2Model }.Select(QuadOnScreen).ToArray();
        int yellow = 0, hidden = 0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
            {
                // Tile (i, j) spans a quarter of the quad; its cab is at (0.33, 0.8) within the tile, left of the TAXI lettering.
                var at = Pixel(TaxiPoint((i + 0.33f) / 4f, (j + 0.8f) / 4f));
                var p = image[at.X, at.Y];
                if (houseQuads.Any(q => InsideQuad(q, at.X, at.Y))) { hidden++; continue; } // a hut plane is in front
                if (p.R > 150 && p.G > 120 && p.B < 110) yellow++;
                else TestContext.Out.WriteLine($"tile ({i},{j}) at {at}: {p}");
            }
        Assert.That(yellow, Is.EqualTo(16 - hidden), "a yellow cab in each tile not behind a hut");
        Assert.That(hidden, Is.LessThanOrEqualTo(8), "most tiles are in the clear");
        var plain = TestRender.Frame("textured-planes-6-blended", 0);
        var corner = Pixel(TaxiPoint(0.33f / 4f, 0.8f / 4f));
        var sky = plain[corner.X, corner.Y];
        Assert.That(sky.B, Is.GreaterThan(sky.R + 60), $"without repeat that point is sky: {sky}");
    }

    [Test]
    public void UiButtonsArePixelExactAtNativeSizeAndFollowTheWindow()
    {
        foreach (var (width, height) in new[] { (400, 300), (800, 600) })
        {
            var image = TestRender.Frame(() => new TexturedPlanesUI(), 0, width, height);
            int top = height - 10 - 92;
            var buttons = new[] { (Left: width - 10 - 92 - 10 - 92 - 10 - 92, X: 16, Y: 104), (Left: width - 10 - 92 - 10 - 92, X: 120, Y: 104), (Left: width - 10 - 92, X: 230, Y: 102) };
            foreach (var b in buttons)
            {
                int checkedTexels = 0;
                for (int y = 0; y < 92; y++)
                    for (int x = 0; x < 92; x++)
                    {
                        var texel = atlas[b.X + x, b.Y + y];
                        if (texel.A != 255) continue;
                        checkedTexels++;
                        var p = image[b.Left + x, top + y];
                        Assert.That(Math.Max(Math.Abs(p.R - texel.R), Math.Max(Math.Abs(p.G - texel.G), Math.Abs(p.B - texel.B))), Is.LessThanOrEqualTo(1),
                            $"{width}x{height}: button from atlas ({b.X},{b.Y}) texel ({x},{y}) at screen ({b.Left + x},{top + y})");
                    }
                Assert.That(checkedTexels, Is.GreaterThan(92 * 92 / 2));
            }
            // The health bar at (10,10)-(220,53): atlas (250, 50), inside the pink bar, lands at 10 + (250-2)·210/421, 10 + (50-2)·43/87.
            Pixels.AssertColor(image, 10 + (int)(248 * 210f / 421f), 10 + (int)(48 * 43f / 87f), (240, 50, 140), 12, "pink health bar");
            Pixels.AssertColor(image, 5, 5, Pixels.CadetBlue, 0, "sky left of and above the health bar");
        }
    }
}
