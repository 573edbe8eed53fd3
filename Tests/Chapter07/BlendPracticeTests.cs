using GameApplication.Chapters.C07_BlendingAndFog;
using Math_Implementation;
using Tests.Chapter08;
using Tests.Support;

namespace Tests.Chapter07;

/// <summary>1.7.1.1-1.7.1.2 the blend practice: its pictures against the projected sphere positions, blended far to
/// near and in the wrong order.</summary>
[TestOf(typeof(BlendPractice))]
public sealed class BlendPracticeTests
{
    static Matrix4 PracticeView => Matrix4.LookAt(BlendPractice.Eye, new Vector3(0, 0, 0), new Vector3(0, 1, 0));

    [Test]
    public void SphereCentresProjectWhereTheSpecMeasuredThem()
    {
        // Positions measured at the book's 800x600 (1.7.1), halved for the 400x300 probe renders.
        var red = Projector.ToPixel(BlendPractice.RedCenter, PracticeView);
        var blue = Projector.ToPixel(BlendPractice.BlueCenter, PracticeView);
        var green = Projector.ToPixel(BlendPractice.GreenCenter, PracticeView);
        Assert.That(red.X, Is.EqualTo(200).Within(1.5)); Assert.That(red.Y, Is.EqualTo(76).Within(1.5));
        Assert.That(blue.X, Is.EqualTo(171).Within(1.5)); Assert.That(blue.Y, Is.EqualTo(106).Within(1.5));
        Assert.That(green.X, Is.EqualTo(200).Within(1.5)); Assert.That(green.Y, Is.EqualTo(103).Within(1.5));
        Assert.That(blue.X, Is.LessThan(red.X), "world +X is screen-left from this camera");
    }

    /// <summary>The top of a sphere's silhouette seen from the eye: where a tangent ray from the eye touches it.</summary>
    static Vector3 TopTangent(Vector3 center, float radius)
    {
        Vector3 toCenter = center - BlendPractice.Eye;
        float d = toCenter.Length;
        Vector3 u = toCenter / d;
        Vector3 up = new(0, 1, 0);
        Vector3 v = Vector3.Normalize(up - u * Vector3.Dot(up, u));
        float sin = radius / d, cos = MathF.Sqrt(1 - sin * sin);
        return BlendPractice.Eye + (u * cos + v * sin) * (d * cos);
    }

    [Test]
    public void OpaqueSpheresAreWhereTheMathsPutsThem()
    {
        var image = TestRender.Frame("blend-practice-opaque", 0);
        var (rx, ry) = Projector.ToPixelIndex(BlendPractice.RedCenter, PracticeView);
        var red = image[rx, ry + 10];
        Assert.That(red.R > 100 && red.G < 40 && red.B < 40, Is.True, $"red sphere below its centre, got {red}");
        var (tx, ty) = Projector.ToPixelIndex(TopTangent(BlendPractice.RedCenter, 1f), PracticeView);
        Assert.That(tx, Is.EqualTo(rx));
        Pixels.AssertColor(image, tx, ty - 2, Pixels.CadetBlue, 0, "sky just above the red sphere's silhouette");
        Assert.That(image[tx, ty + 2].R, Is.GreaterThan(100), "red just below the silhouette's top");
        var (bx, by) = (160, 118); // inside blue's disc, outside red's and green's
        Assert.That(Math.Sqrt(Math.Pow(bx - Projector.ToPixel(BlendPractice.BlueCenter, PracticeView).X, 2) +
            Math.Pow(by - Projector.ToPixel(BlendPractice.BlueCenter, PracticeView).Y, 2)),
            Is.LessThan(Projector.RadiusInPixels(1f, Vector3.Distance(BlendPractice.Eye, BlendPractice.BlueCenter)) - 4));
        var blue = image[bx, by];
        Assert.That(blue.B > 80 && blue.R < 20 && blue.G < 20, Is.True, $"opaque blue, got {blue}");
    }

    [Test]
    public void BlendedBlueShowsWhatIsBehindIt()
    {
        var opaque = TestRender.Frame("blend-practice-opaque", 0);
        var blended = TestRender.Frame("blend-practice-blended", 0);
        var o = opaque[160, 118];
        var b = blended[160, 118];
        // 25% blue: most of the colour is the floor or sky behind, so red and green come back and blue drops.
        Assert.That(b.R, Is.GreaterThan(o.R + 40), $"opaque {o}, blended {b}");
        Assert.That(b.G, Is.GreaterThan(o.G + 40), $"opaque {o}, blended {b}");
    }

    [Test]
    public void InTheRightOrderGreenShowsThroughRedAndInTheWrongOrderItDoesNot()
    {
        var blended = TestRender.Frame("blend-practice-blended", 0);
        var messed = TestRender.Frame("blend-practice-messed-up", 0);
        // (200, 100) is inside red's disc (centre 76, radius 32) and green's (centre 103, radius 26).
        var b = blended[200, 100];
        var m = messed[200, 100];
        // Blended: half red, half the green sphere behind (no blue). Messed up: green failed the depth test,
        // so red is mixed with the sky, whose blue comes through.
        Assert.That(m.B, Is.GreaterThan(b.B + 50), $"blended {b}, messed up {m}");
        Assert.That(b.G, Is.GreaterThan(60), $"green shows through red: {b}");
        Assert.That(b.R, Is.GreaterThan(25), $"red (dim on its lower half) still tints it: {b}");
        // Green itself (opaque) is drawn identically where nothing covers it.
        Assert.That(blended[215, 125], Is.EqualTo(messed[215, 125]));
    }
}
