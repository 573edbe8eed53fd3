using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.14: along the ball's path (from our maths) the blurred frames hold values between the ball's
/// colour and the sky, where the single frame holds only the sky.</summary>
[TestOf(typeof(MotionBlur))]
public sealed class MotionBlurTests
{
    const int Frame = 20;
    static readonly (int R, int G, int B) Ball = (255, 230, 51);

    static (int X, int Y) BallPixel(int framesAgo)
    {
        Vector3 ball = MotionBlur.BallAt(MotionBlur.SecondsAt(Frame) - framesAgo * MotionBlur.FrameTime);
        var projection = Matrix4.Perspective(60, TestRender.Width / (float)TestRender.Height, 0.1f, 100);
        Vector3 ndc = Matrix4.MultiplyPoint(projection * MotionBlur.View, ball);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    static int Distance(RgbaImage image, (int X, int Y) p, (int R, int G, int B) c)
    {
        var (r, g, b, _) = image[p.X, p.Y];
        return Math.Max(Math.Abs(r - c.R), Math.Max(Math.Abs(g - c.G), Math.Abs(b - c.B)));
    }

    static bool Between(RgbaImage image, (int X, int Y) p) =>
        Distance(image, p, Pixels.CadetBlue) > 15 && Distance(image, p, Ball) > 30;

    [Test]
    public void TheAccumulatedFrameIsPartlyBallWhereTheBallWasFiveFramesAgo()
    {
        var blurred = TestRender.Frame("motion-blur", Frame);
        var sharp = TestRender.Frame("motion-blur-none", Frame);
        Assert.Multiple(() =>
        {
            Pixels.AssertColor(sharp, BallPixel(0).X, BallPixel(0).Y, Ball, 2, "the sharp ball now");
            foreach (int ago in new[] { 5, 4 })
            {
                var p = BallPixel(ago);
                Pixels.AssertColor(sharp, p.X, p.Y, Pixels.CadetBlue, 0, $"one frame: only sky where the ball was {ago} frames ago");
                Assert.That(Between(blurred, p), Is.True, $"six frames: between sky and ball {ago} frames back at {p}, got {blurred[p.X, p.Y]}");
            }
            // The middle of the smear is still a mix, not the ball's full colour: no sub-frame covers it every time.
            var oldest = BallPixel(5);
            Assert.That(Distance(blurred, oldest, Ball), Is.GreaterThan(60), "the oldest position holds a fraction of the ball");
        });
    }

    [Test]
    public void ThePreviousFrameTrailReachesFartherBackThanSixFrames()
    {
        var trail = TestRender.Frame("motion-blur-trail", Frame);
        var blurred = TestRender.Frame("motion-blur", Frame);
        var p = BallPixel(9);
        Assert.Multiple(() =>
        {
            Assert.That(Between(trail, p), Is.True, $"0.8 per frame: nine frames back the ball still shows faintly at {p}, got {trail[p.X, p.Y]}");
            Pixels.AssertColor(blurred, p.X, p.Y, Pixels.CadetBlue, 0, "the six-frame average has nothing nine frames back");
        });
    }

    /// <summary>The new frame is drawn over the faded old one: the ball where it is now is its full colour.</summary>
    [Test]
    public void TheTrailsNewestBallIsSolid()
    {
        var trail = TestRender.Frame("motion-blur-trail", Frame);
        Pixels.AssertColor(trail, BallPixel(0).X, BallPixel(0).Y, Ball, 2, "the ball now, over its trail");
    }

    /// <summary>
    /// With sub-frame pictures the smear has no steps a student sees: along the path from now to five frames back the
    /// coverage of the ball (how far each pixel is from the sky) changes by one picture's share at a time (1/24 of
    /// the ball's contrast, about 7 levels), not by the 1/6 (about 27) at each edge of six discs one frame apart.
    /// </summary>
    [Test]
    public void TheAccumulatedBlurSmearsWithoutDiscs()
    {
        var blurred = TestRender.Frame("motion-blur", Frame);
        var (a, b) = (BallPixel(0), BallPixel(5));
        var coverage = new List<int>();
        for (int i = 0; i <= 40; i++)
        {
            int x = a.X + (b.X - a.X) * i / 40, y = a.Y + (b.Y - a.Y) * i / 40;
            coverage.Add(Distance(blurred, (x, y), Pixels.CadetBlue));
        }
        var steps = coverage.Zip(coverage.Skip(1), (p, q) => Math.Abs(q - p)).Where(d => d > 12).ToList();
        Assert.That(steps, Is.Empty, "coverage along the smear (newest first): " + string.Join(", ", coverage));
    }
}
