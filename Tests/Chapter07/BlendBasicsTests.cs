using GameApplication.Chapters.C07_BlendingAndFog;
using Tests.Support;
using static Tests.Chapter07.Transparency;

namespace Tests.Chapter07;

/// <summary>1.7.1 blending: the squares and the alpha ramp against a CPU reference of the transparency function, and
/// what blending does to the frame buffer's own alpha (an erratum).</summary>
[TestOf(typeof(BlendBasics))]
public sealed class BlendBasicsTests
{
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
}
