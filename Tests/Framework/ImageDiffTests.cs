using GameFramework.Imaging;
using GameHosting.Imaging;

namespace Tests.Framework;

/// <summary>
/// The vectorised <see cref="ImageDiff.Compare"/> against a plain per-pixel loop (the comparison as it was written
/// before it was vectorised), on seeded random images: every count, the worst delta and its position, and the
/// diff image must be the same. The sizes include ones that leave a scalar tail after the SIMD part.
/// </summary>
public class ImageDiffTests
{
    static (int Differing, int Worst, int WorstX, int WorstY, byte[] Diff) Reference(RgbaImage e, RgbaImage a, int tolerance)
    {
        var d = new byte[e.Pixels.Length];
        int differing = 0, worst = 0, worstIndex = 0;
        for (int p = 0; p < e.Width * e.Height; p++)
        {
            int i = p * 4, delta = 0;
            for (int c = 0; c < 4; c++) delta = Math.Max(delta, Math.Abs(e.Pixels[i + c] - a.Pixels[i + c]));
            if (delta > worst) { worst = delta; worstIndex = p; }
            if (delta > tolerance) { differing++; (d[i], d[i + 1], d[i + 2]) = (255, 0, 255); }
            else d[i] = d[i + 1] = d[i + 2] = (byte)((e.Pixels[i] * 30 + e.Pixels[i + 1] * 59 + e.Pixels[i + 2] * 11) / 100 / 3);
            d[i + 3] = 255;
        }
        return (differing, worst, worstIndex % e.Width, worstIndex / e.Width, d);
    }

    static RgbaImage RandomImage(Random random, int w, int h)
    {
        var image = new RgbaImage(w, h);
        random.NextBytes(image.Pixels);
        return image;
    }

    /// <summary>A copy of <paramref name="image"/> with each channel moved by a small random amount (−spread..spread, clamped).</summary>
    static RgbaImage Nudged(Random random, RgbaImage image, int spread)
    {
        var copy = new RgbaImage(image.Width, image.Height, (byte[])image.Pixels.Clone());
        for (int i = 0; i < copy.Pixels.Length; i++)
            if (random.Next(8) == 0) copy.Pixels[i] = (byte)Math.Clamp(copy.Pixels[i] + random.Next(-spread, spread + 1), 0, 255);
        return copy;
    }

    static void AssertSameAsReference(RgbaImage e, RgbaImage a, int tolerance, string what)
    {
        var expected = Reference(e, a, tolerance);
        var result = ImageDiff.Compare(e, a, tolerance);
        Assert.Multiple(() =>
        {
            Assert.That(result.DifferingPixels, Is.EqualTo(expected.Differing), $"{what}: differing pixels");
            Assert.That(result.WorstDelta, Is.EqualTo(expected.Worst), $"{what}: worst delta");
            Assert.That((result.WorstX, result.WorstY), Is.EqualTo((expected.WorstX, expected.WorstY)), $"{what}: first pixel with the worst delta");
            Assert.That(result.TotalPixels, Is.EqualTo(e.Width * e.Height));
            Assert.That(result.DiffImage!.Pixels, Is.EqualTo(expected.Diff), $"{what}: diff image");
        });
    }

    [TestCase(1, 1)]
    [TestCase(3, 5)]
    [TestCase(7, 3)]    // 21 pixels: two 8-pixel vectors and a 5-pixel tail
    [TestCase(17, 1)]
    [TestCase(64, 48)]
    [TestCase(801, 7)]
    public void Random_images_give_the_reference_result(int w, int h)
    {
        var random = new Random(w * 1000 + h);
        for (int round = 0; round < 4; round++)
        {
            var e = RandomImage(random, w, h);
            AssertSameAsReference(e, RandomImage(random, w, h), 2, $"{w}x{h} unrelated, round {round}");
            foreach (int tolerance in new[] { -1, 0, 1, 2, 3, 5, 254, 255, 300 })
                AssertSameAsReference(e, Nudged(random, e, 6), tolerance, $"{w}x{h} nudged, tolerance {tolerance}, round {round}");
        }
    }

    [Test]
    public void A_delta_equal_to_the_tolerance_passes_one_more_fails()
    {
        // Each channel in its own pixel, so the fold of the 4 channel deltas into one is checked for every byte position.
        var e = new RgbaImage(19, 2);
        var a = new RgbaImage(19, 2);
        for (int p = 0; p < 19 * 2; p++) a.Pixels[p * 4 + p % 4] = (byte)(p % 2 == 0 ? 2 : 3);
        var result = ImageDiff.Compare(e, a, channelTolerance: 2);
        Assert.Multiple(() =>
        {
            Assert.That(result.DifferingPixels, Is.EqualTo(19), "the odd pixels, delta 3 > 2");
            Assert.That(result.WorstDelta, Is.EqualTo(3));
            Assert.That((result.WorstX, result.WorstY), Is.EqualTo((1, 0)), "the first pixel with delta 3");
        });
        AssertSameAsReference(e, a, 2, "tolerance boundary");
    }

    [Test]
    public void The_worst_pixel_is_found_in_the_vector_part_and_in_the_tail()
    {
        foreach (int at in new[] { 0, 5, 8, 9, 31, 32, 33, 34 })
        {
            var e = new RgbaImage(35, 1);
            var a = new RgbaImage(35, 1);
            a.Pixels[at * 4 + 3] = 200;           // alpha only: alpha counts too
            a.Pixels[(at + 1) % 35 * 4] = 200;    // an equal delta later must not move the position
            var result = ImageDiff.Compare(e, a, 0);
            Assert.That((result.WorstDelta, result.WorstX), Is.EqualTo((200, Math.Min(at, (at + 1) % 35))), $"worst pixel at {at}");
        }
    }

    [Test]
    public void Different_sizes_are_a_mismatch_without_diff_image()
    {
        var result = ImageDiff.Compare(new RgbaImage(8, 4), new RgbaImage(4, 8));
        Assert.Multiple(() =>
        {
            Assert.That(result.SizeMismatch, Does.Contain("8x4").And.Contain("4x8"));
            Assert.That(result.DiffImage, Is.Null);
            Assert.That(ImageDiff.Passes(result, 1.0), Is.False);
        });
    }

    [Test]
    public void A_passing_frame_allocates_no_diff_image()
    {
        var e = RandomImage(new Random(7), 800, 600);
        var a = new RgbaImage(800, 600, (byte[])e.Pixels.Clone());
        ImageDiff.Compare(e, a); // JIT and first-use allocations out of the count
        // The least of three compares: the runtime may now and then allocate on this thread for itself (seen once
        // in a full parallel run); a diff image built for a passing frame would be in every one of them.
        DiffResult result = null!;
        long allocated = long.MaxValue;
        for (int i = 0; i < 3; i++)
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            result = ImageDiff.Compare(e, a);
            allocated = Math.Min(allocated, GC.GetAllocatedBytesForCurrentThread() - before);
        }
        Assert.That(ImageDiff.Passes(result), Is.True);
        // An 800x600 diff image is 1.92 MB; the result record and its lazy are a few hundred bytes.
        Assert.That(allocated, Is.LessThan(4096), "Compare allocated an image for a frame that passes");
        Assert.That(result.DiffImage!.Width, Is.EqualTo(800), "built when asked for");
    }
}
