using GameApplication.Chapters.C10_Optimization;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter10.CullingProbe;

namespace Tests.Chapter10;

/// <summary>
/// 1.10.5.1: the plane through the camera (n·x + d, the normal along the view) on points in front, behind and beside,
/// and the render in which the head is culled the moment its centre is behind it.
/// </summary>
[TestOf(typeof(HalfspaceCullingExample))]
public sealed class HalfspaceCullingExampleTests
{
    [Test]
    public void Camera_plane_gives_signed_distances_in_front()
    {
        var camera = At(new Vector3(0, 0, 10));
        Assert.That(Plane.HalfSpace(camera.CameraPlane, Vector3.Zero), Is.EqualTo(10).Within(1e-4));
        Assert.That(Plane.HalfSpace(camera.CameraPlane, new Vector3(3, 7, 4)), Is.EqualTo(6).Within(1e-4), "any point, not only the origin");
        Assert.That(Plane.HalfSpace(camera.CameraPlane, new Vector3(0, 0, 11)), Is.EqualTo(-1).Within(1e-4));
        Assert.That(Plane.HalfSpace(At(new Vector3(0, 0, -5)).CameraPlane, Vector3.Zero), Is.EqualTo(-5).Within(1e-4), "walked past");
        Assert.That(Plane.HalfSpace(At(new Vector3(0, 0, 10), 180).CameraPlane, Vector3.Zero), Is.EqualTo(-10).Within(1e-4), "turned round");
    }

    [Test]
    public void Camera_plane_follows_a_turned_camera()
    {
        // Yaw 90 looks down -X. The book's twice-rotated points would put the plane's normal along +X.
        var camera = At(new Vector3(0, 0, 10), 90);
        Assert.That(Plane.HalfSpace(camera.CameraPlane, new Vector3(-5, 0, 10)), Is.EqualTo(5).Within(1e-4));
        Assert.That(Plane.HalfSpace(camera.CameraPlane, new Vector3(5, 0, 10)), Is.EqualTo(-5).Within(1e-4));
        Assert.That(camera.InFrontOfCamera(new Vector3(-1, 100, 3)), Is.True);
    }

    [Test]
    public void Halfspace_scene_culls_the_head_the_moment_its_centre_is_behind_though_half_of_it_is_on_screen()
    {
        int pixels = TestRender.Width * TestRender.Height;
        // Brushing past: at frame 89 the centre is 0.12 in front of the camera plane, at 90 0.05 behind.
        var before = new HalfspaceCullingExample();
        Assert.That(GreenInView(TestRender.Frame(() => before, 89, TestRender.Width, TestRender.Height, Scenes.BrushPastTheHead)),
            Is.GreaterThan(pixels / 10), "frame 89: the back of the head beside the camera is drawn");
        Assert.That(before.Culled, Is.False);

        var after = new HalfspaceCullingExample();
        var culled = TestRender.Frame(() => after, 90, TestRender.Width, TestRender.Height, Scenes.BrushPastTheHead);
        Assert.That(after.Culled, Is.True, "frame 90: the centre is behind the camera plane");
        Assert.That(GreenInView(culled), Is.Zero, "frame 90: culled, nothing of the head is drawn");

        // Without the test (the camera scene on the same walk) half of the head is still in view at frame 90.
        var uncut = TestRender.Frame(() => new CameraExample(), 90, TestRender.Width, TestRender.Height, Scenes.BrushPastTheHead);
        Assert.That(GreenInView(uncut), Is.GreaterThan(pixels / 40), "the camera scene draws the half of the head that is still in front");

        // The map shows the culled head in red near its middle.
        var (mx, my, mw, mh) = CullingMap.Viewport(culled.Width, culled.Height);
        bool red = false;
        for (int y = culled.Height - (my + mh); y < culled.Height - my; y++)
            for (int x = mx; x < mx + mw; x++)
                if (culled[x, y] is var (r, g, b, _) && r > 200 && g < 80 && b < 80) red = true;
        Assert.That(red, Is.True, "the map marks the culled head red");
    }
}
