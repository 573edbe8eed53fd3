using GameApplication.Chapters.C08_TextureMapping;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter08;

/// <summary>1.8.10: the receding checkerboard floor without and with mipmaps, side by side.</summary>
[TestOf(typeof(Mipmapping))]
public sealed class MipmappingTests
{
    [Test]
    public void MipmapsCalmTheDistantFloor()
    {
        var image = TestRender.Frame("mipmap-checkerboard", 0);
        // The band of floor between 40 and 120 units away, rows computed for a 200x300 half viewport.
        var view = Matrix4.LookAt(new Vector3(0f, 1.5f, 1f), new Vector3(0f, 0f, -12f), new Vector3(0f, 1f, 0f));
        int rowNear = Projector.ToPixelIndex(new Vector3(0, 0, -40f), view, 200, 300).Y;
        int rowFar = Projector.ToPixelIndex(new Vector3(0, 0, -120f), view, 200, 300).Y;
        Assert.That(rowNear - rowFar, Is.GreaterThan(3), $"band rows {rowFar}..{rowNear}");
        double Spread(int x0)
        {
            var values = new List<double>();
            for (int y = rowFar; y <= rowNear; y++)
                for (int x = x0 + 60; x < x0 + 140; x++) values.Add(image[x, y].R);
            double mean = values.Average();
            return Math.Sqrt(values.Average(v => (v - mean) * (v - mean)));
        }
        double plain = Spread(0), mipmapped = Spread(200);
        TestContext.Out.WriteLine($"rows {rowFar}..{rowNear}: spread without mipmaps {plain:F1}, with {mipmapped:F1}");
        Assert.That(plain, Is.GreaterThan(40), "without mipmaps the far checkerboard is noise");
        Assert.That(mipmapped, Is.LessThan(plain / 3), "with mipmaps it averages towards grey");
    }
}
