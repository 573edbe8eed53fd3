using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameFramework.Imaging;
using GameHosting;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.6 line widths and stipple: the right column is dashed, and state left enabled persists into the next frame.</summary>
[TestOf(typeof(LinesStipple))]
public sealed class LinesStippleTests
{
    [Test]
    public void StippledColumnIsDashedAndTheOtherSolid()
    {
        var image = TestRender.Frame("lines-stipple", 0);
        int row = 150 - 1; // the y = 0 line, width 4.5: rows ~148..151
        Assert.That(Enumerable.Range(30, 120).All(x => Drawn.At(image, x, row)), Is.True, "left line is solid");
        // 0xAAAA, factor 2: 2 px off, 2 px on, repeating.
        var run = Enumerable.Range(230, 120).Select(x => !Drawn.At(image, x, row)).ToList();
        Assert.That(run.Count(b => b), Is.InRange(50, 70), "about half the right line is gaps");
        for (int i = 0; i + 4 < run.Count; i++)
            Assert.That(run[i], Is.EqualTo(run[i + 4]), $"period 4 at col {230 + i}");
    }

    [Test]
    public void StippleLeftEnabledDashesTheLeftColumnFromTheSecondFrame()
    {
        // Two frames in one context: the state the first frame left behind is there for the second.
        var frames = OffscreenHost.Render(() => new LinesStipple(disableStipple: false), [0, 1], 400, 300);
        int row = 149;
        int Gaps(RgbaImage image) => Enumerable.Range(30, 120).Count(x => !Drawn.At(image, x, row));
        Assert.That(Gaps(frames[0].Image), Is.Zero, "first frame: left column solid");
        Assert.That(Gaps(frames[1].Image), Is.InRange(50, 70), "second frame: left column dashed");

        var disabled = OffscreenHost.Render(() => new LinesStipple(), [0, 1], 400, 300);
        Assert.That(Gaps(disabled[1].Image), Is.Zero, "with the Disable the left column stays solid");
    }
}
