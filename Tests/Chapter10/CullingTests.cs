using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;
using Tests.Support;

namespace Tests.Chapter10;

/// <summary>
/// 1.10.5.1–1.10.5.2: the camera plane and the frustum with one plane convention (n·x + d, normals
/// toward the inside), on objects known to be inside, outside and straddling; and renders in which the
/// culled heads are really missing.
/// </summary>
public class CullingTests
{
    static Camera At(Vector3 position, float yaw = 0)
    {
        var camera = new Camera { CameraPosition = position, Yaw = yaw, Aspect = 4f / 3f };
        camera.Move3DCamera(new InputManager(), 0f);
        return camera;
    }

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
    public void Points_inside_outside_and_beyond_the_frustum()
    {
        var camera = At(new Vector3(0, 0, 10));
        Assert.That(camera.PointInFrustum(Vector3.Zero), Is.True, "origin, straight ahead");
        Assert.That(camera.PointInFrustum(new Vector3(0, 0, 11)), Is.False, "behind the camera");
        Assert.That(camera.PointInFrustum(new Vector3(100, 0, 0)), Is.False, "far to the right");
        Assert.That(camera.PointInFrustum(new Vector3(-100, 0, 0)), Is.False, "far to the left");
        Assert.That(camera.PointInFrustum(new Vector3(0, 0, -995)), Is.False, "beyond the far plane at 1000");
        Assert.That(camera.PointInFrustum(new Vector3(0, 0, -985)), Is.True, "just inside the far plane");
        // The right edge at distance 10 is at x = 10 tan(30°) 4/3 = 7.698; the top at y = 10 tan(30°) = 5.774.
        Assert.That(camera.PointInFrustum(new Vector3(7.6f, 0, 0)), Is.True);
        Assert.That(camera.PointInFrustum(new Vector3(7.8f, 0, 0)), Is.False);
        Assert.That(camera.PointInFrustum(new Vector3(0, 5.7f, 0)), Is.True);
        Assert.That(camera.PointInFrustum(new Vector3(0, 5.85f, 0)), Is.False);
    }

    [Test]
    public void A_straddling_sphere_is_kept_though_its_centre_is_outside()
    {
        var camera = At(new Vector3(0, 0, 10));
        var centre = new Vector3(8.5f, 0, 0); // 0.64 outside the right plane
        Assert.That(camera.PointInFrustum(centre), Is.False, "the book's point test pops it");
        Assert.That(camera.Frustum.ContainsSphere(centre, 1.4f), Is.True, "its sphere reaches into view");
        Assert.That(camera.Frustum.ContainsSphere(centre, 0.5f), Is.False, "a smaller sphere there is wholly outside");
        Assert.That(camera.Frustum.ContainsSphere(new Vector3(0, 0, 12), 1.5f), Is.False, "behind the near plane by more than its radius");
    }

    static bool IsHeadGreen((byte R, byte G, byte B, byte A) p) => p.G > 40 && p.R < 40 && p.B < 40;

    /// <summary>Green head pixels in the main view, outside the map in the corner.</summary>
    static int GreenInView(GameFramework.Imaging.RgbaImage image)
    {
        var (mx, my, mw, mh) = CullingMap.Viewport(image.Width, image.Height);
        int top = image.Height - (my + mh), count = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                if (!(x >= mx && x < mx + mw && y >= top && y < top + mh) && IsHeadGreen(image[x, y])) count++;
        return count;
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

    [Test]
    public void The_books_centre_test_pops_a_head_that_is_half_on_screen_and_the_sphere_test_keeps_it()
    {
        // Frame 0, camera at (0,0,10): the head at (8,0,0) has its centre 0.3 outside the right plane (the
        // edge is at x = 10 tan 30° 4/3 = 7.698), but its left half (x from 6.7) is on screen.
        var point = new FrustumCullingExample();
        var pointImage = TestRender.Frame(() => point, 0);
        var sphereImage = TestRender.Frame("frustum-culling-sphere", 0);
        var viewProjection = Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000) * Matrix4.Translate(0, 0, -10);
        foreach (var inside in new[] { new Vector3(7.25f, 0f, 0f), new Vector3(-7.25f, 0f, 0f) })
        {
            var ndc = Matrix4.MultiplyPoint(viewProjection, inside);
            var (x, y) = TestRender.NdcToPixel(ndc.X, ndc.Y);
            Assert.That(x, Is.InRange(0, TestRender.Width - 1), "the point is on screen");
            Assert.That(IsHeadGreen(sphereImage[x, y]), Is.True, $"{inside} at ({x},{y}): the sphere test draws the half-visible head");
            Assert.That(IsHeadGreen(pointImage[x, y]), Is.False, $"{inside} at ({x},{y}): the centre-point test culls it");
        }
        Assert.That(point.UsePointTest, Is.True, "the scene tests centres, as the book does");
        Assert.That(point.Visible[FrustumCullingExample.Positions.ToList().FindIndex(p => p.X == 8 && p.Z == 0)], Is.False);
    }

    /// <summary>Culls with a 10° frustum but draws with the scene's 60° projection, so what it culls is visibly missing.</summary>
    sealed class NarrowCulling : FrustumCullingExample
    {
        public NarrowCulling() { camera.FieldOfView = 10f; }
    }

    [Test]
    public void Culled_heads_are_really_not_drawn()
    {
        var image = TestRender.Frame(() => new NarrowCulling(), 0, 400, 300);
        var full = TestRender.Frame("frustum-culling-sphere", 0);
        var viewProjection = Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000) * Matrix4.Translate(0, 0, -10);
        static bool IsGreen((byte R, byte G, byte B, byte A) p) => p.G > 60 && p.R < 40 && p.B < 40;
        foreach (var head in new[] { new Vector3(-4, 0, 0), new Vector3(4, 0, 0), new Vector3(8, 0, 0), new Vector3(-8, 0, -4) })
        {
            var ndc = Matrix4.MultiplyPoint(viewProjection, head + new Vector3(0, 0.3f, 0));
            var (x, y) = TestRender.NdcToPixel(ndc.X, ndc.Y);
            Assert.That(IsGreen(full[x, y]), Is.True, $"head {head} is drawn in the scene itself at ({x},{y})");
            Assert.That(IsGreen(image[x, y]), Is.False, $"head {head} culled by the narrow frustum is missing at ({x},{y})");
        }
        var centre = Matrix4.MultiplyPoint(viewProjection, new Vector3(0, 0.3f, 0));
        var (cx, cy) = TestRender.NdcToPixel(centre.X, centre.Y);
        Assert.That(IsGreen(image[cx, cy]), Is.True, "the head straight ahead stays");
    }

    [Test]
    public void The_scene_counts_what_it_culls()
    {
        // Our own count at frame 90 of the walk (yaw -10°, 10 units along the view): each head's sphere
        // against the side planes, built here from angles in the camera's horizontal plane.
        var mesh = ObjLoader.Load(Tests.ObjMeshes.TestObjectAssetTests.AssetPath);
        var min = new Vector3(mesh.Positions.Where((_, i) => i % 3 == 0).Min(), mesh.Positions.Where((_, i) => i % 3 == 1).Min(), mesh.Positions.Where((_, i) => i % 3 == 2).Min());
        var max = new Vector3(mesh.Positions.Where((_, i) => i % 3 == 0).Max(), mesh.Positions.Where((_, i) => i % 3 == 1).Max(), mesh.Positions.Where((_, i) => i % 3 == 2).Max());
        float radius = MathF.Max(min.Length, max.Length);
        float a = MathF.PI / 18, tanH = MathF.Tan(MathF.PI / 6) * 4f / 3f;
        var eye = new Vector3(10 * MathF.Sin(a), 0, 10 - 10 * MathF.Cos(a));
        var forward = new Vector3(MathF.Sin(a), 0, -MathF.Cos(a));
        var right = new Vector3(MathF.Cos(a), 0, MathF.Sin(a));
        int expected = FrustumCullingExample.Positions.Count(p =>
        {
            var rel = p - eye;
            float depth = Vector3.Dot(rel, forward), lateral = Math.Abs(Vector3.Dot(rel, right));
            // Distance outside a side plane through the eye whose normal leans tanH toward the view.
            float outside = (lateral - depth * tanH) / MathF.Sqrt(1 + tanH * tanH);
            return outside > radius || depth < 0.01f - radius;
        });
        Assert.That(expected, Is.InRange(3, 20), "the walk leaves a good part of the field outside");

        var walked = new FrustumCullingExample(sphereTest: true);
        TestRender.Frame(() => walked, 90, 400, 300, Scripts.WalkPastTheHead);
        Assert.That(walked.CulledCount, Is.EqualTo(expected));
        Assert.That(walked.Visible.Count(v => !v), Is.EqualTo(walked.CulledCount));

        var start = new FrustumCullingExample(sphereTest: true);
        TestRender.Frame(() => start, 0);
        Assert.That(start.CulledCount, Is.Zero, "from (0,0,10) every head is at least partly in view");

        var point = new FrustumCullingExample(sphereTest: true);
        TestRender.Frame(() => point, 90, 400, 300, Scripts.WalkPastTheHead.Hold(Key.P, 1, 1));
        Assert.That(point.UsePointTest, Is.True, "P switches from the sphere test to the book's centre test");
        Assert.That(point.CulledCount, Is.GreaterThan(walked.CulledCount), "the centre-point test culls heads that straddle the edges");
    }
}
