using GameApplication.Chapters.C07_BlendingAndFog;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Chapter08;
using Tests.Support;

namespace Tests.Chapter07;

/// <summary>1.7.1 blending against a CPU reference of the transparency function, and the blend practice's pictures against projected sphere positions.</summary>
[TestFixture]
public sealed class BlendingTests
{
    /// <summary>SrcAlpha, OneMinusSrcAlpha on one channel (0..255).</summary>
    static double Over(double src, double dst, double alpha) => src * alpha + dst * (1 - alpha);

    static (int, int, int) Over((int R, int G, int B) src, (int R, int G, int B) dst, double alpha) =>
        ((int)Math.Round(Over(src.R, dst.R, alpha)), (int)Math.Round(Over(src.G, dst.G, alpha)), (int)Math.Round(Over(src.B, dst.B, alpha)));

    [Test]
    public void TheBooksWorkedExampleGivesHalfRedHalfBlue()
    {
        // dst red (1,0,0), src blue at 50%: src·0.5 + dst·(1 − 0.5) = (0.5, 0, 0.5).
        Assert.That(Over(0, 1, 0.5), Is.EqualTo(0.5));
        Assert.That(Over(0, 0, 0.5), Is.EqualTo(0));
        Assert.That(Over(1, 0, 0.5), Is.EqualTo(0.5));
    }

    static (int X, int Y) Ndc(float x, float y) => TestRender.NdcToPixel(x, y);

    [Test]
    public void BlendBasicsMatchesTheCpuReference()
    {
        var image = TestRender.Frame("blend-basics", 0);
        var red = (255, 0, 0);
        var blue = (0, 0, 255);
        var (ox, oy) = Ndc(-0.375f, 0.025f); // inside both squares
        Pixels.AssertColor(image, ox, oy, Over(blue, red, 0.5), 1, "50% blue over red");
        var (rx, ry) = Ndc(-0.8f, 0.5f);
        Pixels.AssertColor(image, rx, ry, red, 0, "red alone");
        var (bx, by) = Ndc(-0.3f, -0.45f);
        Pixels.AssertColor(image, bx, by, Over(blue, Pixels.CadetBlue, 0.5), 1, "50% blue over the clear colour");

        for (int i = 0; i < BlendBasics.Alphas.Length; i++)
        {
            float x = 0.25f + i * 0.14f + 0.07f;
            double a = BlendBasics.Alphas[i];
            var (px, py) = Ndc(x, 0f);
            Pixels.AssertColor(image, px, py, Over(blue, red, a), 1, $"alpha {a} over the red bar");
            var (qx, qy) = Ndc(x, 0.3f);
            Pixels.AssertColor(image, qx, qy, Over(blue, Pixels.CadetBlue, a), 1, $"alpha {a} over the background");
        }
    }

    [Test]
    public void FrameBufferAlphaDoesNotStayOne()
    {
        // Erratum: dst alpha becomes As·As + Ad·(1 − As) = 0.25 + 0.5 = 0.75 after one 50% layer over alpha 1.
        var image = TestRender.Frame("blend-basics", 0, keepAlpha: true);
        var (ox, oy) = Ndc(-0.375f, 0.025f);
        Assert.That((int)image[ox, oy].A, Is.EqualTo(191).Within(1));
        var (rx, ry) = Ndc(-0.8f, 0.5f);
        Assert.That((int)image[rx, ry].A, Is.EqualTo(255));
    }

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
    /// <summary>
    /// 1.7.1.3 intersecting alpha. A point on the green plane's far half (z &gt; 0) is seen through the blue
    /// plane's near half, a point on the blue plane's far half (x &lt; 0) through the green's near half. Drawn
    /// whole, the first plane's depth hides the second's far half: blue first loses the green behind blue,
    /// green first the blue behind green. Split and drawn far to near, both show through — the colour the
    /// transparency function gives, layer over layer.
    /// </summary>
    [Test]
    public void IntersectingPlanesNoWholeOrderIsRightSplittingIs()
    {
        var view = Matrix4.LookAt(IntersectingAlpha.Eye, IntersectingAlpha.Target, new Vector3(0, 1, 0));
        var blueFirst = TestRender.Frame("blend-intersecting", 0);
        var greenFirst = TestRender.Frame("blend-intersecting-green-first", 0);
        var split = TestRender.Frame("blend-intersecting-split", 0);

        var (gx, gy) = Projector.ToPixelIndex(new Vector3(0f, 1.3f, 0.8f), view); // green, far half
        var (bx, by) = Projector.ToPixelIndex(new Vector3(-0.8f, 1.3f, 0f), view); // blue, far half
        TestContext.Out.WriteLine($"green behind blue at ({gx},{gy}): blue first {blueFirst[gx, gy]}, green first {greenFirst[gx, gy]}, split {split[gx, gy]}");
        TestContext.Out.WriteLine($"blue behind green at ({bx},{by}): blue first {blueFirst[bx, by]}, green first {greenFirst[bx, by]}, split {split[bx, by]}");

        // Behind the green plane's far half lies only the floor or the sky: the correct colour is green over
        // that, then blue over the result (and the reverse at the other point).
        (int, int, int) Layered((int R, int G, int B) background, (int, int, int) far, (int, int, int) near) =>
            Over(near, Over(far, background, 0.5), 0.5);
        var green = (0, 255, 0);
        var blue = (0, 0, 255);
        var gBack = Unblend(blueFirst[gx, gy], blue);
        var bBack = Unblend(greenFirst[bx, by], green);
        Pixels.AssertColor(split, gx, gy, Layered(gBack, green, blue), 2, "split: the green far half shows through the blue");
        Pixels.AssertColor(split, bx, by, Layered(bBack, blue, green), 2, "split: the blue far half shows through the green");
        Pixels.AssertColor(greenFirst, gx, gy, Layered(gBack, green, blue), 2, "green first: right where green is behind blue");
        Pixels.AssertColor(blueFirst, bx, by, Layered(bBack, blue, green), 2, "blue first: right where blue is behind green");
        Assert.That(split[gx, gy].G - blueFirst[gx, gy].G, Is.GreaterThan(20), "blue first hides the green behind the blue");
        Assert.That(split[bx, by].B - greenFirst[bx, by].B, Is.GreaterThan(20), "green first hides the blue behind the green");
    }

    /// <summary>The background under a single 50% layer of <paramref name="layer"/>: dst = 2·result − src.</summary>
    static (int, int, int) Unblend((byte R, byte G, byte B, byte A) pixel, (int R, int G, int B) layer) =>
        (Math.Clamp(2 * pixel.R - layer.R, 0, 255), Math.Clamp(2 * pixel.G - layer.G, 0, 255), Math.Clamp(2 * pixel.B - layer.B, 0, 255));
}
