using GameFramework;
using GameFramework.Imaging;

namespace GameHosting;

/// <summary>
/// Runs a scene offscreen with a fixed timestep: frame N is the render after N calls of <c>Update(1/60)</c>.
/// By default only the wanted frames are rendered (a scene's Render must not change its state, so the
/// frames in between do not matter); with <c>everyFrame</c> every update is followed by a render, as in
/// the window, for checking that claim. Each run gets a fresh context, so no GL state leaks from one scene
/// to another.
/// </summary>
public static class OffscreenHost
{
    /// <summary>The wanted frames, each a copy the caller keeps.</summary>
    public static IReadOnlyList<(int Frame, RgbaImage Image)> Render(
        Func<Game> create, IEnumerable<int> frames, int width, int height, InputScript? script = null, bool everyFrame = false, bool keepAlpha = false)
    {
        var result = new List<(int, RgbaImage)>();
        RenderEach(create, frames, width, height, (frame, image) => result.Add((frame, new RgbaImage(width, height, (byte[])image.Pixels.Clone()))),
            script, everyFrame, keepAlpha);
        return result;
    }

    /// <summary>
    /// The wanted frames handed to <paramref name="onFrame"/> in order, as they are rendered. The image is one
    /// buffer read into again for the next frame (valid only during the call, copy what you keep), so memory does
    /// not grow with the number of frames and a frame allocates nothing.
    /// </summary>
    public static void RenderEach(
        Func<Game> create, IEnumerable<int> frames, int width, int height, Action<int, RgbaImage> onFrame,
        InputScript? script = null, bool everyFrame = false, bool keepAlpha = false)
    {
        var wanted = frames.Distinct().Order().ToArray();
        if (wanted.Length == 0) throw new ArgumentException("no frames to render", nameof(frames));
        if (wanted[0] < 0) throw new ArgumentOutOfRangeException(nameof(frames), $"frame {wanted[0]} is negative: frames count updates from 0");
        script ??= InputScript.None;

        using var context = new OffscreenContext(width, height);
        var driver = new SceneDriver(create());
        var loop = new FixedStepLoop(driver);
        var image = new RgbaImage(width, height);
        driver.Start(width, height);
        GLCheck.ThrowIfError("Initialize and Resize");
        try
        {
            for (int frame = 0, next = 0; next < wanted.Length; frame++)
            {
                if (frame > 0) loop.Step(script.FrameAt(frame));
                bool isWanted = frame == wanted[next];
                if (!isWanted && !everyFrame) continue;
                driver.Render();
                GLCheck.ThrowIfError($"rendering frame {frame}");
                if (isWanted)
                {
                    FrameCapture.ReadInto(image, keepAlpha);
                    onFrame(frame, image);
                    next++;
                }
            }
        }
        finally
        {
            driver.Stop();
        }
        GLCheck.ThrowIfError("Shutdown");
    }

    public static RgbaImage RenderFrame(Func<Game> create, int frame, int width, int height, InputScript? script = null, bool keepAlpha = false, bool everyFrame = false) =>
        Render(create, [frame], width, height, script, everyFrame, keepAlpha)[0].Image;
}
