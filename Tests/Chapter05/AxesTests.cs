using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>
/// 1.5.3: every scene that draws the grid shows its basis vectors, X red, Y green, Z blue, where the book's
/// screenshots show them, also in depth-tested scenes, where the axes lie on the grid lines x = 0 and z = 0.
/// Points along each axis are projected with our own matrices into the golden frame (800x600) and the axis
/// colour must be there. An axis that points at the viewer, or that the scene's objects cover, is not probed.
/// </summary>
public class AxesTests
{
    const float W = TestRender.GoldenWidth, H = TestRender.GoldenHeight, Aspect = W / H;
    static readonly Vector3 Origin = new(0, 0, 0), Up = new(0, 1, 0);
    static readonly Matrix4 Identity = new();
    static readonly Matrix4 NoProjectionLookAt = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);
    static readonly Matrix4 Robot = Matrix4.Perspective(60, Aspect, 0.01f, 1000) * Matrix4.LookAt(new Vector3(10, 5, 15), Origin, Up);
    static readonly Matrix4 Demo1 = Matrix4.Perspective(60, Aspect, 0.01f, 1000) * Matrix4.LookAt(new Vector3(10, 4, 0), Origin, Up);
    static readonly Matrix4 Stack = Matrix4.Perspective(60, Aspect, 0.01f, 1000) * Matrix4.LookAt(new Vector3(-5, 5, -2), Origin, Up);

    /// <summary>Scene, golden frame, projection·view·model of its grid, and which axes to probe.</summary>
    static readonly (string Id, int Frame, Matrix4 Pvm, string Axes)[] Scenes =
    [
        ("grid", 0, Identity, "XY"),
        ("translate", 0, Matrix4.Translate(new Vector3(0.5f, 0.5f, 0.5f)), "XY"),
        ("rotate", 0, Matrix4.AngleAxis(90, 1, 0, 0) * Matrix4.AngleAxis(180, 0, 0, 1), "XZ"),
        ("scale-quarter", 0, Matrix4.Scale(0.25f), "XY"),
        ("look-at", 0, NoProjectionLookAt, "XYZ"),
        ("box-demo", 0, NoProjectionLookAt, "XYZ"),
        ("matrix-stack", 0, NoProjectionLookAt, "XYZ"),
        ("ortho", 0, Matrix4.Ortho(-5, 5, -5, 5, -5, 5) * NoProjectionLookAt, "XYZ"),
        // The box demo's cube, grown by the tighter box, covers the origin, Y and Z.
        ("ortho-aspect", 0, Matrix4.Ortho(-10 * Aspect, 10 * Aspect, -10, 10, -100, 100) * NoProjectionLookAt, "X"),
        ("perspective", 0, Matrix4.Perspective(60, Aspect, 0.1f, 100) * Matrix4.LookAt(new Vector3(10, 10, 10), Origin, Up), "XYZ"),
        // The robot stands over the origin: his legs hide the Y axis.
        ("mr-roboto-static", 0, Robot, "XZ"),
        ("mr-roboto", 0, Robot, "XZ"),
        ("mr-roboto-custom", 0, Robot, "XZ"),
        ("mr-roboto-lookat-custom", 0, Robot, "XZ"),
        ("parent-child", 0, Robot, "XYZ"),
        ("solar-system", 0, Robot, "XYZ"),
        ("solar-system-custom", 0, Robot, "XYZ"),
        ("matrix-demo", 0, Demo1, "XYZ"),
        ("matrix-demo-custom", 0, Demo1, "XYZ"),
        ("matrix-storage", 0, Demo1, "XYZ"),
        ("own-stack", 0, Stack, "XYZ"),
        ("own-stack-custom", 0, Stack, "XYZ"),
    ];

    public static IEnumerable<TestCaseData> Cases() =>
        Scenes.Select(s => new TestCaseData(s.Id, s.Frame, s.Pvm, s.Axes).SetName($"AxesShow({s.Id}, frame {s.Frame}, {s.Axes})"));

    [TestCaseSource(nameof(Cases))]
    public void AxesShow(string sceneId, int frame, Matrix4 pvm, string axes)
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
