using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.1 Using Colors: alpha without blending, the secondary colour.</summary>
[TestOf(typeof(UsingColors))]
public sealed class UsingColorsTests
{
    [Test]
    public void UsingColorsAlphaWithoutBlendingAndSecondaryColour()
    {
        var image = TestRender.Frame("using-colors", 0, keepAlpha: true);
        var (ox, oy) = TestRender.NdcToPixel(-0.6f, 0f);
        Pixels.AssertColor(image, ox, oy, (255, 128, 0), 1, "Color3 orange over the bar");
        var (ax, ay) = TestRender.NdcToPixel(0f, 0f);
        Pixels.AssertColor(image, ax, ay, (0, 128, 255), 1, "Color4 with alpha 0.25 hides the white bar: no blending");
        Assert.That(image[ax, ay].A, Is.EqualTo(64).Within(1), "the alpha is still written to the frame buffer");
        var (sx, sy) = TestRender.NdcToPixel(0.6f, 0f);
        Pixels.AssertColor(image, sx, sy, (128, 0, 128), 1, "primary (0.5,0,0) + secondary (0,0,0.5)");
    }
}
