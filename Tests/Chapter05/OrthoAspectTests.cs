using GameApplication.Chapters.C05_Transformations;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.7 the ortho-aspect exercise: GL.Ortho(-10, 10, -10, 10, -100, 100) with and without width / height.</summary>
[TestOf(typeof(OrthoAspect))]
public class OrthoAspectTests
{
    // The box demo's cube, grown by the tighter box, covers the origin, Y and Z.
    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("ortho-aspect", 0, AxesProbe.OrthoAspectBox, "X");

    static (int Width, int Height) Extent(RgbaImage image, (int R, int G, int B) colour)
    {
        int x0 = int.MaxValue, x1 = -1, y0 = int.MaxValue, y1 = -1;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (Pixels.AnyNear(image, x, y, 0, colour))
                {
                    x0 = Math.Min(x0, x); x1 = Math.Max(x1, x); y0 = Math.Min(y0, y); y1 = Math.Max(y1, y);
                }
        return (x1 - x0 + 1, y1 - y0 + 1);
    }

    [Test]
    public void OrthoWithoutTheAspectStretchesByTheWindowShape()
    {
        var corrected = TestRender.Frame("ortho-aspect", 0);
        var stretched = TestRender.Frame("ortho-aspect", 30);
        float aspect = (float)W / H;
        var pv = Matrix4.Ortho(-10 * aspect, 10 * aspect, -10, 10, -100, 100) * LookAtView;
        AssertAt(corrected, pv, new Vector3(0, 1, 0), Red, "top of the cube");
        var (w0, h0) = Extent(corrected, Red);
        var (w1, h1) = Extent(stretched, Red);
        Assert.That(h1, Is.EqualTo(h0).Within(1), "same height");
        Assert.That((float)w1 / w0, Is.EqualTo(aspect).Within(0.05f), "wider by width / height");
        // With the aspect, the cube seen along its diagonal is as wide as 2·sqrt(2) units: 2.83 / 20 of the height.
        Assert.That(w0, Is.EqualTo(2 * MathF.Sqrt(2) / 20 * H).Within(2));
    }
}
