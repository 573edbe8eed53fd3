using GameFramework;
using Math_Implementation;
using OpenTK.Input;
using GameHosting;

namespace Tests.Chapter10;

/// <summary>
/// 1.10.5: the free-look camera driven by scripted input, without GL: where WASD takes it, how the
/// drag turns it, and the book's two bugs (matrix order, pitch clamp) fixed.
/// </summary>
public class CameraTests
{
    /// <summary>Runs <paramref name="updates"/> updates of 1/60 s of the script and returns the camera.</summary>
    static Camera Drive(InputScript script, int updates, float sensitivity = 0.2f)
    {
        var input = new InputManager();
        var camera = new Camera { MouseSensitivity = sensitivity, Aspect = 4f / 3f };
        camera.Initialize(input);
        for (int u = 1; u <= updates; u++)
        {
            input.Update(script.FrameAt(u));
            camera.Move3DCamera(input, 1f / 60f);
        }
        return camera;
    }

    static void AssertVector(Vector3 actual, Vector3 expected, float within, string what)
    {
        Assert.That(actual.X, Is.EqualTo(expected.X).Within(within), what + ".X");
        Assert.That(actual.Y, Is.EqualTo(expected.Y).Within(within), what + ".Y");
        Assert.That(actual.Z, Is.EqualTo(expected.Z).Within(within), what + ".Z");
    }

    [Test]
    public void Starts_ten_units_back_looking_down_minus_z()
    {
        var camera = Drive(InputScript.None, 0);
        AssertVector(Matrix4.MultiplyPoint(camera.View, new Vector3(0, 0, 10)), Vector3.Zero, 1e-5f, "eye in view space");
        AssertVector(Matrix4.MultiplyPoint(camera.View, Vector3.Zero), new Vector3(0, 0, -10), 1e-5f, "origin in view space");
    }

    [Test]
    public void Holding_w_for_60_frames_moves_10_units_forward()
    {
        var camera = Drive(new InputScript().Hold(Key.W, 1, 60), 60);
        AssertVector(camera.CameraPosition, Vector3.Zero, 1e-4f, "position");
        var back = Drive(new InputScript().Hold(Key.S, 1, 30).Hold(Key.D, 1, 30), 30);
        AssertVector(back.CameraPosition, new Vector3(5, 0, 15), 1e-4f, "S and D for 30 frames");
    }

    [Test]
    public void Dragging_right_turns_right_and_w_then_walks_the_new_way()
    {
        // 50 px at 0.2 degrees per pixel; the update that presses the button only takes the anchor.
        var turned = Drive(new InputScript().Drag(1, 30, 200, 150, 250, 150), 30);
        Assert.That(turned.Yaw, Is.EqualTo(-10f).Within(1e-4));
        Assert.That(turned.Pitch, Is.Zero);
        var walked = Drive(Scripts.WalkPastTheHead, 90);
        float a = 10f * MathF.PI / 180;
        AssertVector(walked.CameraPosition, new Vector3(0, 0, 10) + new Vector3(MathF.Sin(a), 0, -MathF.Cos(a)) * 10, 1e-3f, "position after the walk");
    }

    [Test]
    public void Turning_does_not_move_the_eye_position_times_orientation()
    {
        // The halfspace page's orientation * position would swing the eye around the origin.
        var camera = Drive(new InputScript().Drag(1, 20, 100, 100, 400, 160), 20);
        Assert.That(camera.Yaw, Is.Not.Zero);
        Assert.That(camera.Pitch, Is.Not.Zero);
        AssertVector(new Vector3(camera.World[0, 3], camera.World[1, 3], camera.World[2, 3]), new Vector3(0, 0, 10), 1e-5f, "world translation");
        AssertVector(Matrix4.MultiplyPoint(camera.View, camera.CameraPosition), Vector3.Zero, 1e-4f, "the eye is the view's origin");
    }

    [Test]
    public void Yaw_and_pitch_together_do_not_roll_the_view()
    {
        // yaw * pitch keeps the camera's right axis level; the book's pitch * yaw tilts it.
        var camera = Drive(new InputScript().Drag(1, 20, 100, 100, 400, 250), 20);
        Assert.That(camera.World[1, 0], Is.EqualTo(0).Within(1e-6), "right axis has no Y component");
        var bookOrder = Matrix4.XRotation(camera.Pitch) * Matrix4.YRotation(camera.Yaw);
        Assert.That(MathF.Abs(bookOrder[1, 0]), Is.GreaterThan(0.1f), "the book's order would roll here");
    }

    [TestCase(1000, -90f)]
    [TestCase(-1000, 90f)]
    public void Pitch_is_clamped_to_plus_or_minus_90(int dragDown, float expected)
    {
        // Dragging down looks down. The book clamps a pitch below -90 to +90, flipping the view.
        var camera = Drive(new InputScript().Drag(1, 10, 200, 150, 200, 150 + dragDown), 10);
        Assert.That(camera.Pitch, Is.EqualTo(expected));
    }

    [Test]
    public void A_press_after_the_mouse_moved_elsewhere_does_not_jump()
    {
        var camera = Drive(new InputScript().MoveMouse(1, 1, 10, 10, 10, 10).Drag(5, 5, 390, 290, 390, 290), 5);
        Assert.That((camera.Yaw, camera.Pitch), Is.EqualTo((0f, 0f)));
    }
}

/// <summary>The scripted input of the camera scenes, shared by their tests.</summary>
static class Scripts
{
    public static InputScript WalkPastTheHead => GameApplication.Chapters.C10_Optimization.Scenes.WalkPastTheHead;
}
