using GameApplication.Chapters.C07_BlendingAndFog;
using Math_Implementation;
using Tests.Chapter08;
using Tests.Support;
using static Tests.Chapter07.Transparency;

namespace Tests.Chapter07;

/// <summary>1.7.1.3 intersecting alpha: no order of the two whole planes is right; split and drawn far to near, both show through.</summary>
[TestOf(typeof(IntersectingAlpha))]
public sealed class IntersectingAlphaTests
{
    /// <summary>
    /// A point on the green plane's far half (z &gt; 0) is seen through the blue plane's near half, a point on the blue
    /// plane's far half (x &lt; 0) through the green's near half. Drawn whole, the first plane's depth hides the
    /// second's far half: blue first loses the green behind blue, green first the blue behind green. Split and drawn
    /// far to near, both show through — the colour the transparency function gives, layer over layer.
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
