using GameApplication.Chapters.C08_TextureMapping;
using GameFramework.Imaging;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.6: the five filter panels, each showing what its filter does, each labelled under it.</summary>
[TestOf(typeof(TextureFilters))]
public sealed class TextureFiltersTests
{
    static HashSet<(byte, byte, byte)> Colours(RgbaImage image, int x0, int y0, int w, int h)
    {
        var set = new HashSet<(byte, byte, byte)>();
        for (int y = y0; y < y0 + h; y++)
            for (int x = x0; x < x0 + w; x++)
            {
                var p = image[x, y];
                set.Add((p.R, p.G, p.B));
            }
        return set;
    }

    /// <summary>The colours inside panel <paramref name="i"/> of a 400x300 frame, 2 pixels in from its edges.</summary>
    static HashSet<(byte, byte, byte)> PanelColours(RgbaImage image, int i)
    {
        var (left, top, width, height) = TextureFilters.Panel(i, image.Width, image.Height);
        return Colours(image, (int)left + 2, (int)top + 2, (int)width - 4, (int)height - 4);
    }

    [Test]
    public void NearestMagnificationShowsOnlyTexelColoursAndLinearBlendsThem()
    {
        var image = TestRender.Frame("texture-filters", 0);
        var texels = Colours(Asset("crazy_taxi.png"), 100, 184, 32, 32);
        Assert.That(PanelColours(image, 0).Except(texels), Is.Empty, "Nearest: every pixel is one texel's colour");
        Assert.That(PanelColours(image, 1).Except(texels).Count(), Is.GreaterThan(50), "Linear: blends between texels");
    }

    /// <summary>The bottom row is minified about 10 texels to a pixel: Nearest shows only texel colours (black and white
    /// moiré), Linear blends 2x2 texels but still aliases, LinearMipmapLinear reads a small level and is an even grey.</summary>
    [Test]
    public void MinifiedNearestAliasesAndMipmappedIsGrey()
    {
        var image = TestRender.Frame("texture-filters", 0);
        var checker = Colours(Asset("checker.png"), 0, 0, 64, 64);
        var nearest = PanelColours(image, 2);
        Assert.That(nearest.Except(checker), Is.Empty, "Nearest: every pixel is one texel's colour");
        Assert.That(nearest.Count, Is.GreaterThan(1), "Nearest: both colours of the checker");
        static int Spread(HashSet<(byte, byte, byte)> colours) => colours.Max(c => c.Item1) - colours.Min(c => c.Item1);
        var linear = PanelColours(image, 3);
        Assert.That(linear.Except(checker), Is.Not.Empty, "Linear: blends between texels");
        Assert.That(Spread(linear), Is.GreaterThan(128), "Linear: still black-and-white moiré");
        int spread = Spread(PanelColours(image, 4));
        Assert.That(spread, Is.LessThan(64), $"LinearMipmapLinear: an even grey, but the reds span {spread} levels");
    }

    [Test]
    public void LabelsNameTheFiltersInThePanelsOrder()
    {
        Assert.That(AssetGen.Assets.FilterLabelLines.Select(lines => string.Join(" ", lines)),
            Is.EqualTo(new[] { "MAG NEAREST", "MAG LINEAR", "MIN NEAREST", "MIN LINEAR", "MIN LINEAR MIPMAP LINEAR" }));
    }

    /// <summary>At the book's 800x600 every label is its own cell of filter_labels.png, 2x2 pixels a texel (Nearest), centred
    /// under its own panel, with the sky around it.</summary>
    [Test]
    public void EachLabelIsItsAtlasCellUnderItsPanel()
    {
        var image = TestRender.Frame("texture-filters", 0, TestRender.GoldenWidth, TestRender.GoldenHeight);
        var atlas = Asset("filter_labels.png");
        var problems = new List<string>();
        for (int i = 0; i < 5; i++)
        {
            var panel = TextureFilters.Panel(i, image.Width, image.Height);
            var (left, top, width, height) = TextureFilters.Label(i, image.Width, image.Height);
            Assert.That((width, height), Is.EqualTo((2f * AssetGen.Assets.LabelCellWidth, 2f * AssetGen.Assets.LabelCellHeight)), $"label {i}: 2 pixels a texel");
            Assert.That(left + width / 2, Is.EqualTo(panel.Left + panel.Width / 2).Within(1f), $"label {i} is centred under its panel");
            Assert.That(top - (panel.Top + panel.Height), Is.InRange(2f, 6f), $"label {i} is just under its panel");
            for (int j = 0; j < 5; j++)
            {
                var other = TextureFilters.Panel(j, image.Width, image.Height);
                bool overlaps = left < other.Left + other.Width && other.Left < left + width && top < other.Top + other.Height && other.Top < top + height;
                Assert.That(overlaps, Is.False, $"label {i} covers no part of panel {j}");
            }
            int x0 = (int)left, y0 = (int)top, wrong = 0;
            for (int y = 0; y < (int)height; y++)
                for (int x = 0; x < (int)width; x++)
                {
                    var texel = atlas[x / 2, AssetGen.Assets.LabelCellPitch * i + y / 2];
                    var p = image[x0 + x, y0 + y];
                    if ((p.R, p.G, p.B) != (texel.R, texel.G, texel.B)) wrong++;
                }
            if (wrong > 0) problems.Add($"label {i} at ({x0},{y0}): {wrong} pixels are not its cell's texels");
            Pixels.AssertColor(image, x0 - 1, y0 + 21, Pixels.CadetBlue, 0, $"sky left of label {i}");
            Pixels.AssertColor(image, x0 + (int)width, y0 + 21, Pixels.CadetBlue, 0, $"sky right of label {i}");
            Pixels.AssertColor(image, x0 + 79, y0 + (int)height, Pixels.CadetBlue, 0, $"sky under label {i}");
        }
        Assert.That(problems, Is.Empty, string.Join(Environment.NewLine, problems));
    }
}
