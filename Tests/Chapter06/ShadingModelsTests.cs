using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.2 Shading: smooth and flat.</summary>
[TestOf(typeof(ShadingModels))]
public sealed class ShadingModelsTests
{
    static readonly (int, int, int) Blue = (0, 0, 255);

    [Test]
    public void ShadingModelsSmoothBlendsFlatTakesTheLastVertex()
    {
        var image = TestRender.Frame("shading-models", 0);
        // Triangle centroid (0, 1/6) moved by (∓0.5, -0.25), in normalised device coordinates.
        var (lx, ly) = TestRender.NdcToPixel(-0.5f, 1 / 6f - 0.25f);
        var (rx, ry) = TestRender.NdcToPixel(0.5f, 1 / 6f - 0.25f);
        Pixels.AssertColor(image, lx, ly, (85, 85, 85), 3, "smooth: a third of each colour at the centroid");
        Pixels.AssertColor(image, rx, ry, Blue, 0, "flat: blue");
    }
}
