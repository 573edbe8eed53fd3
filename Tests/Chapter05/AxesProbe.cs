using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>
/// 1.5.3: every scene that draws the grid shows its basis vectors, X red, Y green, Z blue, where the book's
/// screenshots show them, also in depth-tested scenes, where the axes lie on the grid lines x = 0 and z = 0.
/// Points along each axis are projected with our own matrices into the golden frame (800x600) and the axis
/// colour must be there. An axis that points at the viewer, or that the scene's objects cover, is not probed.
/// The scene fixtures call <see cref="AssertAxesShow"/> with their own view (no tests here).
/// </summary>
public static class AxesProbe
{
    const float Aspect = (float)TestRender.GoldenWidth / TestRender.GoldenHeight;
    static readonly Vector3 Origin = new(0, 0, 0), Up = new(0, 1, 0);
    public static readonly Matrix4 NoProjectionLookAt = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
    /// <summary>Mr.Roboto's projection and view (eye (10, 5, 15)), shared by the robots and the solar systems.</summary>
    public static readonly Matrix4 Robot = Matrix4.Perspective(60, Aspect, 0.01f, 1000) * Matrix4.LookAt(new Vector3(10, 5, 15), Origin, Up);
    /// <summary>MatrixDemo1's camera at (10, 4, 0).</summary>
    public static readonly Matrix4 Demo1 = Matrix4.Perspective(60, Aspect, 0.01f, 1000) * Matrix4.LookAt(new Vector3(10, 4, 0), Origin, Up);
    /// <summary>The stack example's camera at (-5, 5, -2).</summary>
    public static readonly Matrix4 Stack = Matrix4.Perspective(60, Aspect, 0.01f, 1000) * Matrix4.LookAt(new Vector3(-5, 5, -2), Origin, Up);
    public static readonly Matrix4 OrthoFive = Matrix4.Ortho(-5, 5, -5, 5, -5, 5) * NoProjectionLookAt;
    public static readonly Matrix4 OrthoAspectBox = Matrix4.Ortho(-10 * Aspect, 10 * Aspect, -10, 10, -100, 100) * NoProjectionLookAt;
    public static readonly Matrix4 Perspective = Matrix4.Perspective(60, Aspect, 0.1f, 100) * Matrix4.LookAt(new Vector3(10, 10, 10), Origin, Up);

    /// <summary>The colours of <paramref name="axes"/> (some of "XYZ") lie along those axes, projected by <paramref name="pvm"/>.</summary>
    public static void AssertAxesShow(string sceneId, int frame, Matrix4 pvm, string axes)
    {
        RgbaImage image = LessonTests.FrameOf(sceneId, frame);
        var missing = new List<string>();
        foreach (char axis in axes)
        {
            var (direction, colour) = axis switch
            {
                'X' => (new Vector3(1, 0, 0), (255, 0, 0)),
                'Y' => (new Vector3(0, 1, 0), (0, 255, 0)),
                _ => (new Vector3(0, 0, 1), (0, 0, 255)),
            };
            // Points along the axis, away from the origin (where the three meet); those off the screen do not count,
            // but at least two must be on it.
            int onScreen = 0;
            foreach (float t in new[] { 0.3f, 0.45f, 0.6f, 0.75f })
            {
                var ndc = Matrix4.MultiplyPoint(pvm, direction * t);
                var (x, y) = TestRender.NdcToPixel(ndc.X, ndc.Y, image.Width, image.Height);
                if (x < 1 || y < 1 || x >= image.Width - 1 || y >= image.Height - 1) continue;
                onScreen++;
                if (!Pixels.AnyNear(image, x, y, 1, colour))
                    missing.Add($"{axis} at {t} of its length, pixel ({x},{y})");
            }
            if (onScreen < 2) missing.Add($"{axis}: fewer than two probe points on the screen (choose the scene's axes again)");
        }
        Assert.That(missing, Is.Empty, $"{sceneId} frame {frame}: axis colour missing at " + string.Join("; ", missing));
    }
}
