using GameFramework.Imaging;

namespace GameFramework.Hosting;

/// <summary>
/// Runs a scene offscreen with a fixed timestep: frame N is N calls of <c>Update(1/60)</c> followed by one
/// <c>Render()</c>. Each run gets a fresh context, so no GL state leaks from one scene to another.
/// </summary>
public static class OffscreenHost
{
    public static IReadOnlyList<(int Frame, RgbaImage Image)> Render(
        Func<Game> create, IEnumerable<int> frames, int width, int height, InputScript? script = null)
    {
        var wanted = frames.Distinct().Order().ToArray();
        if (wanted.Length == 0) throw new ArgumentException("no frames to render", nameof(frames));
        if (wanted[0] < 0) throw new UserError($"frame {wanted[0]} is negative: frames count updates from 0");
        script ??= InputScript.None;

        using var context = new OffscreenContext(width, height);
        var driver = new SceneDriver(create());
        var result = new List<(int, RgbaImage)>();
        driver.Start(width, height);
        GLCheck.ThrowIfError("Initialize and Resize");
        try
        {
            foreach (var frame in wanted)
            {
                while (driver.Updates < frame)
                    driver.Update(SceneDriver.FixedTimestep, script.FrameAt(driver.Updates + 1));
                driver.Render();
                GLCheck.ThrowIfError($"rendering frame {frame}");
                result.Add((frame, context.ReadPixels()));
            }
        }
        finally
        {
            driver.Stop();
        }
        GLCheck.ThrowIfError("Shutdown");
        return result;
    }

    public static RgbaImage RenderFrame(Func<Game> create, int frame, int width, int height, InputScript? script = null) =>
        Render(create, [frame], width, height, script)[0].Image;
}
