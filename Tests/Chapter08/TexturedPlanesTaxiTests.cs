using GameApplication.Chapters.C08_TextureMapping;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S3: the taxi on the quad, upright and unmirrored by the book's UVs.</summary>
[TestOf(typeof(TexturedPlanesTaxi))]
public sealed class TexturedPlanesTaxiTests
{
    [TestCase(0.5f, 0.72f, "the yellow cab at the bottom")]
    [TestCase(0.1f, 0.05f, "the sky top left")]
    [TestCase(0.9f, 0.12f, "the fare panel top right")]
    [TestCase(0.5f, 0.1f, "the green arrow top centre")]
    public void TaxiIsUprightAndUnmirroredOnTheQuad(float u, float v, string what)
    {
        var image = TestRender.Frame("textured-planes-3-taxi", 0);
        var texel = Taxi[(int)(u * 256), (int)(v * 256)];
        AssertNear(image, Pixel(TaxiPoint(u, v)), texel, 40, what);
    }
}
