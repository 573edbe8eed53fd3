using GameApplication.Chapters.C08_TextureMapping;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter08.PlanesProbe;

namespace Tests.Chapter08;

/// <summary>1.8.9 step S1: the solid grid from (-7, 5, -7), where our matrices put it.</summary>
[TestOf(typeof(TexturedPlanes))]
public sealed class TexturedPlanesTests
{
    [Test]
    public void AxesMeetAtTheScreenCentreAndPointWhereTheViewPutsThem()
    {
        var image = TestRender.Frame("textured-planes-1-grid", 0);
        var origin = Pixel(Vector3.Zero);
        Assert.That(origin, Is.EqualTo((200, 150)), "the camera looks at the origin");
        foreach (var (axis, colour) in new[] { (new Vector3(0.6f, 0, 0), (255, 0, 0)), (new Vector3(0, 0.6f, 0), (0, 255, 0)), (new Vector3(0, 0, 0.6f), (0, 0, 255)) })
        {
            var at = Pixel(axis);
            Assert.That(Pixels.AnyNear(image, at.X, at.Y, 1, colour, 10), Is.True, $"axis {axis} at {at} is {colour}");
        }
    }

    [Test]
    public void TheFloorIsADiamondWithItsFarCornerAtTheTop()
    {
        var image = TestRender.Frame("textured-planes-1-grid", 0);
        var far = Pixel(new Vector3(10f, 0f, 10f));
        Assert.That(far.X, Is.InRange(198, 202), "from (-7,5,-7) the far corner (10,0,10) is straight above the origin");
        var (r, g, b, _) = image[far.X, far.Y + 4];
        Assert.That(r == g && g == b && r is > 90 and < 140, Is.True, $"grey floor just below the far corner: {(r, g, b)}");
        Pixels.AssertColor(image, far.X, far.Y - 4, Pixels.CadetBlue, 0, "sky just above the far corner");
        var red = Pixel(new Vector3(1f, 0f, 0f));
        var blue = Pixel(new Vector3(0f, 0f, 1f));
        Assert.That(red.X < 200 && red.Y < 150 && blue.X > 200 && blue.Y < 150, Is.True, $"+X {red} runs to the upper left, +Z {blue} to the upper right");
    }
}
