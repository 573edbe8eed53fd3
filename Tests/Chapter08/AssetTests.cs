using GameFramework.Imaging;
using NUnit.Framework;

namespace Tests.Chapter08;

/// <summary>
/// The committed textures and meshes are exactly what <c>Tools/AssetGen</c> makes, and they keep what the demos rely
/// on: the book's sizes, channels, atlas rectangles and transparent surroundings.
/// </summary>
[TestFixture]
public sealed class AssetTests
{
    static string RepoAssets()
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "OpenGL1X.sln"))) return Path.Combine(dir.FullName, "Assets");
        throw new DirectoryNotFoundException("OpenGL1X.sln not found above " + AppContext.BaseDirectory);
    }

    static RgbaImage Read(string name) => Png.Read(Path.Combine(RepoAssets(), name));

    [Test]
    public void CommittedAssetsAreByteIdenticalToTheGenerator()
    {
        foreach (var (name, bytes) in AssetGen.Assets.All())
            Assert.That(File.ReadAllBytes(Path.Combine(RepoAssets(), name)), Is.EqualTo(bytes),
                $"Assets/{name} differs from the generator: run `dotnet run --project Tools/AssetGen -- Assets`");
    }

    [Test]
    public void GeneratingTwiceGivesTheSameBytes()
    {
        var first = AssetGen.Assets.All();
        var second = AssetGen.Assets.All();
        for (int i = 0; i < first.Count; i++) Assert.That(second[i].Bytes, Is.EqualTo(first[i].Bytes), first[i].Name);
    }

    [TestCase("crazy_taxi.png", 256, 256, 2)]
    [TestCase("houses.png", 512, 512, 6)]
    [TestCase("ui_atlas.png", 512, 512, 6)]
    [TestCase("snow.png", 128, 128, 6)]
    [TestCase("checker.png", 64, 64, 2)]
    [TestCase("filter_labels.png", 128, 128, 2)]
    [TestCase("heightmap.png", 64, 64, 2)]
    [TestCase("terrain_mask.png", 64, 64, 6)]
    [TestCase("bricks_normal.png", 256, 256, 2)]
    [TestCase("ao_floor.png", 128, 128, 2)]
    [TestCase("fire.png", 64, 64, 6)]
    [TestCase("tree.png", 128, 128, 6)]
    public void SizesAndPngColourTypes(string name, int width, int height, int colourType)
    {
        // PNG header: width and height big-endian at 16 and 20, colour type at 25 (2 = RGB, 6 = RGBA).
        var bytes = File.ReadAllBytes(Path.Combine(RepoAssets(), name));
        Assert.That((bytes[16] << 24) | (bytes[17] << 16) | (bytes[18] << 8) | bytes[19], Is.EqualTo(width));
        Assert.That((bytes[20] << 24) | (bytes[21] << 16) | (bytes[22] << 8) | bytes[23], Is.EqualTo(height));
        Assert.That((int)bytes[25], Is.EqualTo(colourType));
    }

    /// <summary>The bounding box of texels with alpha &gt; 0 inside a search area.</summary>
    static (int X, int Y, int W, int H) OpaqueBounds(RgbaImage image, int x0, int y0, int x1, int y1)
    {
        int minX = int.MaxValue, minY = int.MaxValue, maxX = -1, maxY = -1;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++)
                if (image[x, y].A > 0)
                {
                    minX = Math.Min(minX, x); maxX = Math.Max(maxX, x);
                    minY = Math.Min(minY, y); maxY = Math.Max(maxY, y);
                }
        return (minX, minY, maxX - minX + 1, maxY - minY + 1);
    }

    static int CountOpaqueOutside(RgbaImage image, params (int X, int Y, int W, int H)[] rects)
    {
        int count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (image[x, y] != (0, 0, 0, 0) && !rects.Any(r => x >= r.X && x < r.X + r.W && y >= r.Y && y < r.Y + r.H)) count++;
        return count;
    }

    [Test]
    public void HousesFillTheBooksRectanglesOnTransparentBlack()
    {
        var houses = Read("houses.png");
        Assert.That(OpaqueBounds(houses, 0, 0, 256, 512), Is.EqualTo((0, 0, 186, 326)), "House1");
        Assert.That(OpaqueBounds(houses, 256, 0, 512, 512), Is.EqualTo((332, 0, 180, 336)), "House 2");
        Assert.That(CountOpaqueOutside(houses, (0, 0, 186, 326), (332, 0, 180, 336)), Is.Zero, "everything else is (0,0,0,0)");
        // Transparent texels inside the rectangles are black too: that is what tex5 shows without blending.
        Assert.That(houses[2, 2], Is.EqualTo(((byte)0, (byte)0, (byte)0, (byte)0)));
        Assert.That(houses[93, 200].A, Is.EqualTo(255), "the hut's wall is opaque");
    }

    [Test]
    public void UiAtlasElementsFillTheirRectangles()
    {
        var atlas = Read("ui_atlas.png");
        Assert.That(OpaqueBounds(atlas, 0, 0, 512, 100), Is.EqualTo((2, 2, 421, 87)), "Health");
        Assert.That(OpaqueBounds(atlas, 0, 100, 114, 512), Is.EqualTo((16, 104, 92, 92)), "Home");
        Assert.That(OpaqueBounds(atlas, 114, 100, 220, 512), Is.EqualTo((120, 104, 92, 92)), "Help");
        Assert.That(OpaqueBounds(atlas, 220, 100, 512, 512), Is.EqualTo((230, 102, 92, 92)), "FB");
        Assert.That(CountOpaqueOutside(atlas, (2, 2, 421, 87), (16, 104, 92, 92), (120, 104, 92, 92), (230, 102, 92, 92)), Is.Zero);
    }

    [Test]
    public void SnowflakeIsWhiteWithItsShapeInAlpha()
    {
        var snow = Read("snow.png");
        Assert.That(snow[64, 64], Is.EqualTo(((byte)255, (byte)255, (byte)255, (byte)255)), "opaque centre");
        Assert.That(snow[0, 0], Is.EqualTo(((byte)255, (byte)255, (byte)255, (byte)0)), "transparent corner");
        Assert.That(snow[120, 64].A, Is.GreaterThan(0), "an arm reaches toward the right edge");
        Assert.That(snow[100, 100].A, Is.Zero, "nothing on the diagonal away from the centre");
        Assert.That(Enumerable.Range(0, 128 * 128).Any(i => snow.Pixels[4 * i + 3] is > 0 and < 255), Is.True, "soft edges");
    }

    [Test]
    public void TaxiIsUprightAndUnmirrored()
    {
        var taxi = Read("crazy_taxi.png");
        var sky = taxi[20, 5];
        Assert.That(sky.B, Is.GreaterThan(sky.R + 100), "blue sky at the top");
        var cab = taxi[128, 200];
        Assert.That(cab.R > 200 && cab.G > 180 && cab.B < 60, Is.True, $"yellow cab at the bottom centre, got {cab}");
        var panel = taxi[214, 40];
        Assert.That(panel.R < 60 && panel.G < 60, Is.True, "the dark fare panel is on the right");
        Assert.That(taxi[40, 40].B, Is.GreaterThan(150), "no panel on the left");
    }

    [Test]
    public void CheckerHasAWhiteTopLeftSquareOfEightTexels()
    {
        var checker = Read("checker.png");
        Assert.That(checker[0, 0].R, Is.EqualTo(255));
        Assert.That(checker[7, 7].R, Is.EqualTo(255));
        Assert.That(checker[8, 0].R, Is.EqualTo(0));
        Assert.That(checker[0, 8].R, Is.EqualTo(0));
        Assert.That(checker[8, 8].R, Is.EqualTo(255));
    }
}
