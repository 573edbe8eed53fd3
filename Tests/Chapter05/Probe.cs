using GameApplication.Chapters.C05_Transformations;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter05;

/// <summary>
/// The 1.5 pixel probes the scene fixtures share (no tests here): a known point of a scene is projected with our own
/// Math_Implementation matrices (projection · view · model) into a 400x300 render, and the colour there must be the
/// colour of what lies there.
/// </summary>
public static class Probe
{
    public const int W = TestRender.Width, H = TestRender.Height;
    public static readonly (int R, int G, int B) Red = (255, 0, 0), Green = (0, 255, 0), Blue = (0, 0, 255),
        Yellow = (255, 255, 0), Cyan = (0, 255, 255), Magenta = (255, 0, 255), Grey = (128, 128, 128);
    public static readonly Vector3 Origin = new(0, 0, 0), Up = new(0, 1, 0);

    /// <summary>The 1.5 scenes' look-at view with no projection: eye (0.5, 0.5, 0.5), target the origin.</summary>
    public static readonly Matrix4 LookAtView = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Origin, Up);

    /// <summary>Mr.Roboto's projection and camera (eye (10, 5, 15)), which the solar systems and the demos share.</summary>
    public static readonly Matrix4 RobotProjection = Matrix4.Perspective(60.0f, (float)W / H, 0.01f, 1000.0f);
    public static readonly Matrix4 RobotView = Matrix4.LookAt(new Vector3(10, 5, 15), Origin, Up);

    public static (int X, int Y) Project(Matrix4 projectionViewModel, Vector3 point, int width = W, int height = H)
    {
        var ndc = Matrix4.MultiplyPoint(projectionViewModel, point);
        return TestRender.NdcToPixel(ndc.X, ndc.Y, width, height);
    }

    public static void AssertNear(RgbaImage image, Matrix4 pvm, Vector3 point, (int R, int G, int B) colour, string what, int radius = 1)
    {
        var (x, y) = Project(pvm, point, image.Width, image.Height);
        Assert.That(Pixels.AnyNear(image, x, y, radius, colour), Is.True,
            $"{what}: {colour} within {radius} px of ({x},{y}), got {image[Math.Clamp(x, 0, image.Width - 1), Math.Clamp(y, 0, image.Height - 1)]}");
    }

    public static void AssertAt(RgbaImage image, Matrix4 pvm, Vector3 point, (int R, int G, int B) colour, string what)
    {
        var (x, y) = Project(pvm, point, image.Width, image.Height);
        Pixels.AssertColor(image, x, y, colour, message: what);
    }

    /// <summary>The tips of the three axes under the look-at view with no projection.</summary>
    public static void AssertAxisTipsSeenFromLookAt(string sceneId)
    {
        var image = TestRender.Frame(sceneId, 0);
        AssertNear(image, LookAtView, new Vector3(0.9f, 0, 0), Red, "X tip");
        AssertNear(image, LookAtView, new Vector3(0, 0.9f, 0), Green, "Y tip");
        AssertNear(image, LookAtView, new Vector3(0, 0, 0.9f), Blue, "Z tip");
    }

    /// <summary>
    /// A limb's model matrix in Mr.Roboto (robot at (-1, 1, 0), limb at (x, y)), 0.25 x 1 x 0.25 of the unit cube,
    /// turned by <paramref name="degrees"/> about X: about its top (the pivot, y = +1 of the cube) or about its centre.
    /// </summary>
    public static Matrix4 LimbModel(float x, float y, float degrees, bool pivot = true)
    {
        var turn = pivot
            ? Matrix4.Translate(new Vector3(0, 1, 0)) * Matrix4.AngleAxis(degrees, 1, 0, 0) * Matrix4.Translate(new Vector3(0, -1, 0))
            : Matrix4.AngleAxis(degrees, 1, 0, 0);
        return Matrix4.Translate(new Vector3(-1, 1, 0)) * Matrix4.Translate(new Vector3(x, y, 0)) * turn * Matrix4.Scale(new Vector3(0.25f, 1, 0.25f));
    }

    /// <summary>
    /// Mr.Roboto walking from the book's camera at a frame of the 1.5.9 timeline: the head and body where the layout
    /// puts them, the right hand and the right foot where the pivot rotation by the swing angle puts them. From this camera
    /// a centre turn puts them a few pixels off, still on the hand and the foot, so this checks the swing, not the pivot;
    /// MrRobotoTests.TheHandHangsFromTheShoulderOnlyWithPivots checks the pivot from the side.
    /// </summary>
    public static void AssertRobotHeadAndSwingingHand(string sceneId, int frame, float leftArmDegrees)
    {
        var image = TestRender.Frame(sceneId, frame);
        var pv = RobotProjection * RobotView;
        AssertAt(image, pv, new Vector3(0, 5, 0), Red, "head centre");
        AssertAt(image, pv, new Vector3(0, 3.5f, 0), Green, "body centre");
        // The right arm swings opposite the left; its hand (bottom of its cube, on the side facing the
        // camera) after the pivot rotation. The left arm is partly behind the body from this camera.
        AssertAt(image, pv * LimbModel(2.0f, 2.25f, -leftArmDegrees), new Vector3(0.8f, -0.85f, 0.8f), Magenta, $"right hand at {-leftArmDegrees}°");
        // The right leg swings with the left arm; its foot is nested in it.
        var rightLeg = LimbModel(1.5f, 0.5f, leftArmDegrees);
        var rightFoot = rightLeg * Matrix4.Translate(new Vector3(0, -1, 1)) * Matrix4.Scale(new Vector3(1, 0.25f, 2));
        AssertAt(image, pv * rightFoot, new Vector3(0.5f, 0, 0.9f), Cyan, "right foot (front, outer side)");
    }

    /// <summary>The head of Mr.Roboto under GL.Ortho(-25·aspect, 25·aspect, -25, 25, -25, 25) from the book's camera.</summary>
    public static void AssertOrthoRobotHead(string sceneId)
    {
        float aspect = (float)W / H;
        var pv = Matrix4.Ortho(-25 * aspect, 25 * aspect, -25, 25, -25, 25) * RobotView;
        AssertAt(TestRender.Frame(sceneId, 0), pv, new Vector3(0, 5, 0), Red, $"{sceneId} head centre");
    }

    /// <summary>MatrixDemo1's red cube at (-2, 1, 3) and the Y axis, from the camera at (10, 4, 0).</summary>
    public static void AssertMatrixDemoCubes(string sceneId)
    {
        var pv = RobotProjection * Matrix4.LookAt(new Vector3(10, 4, 0), Origin, Up);
        var image = TestRender.Frame(sceneId, 0);
        AssertAt(image, pv, new Vector3(-2, 1, 3), Red, $"{sceneId} red cube centre");
        AssertNear(image, pv, new Vector3(0, 0.7f, 0), Green, $"{sceneId} Y axis");
    }

    /// <summary>The stack example: cube 1 at T·R·S of the origin, the sub-cube at (T·R·S)² (when it is on the screen).</summary>
    public static void AssertOwnStackSubCubeIsRelativeToCubeTwo(string sceneId)
    {
        var pv = RobotProjection * Matrix4.LookAt(new Vector3(-5, 5, -2), Origin, Up);
        var model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.Scale(0.5f);
        var image = TestRender.Frame(sceneId, 0);
        AssertAt(image, pv * model, Origin, Red, $"{sceneId} cube 1 (and 2) centre");
        var (x, y) = Project(pv * model * model, Origin);
        if (x < W) Pixels.AssertColor(image, x, y, Blue, message: $"{sceneId} sub-cube centre");
    }

    /// <summary>Where each body of the solar system is at a time, from the layout, with our matrices.</summary>
    static List<(string Name, Vector3 Centre, float Size, (int, int, int) Colour)> Bodies(float seconds)
    {
        var sun = Matrix4.Translate(new Vector3(SolarSystemLayout.SunX, SolarSystemLayout.SunY, SolarSystemLayout.SunZ));
        var bodies = new List<(string, Vector3, float, (int, int, int))> { ("sun", Matrix4.MultiplyPoint(sun, Origin), 1.0f, Yellow) };
        var colours = new[] { (Green, Cyan), (Blue, Magenta) };
        for (int i = 0; i < SolarSystemLayout.Planets.Length; i++)
        {
            var (planet, moon) = SolarSystemLayout.Planets[i];
            var planetFrame = sun * Matrix4.AngleAxis(planet.AngleAt(seconds), 0, 1, 0) * Matrix4.Translate(new Vector3(planet.Radius, 0, 0));
            var moonFrame = planetFrame * Matrix4.AngleAxis(moon.AngleAt(seconds), 0, 1, 0) * Matrix4.Translate(new Vector3(moon.Radius, 0, 0));
            bodies.Add(($"planet {i + 1}", Matrix4.MultiplyPoint(planetFrame, Origin), planet.Size, colours[i].Item1));
            bodies.Add(($"moon {i + 1}", Matrix4.MultiplyPoint(moonFrame, Origin), moon.Size, colours[i].Item2));
        }
        return bodies;
    }

    /// <summary>The centre of planet 1 (green) at a time, on the screen.</summary>
    public static (int X, int Y) FirstPlanetAt(float seconds) => Project(RobotProjection * RobotView, Bodies(seconds)[1].Centre);

    /// <summary>Each body's colour at its centre, unless a nearer body's disc covers that pixel.</summary>
    public static void AssertEachBodyIsWhereOurMatricesPutIt(string sceneId, int frame)
    {
        var image = TestRender.Frame(sceneId, frame);
        var eye = new Vector3(10, 5, 15);
        var pv = RobotProjection * RobotView;
        float pixelsPerUnitAtOne = H / 2f / MathF.Tan(MathF.PI / 6); // focal length in pixels
        var bodies = Bodies(frame / 60f);
        int checkedBodies = 0;
        foreach (var body in bodies)
        {
            var (x, y) = Project(pv, body.Centre);
            // The nearest body whose disc covers this pixel is the one that shows there.
            var front = bodies
                .Where(other =>
                {
                    var (ox, oy) = Project(pv, other.Centre);
                    float radius = other.Size * pixelsPerUnitAtOne / Vector3.Distance(eye, other.Centre);
                    return MathF.Sqrt((ox - x) * (ox - x) + (oy - y) * (oy - y)) < radius - 1.5f;
                })
                .OrderBy(other => Vector3.Distance(eye, other.Centre)).First();
            if (front.Name != body.Name) continue; // hidden behind a nearer body this frame
            Pixels.AssertColor(image, x, y, body.Colour, message: $"{body.Name} centre at frame {frame}");
            checkedBodies++;
        }
        Assert.That(checkedBodies, Is.GreaterThanOrEqualTo(4), "most bodies are in view");
    }
}
