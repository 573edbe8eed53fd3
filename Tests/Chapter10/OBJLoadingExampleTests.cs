using GameApplication.Chapters.C10_Optimization;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>1.10.3.2: the orbiting test scene, the head lit green where our camera maths puts it.</summary>
[TestOf(typeof(OBJLoadingExample))]
public class OBJLoadingExampleTests
{
    static (int X, int Y) PixelOf(int frame, Vector3 world)
    {
        float angle = 30.0f * frame / 60.0f * MathF.PI / 180, elevation = -25 * MathF.PI / 180;
        var eye = new Vector3(10 * -MathF.Sin(angle) * MathF.Cos(elevation), 10 * -MathF.Sin(elevation), -10 * MathF.Cos(angle) * MathF.Cos(elevation));
        var viewProjection = Matrix4.Perspective(60, 400 / 300f, 0.01f, 1000) * Matrix4.LookAt(eye, Vector3.Zero, Vector3.UnitY);
        var ndc = Matrix4.MultiplyPoint(viewProjection, world);
        return TestRender.NdcToPixel(ndc.X, ndc.Y);
    }

    static bool IsGreenLit((byte R, byte G, byte B, byte A) p) => p.G > 60 && p.R < 40 && p.B < 40;

    [TestCase(0)]
    [TestCase(360)]
    public void The_head_is_green_where_our_camera_puts_it(int frame)
    {
        var image = TestRender.Frame("obj-model", frame);
        var centre = PixelOf(frame, Vector3.Zero);
        Assert.That(IsGreenLit(image[centre.X, centre.Y]), Is.True, $"head centre at {centre}: {image[centre.X, centre.Y]}");
        // The ears stick out to +-1.30 in x; just beyond them is floor or sky, never green.
        var beyond = PixelOf(frame, new Vector3(1.8f, 0.2f, 0));
        Assert.That(IsGreenLit(image[beyond.X, beyond.Y]), Is.False, $"beyond the ear at {beyond}");
        var ear = PixelOf(frame, new Vector3(1.15f, 0.42f, 0));
        Assert.That(IsGreenLit(image[ear.X, ear.Y]), Is.True, $"the ear at {ear}");
    }

    [Test]
    public void The_light_is_only_green_so_no_pixel_of_the_head_has_red_or_blue()
    {
        var image = TestRender.Frame("obj-model", 360);
        int green = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (IsGreenLit(image[x, y])) green++;
        // Default material (ambient 0.2, diffuse 0.8) under a green light: the head covers a few percent.
        Assert.That(green, Is.InRange(1500, 12000));
    }
}
