using GameApplication.Chapters.C10_Optimization;
using GameFramework;
using Math_Implementation;
using OpenTK.Input;
using Tests.Support;
using static Tests.Chapter10.CullingProbe;

namespace Tests.Chapter10;

/// <summary>
/// 1.10.5.2: the frustum's six planes (normals toward the inside) on objects known to be inside, outside and
/// straddling; renders in which the culled heads are really missing; the centre-point test against the sphere test.
/// </summary>
[TestOf(typeof(FrustumCullingExample))]
public sealed class FrustumCullingExampleTests
{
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

    /// <summary>Walking on, the sphere test keeps the head at the left edge that the centre-point test drops: the two
    /// scenes' frame 60 differ visibly in the view itself, not only on the map.</summary>
    [Test]
    public void At_frame_60_the_two_tests_differ_in_the_view_outside_the_map()
    {
        var point = TestRender.Frame("frustum-culling", 60);
        var sphere = TestRender.Frame("frustum-culling-sphere", 60);
        var (mx, my, mw, mh) = CullingMap.Viewport(point.Width, point.Height);
        int top = point.Height - (my + mh), differing = 0, leftEdge = 0;
        for (int y = 0; y < point.Height; y++)
            for (int x = 0; x < point.Width; x++)
            {
                if (x >= mx && x < mx + mw && y >= top && y < top + mh) continue;
                var (a, b) = (point[x, y], sphere[x, y]);
                if (Math.Max(Math.Abs(a.R - b.R), Math.Max(Math.Abs(a.G - b.G), Math.Abs(a.B - b.B))) < Visible.Levels) continue;
                differing++;
                if (x < point.Width / 8) leftEdge++;
            }
        Assert.That(differing, Is.GreaterThan(point.Width * point.Height / 100), "the kept head is a visible part of the view");
        Assert.That(leftEdge, Is.GreaterThan(differing * 9 / 10), "and it is at the left edge");
        Assert.That(GreenInView(sphere), Is.GreaterThan(GreenInView(point)), "the sphere test draws more of the heads");
    }
}
