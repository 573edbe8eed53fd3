using GameApplication;
using GameFramework;
using GameHosting;
using GameFramework.Imaging;

namespace Tests.Support;

/// <summary>Offscreen renders for probe tests.</summary>
/// <remarks>Goldens are 800x600, the book's window. Probe tests render at half that in each direction unless told
/// otherwise: the positions they probe come from the same maths at any size, and a quarter of the pixels keeps the
/// suite fast.</remarks>
public static class TestRender
{
    public const int Width = 400, Height = 300;

    /// <summary>The goldens' size: the book's window, and `render`'s default.</summary>
    public const int GoldenWidth = 800, GoldenHeight = 600;

    // A catalogue scene's frame is the same bytes however often it is rendered (the host tests prove it), so each
    // (scene, frame, size, alpha) is rendered once per run and every test that reads it gets its own copy.
    static readonly System.Collections.Concurrent.ConcurrentDictionary<(string, int, int, int, bool), Lazy<RgbaImage>> Rendered = new();

    /// <param name="keepAlpha">Keep the frame buffer's alpha (tests of destination alpha); otherwise opaque, as on screen.</param>
    public static RgbaImage Frame(string sceneId, int frame, int width = Width, int height = Height, bool keepAlpha = false)
    {
        // Fixtures run on two threads: a frame is rendered once, by whichever thread asks first, while other frames
        // render on the other thread (each thread has its own GL context).
        var image = Rendered.GetOrAdd((sceneId, frame, width, height, keepAlpha), key => new(() =>
        {
            var scene = SceneCatalog.Find(sceneId);
            return OffscreenHost.RenderFrame(scene.Create, frame, width, height, scene.Script, keepAlpha, scene.EveryFrame);
        })).Value;
        return new RgbaImage(image.Width, image.Height, (byte[])image.Pixels.Clone());
    }

    public static RgbaImage Frame(Func<Game> create, int frame, int width = Width, int height = Height, InputScript? script = null) =>
        OffscreenHost.RenderFrame(create, frame, width, height, script);

    /// <summary>Pixel column and row (top first) of a normalised-device-coordinate point, pixel centres at +0.5.</summary>
    public static (int X, int Y) NdcToPixel(float x, float y, int width = Width, int height = Height) =>
        ((int)MathF.Floor((x + 1) * 0.5f * width), (int)MathF.Floor((1 - y) * 0.5f * height));
}
