using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework;
using GameHosting;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.11: the head's mirror image (every triangle mirrored about y = 0 by our maths) shows through the
/// mirror where the mirror is, and nowhere outside it.</summary>
[TestOf(typeof(PlanarReflection))]
public sealed class PlanarReflectionTests
{
    static readonly ObjMesh HeadMesh = ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));

    sealed record Probe((int X, int Y) Pixel, bool InMirror);

    /// <summary>Centres of the mirrored head's triangles that the eye sees (no other mirrored triangle, nor the
    /// mirrored ball, in front; no real object between the eye and the mirror's plane), with whether the line of
    /// sight crosses y = 0 inside the mirror. Those within 0.1 of the mirror's edge are left out.</summary>
    static List<Probe> Probes(int frame)
    {
        float seconds = frame * SceneDriver.FixedTimestep;
        var mirror = Matrix4.Scale(1, -1, 1);
        var head = new EdgeMesh(HeadMesh.Positions, PlanarReflection.HeadModel(seconds));
        var mirrored = head.Vertices.Select(v => Matrix4.MultiplyPoint(mirror, v)).ToArray();
        Vector3 eye = PlanarReflection.Eye, ball = PlanarReflection.BallAt(seconds);
        var probes = new List<Probe>();
        for (int t = 0; t < head.TriangleCount; t++)
        {
            Vector3 a = mirrored[head.Triangles[t * 3]], b = mirrored[head.Triangles[t * 3 + 1]], c = mirrored[head.Triangles[t * 3 + 2]];
            Vector3 centre = (a + b + c) / 3;
            Vector3 d = centre - eye;
            // Only triangles turned well towards the eye: a centre on the outline may be a pixel off the head.
            Vector3 n = head.FaceNormals[t];
            if (Vector3.Dot(new Vector3(n.X, -n.Y, n.Z), Vector3.Normalize(-d)) < 0.4f) continue;
            bool hidden = false;
            for (int u = 0; u < head.TriangleCount && !hidden; u++)
                if (u != t && ShadowsGeometry.RayTriangle(eye, d, mirrored[head.Triangles[u * 3]], mirrored[head.Triangles[u * 3 + 1]], mirrored[head.Triangles[u * 3 + 2]]) is > 0 and < 0.999f)
                    hidden = true;
            if (hidden || HitsSphere(eye, d, new Vector3(ball.X, -ball.Y, ball.Z), 0.36f, 1)) continue;

            float s = eye.Y / (eye.Y - centre.Y);
            Vector3 onPlane = eye + d * s;
            float edge = MathF.Max(MathF.Abs(onPlane.X), MathF.Abs(onPlane.Z));
            if (MathF.Abs(edge - PlanarReflection.MirrorHalfSize) < 0.1f) continue;
            // Real things between the eye and the plane would cover the spot.
            Vector3 toPlane = onPlane - eye;
            if (HitsSphere(eye, toPlane, ball, 0.36f, 1)) continue;
            if (new[] { PlanarReflection.RedCube, PlanarReflection.UnderCube }.Any(cube =>
                    ShadowsGeometry.RayBox(eye, toPlane, cube - new Vector3(0.31f, 0.31f, 0.31f), cube + new Vector3(0.31f, 0.31f, 0.31f)) is < 1)) continue;
            bool coveredByHead = false;
            for (int u = 0; u < head.TriangleCount && !coveredByHead; u++)
                if (ShadowsGeometry.RayTriangle(eye, toPlane, head.Vertices[head.Triangles[u * 3]], head.Vertices[head.Triangles[u * 3 + 1]], head.Vertices[head.Triangles[u * 3 + 2]]) is > 0 and < 1)
                    coveredByHead = true;
            if (coveredByHead) continue;

            // And big enough on screen that its centre is well inside it.
            var (pa, pb, pc) = (ToPixelF(a), ToPixelF(b), ToPixelF(c));
            if (MathF.Abs((pb.X - pa.X) * (pc.Y - pa.Y) - (pc.X - pa.X) * (pb.Y - pa.Y)) / 2 < 12) continue;
            var pixel = ToPixel(centre);
            if (pixel.X < 0 || pixel.Y < 0 || pixel.X >= TestRender.Width || pixel.Y >= TestRender.Height) continue;
            probes.Add(new Probe(pixel, edge < PlanarReflection.MirrorHalfSize));
        }
        return probes;
    }

    static bool HitsSphere(Vector3 o, Vector3 d, Vector3 centre, float radius, float maxT)
    {
        Vector3 oc = o - centre;
        float a = Vector3.Dot(d, d), b = 2 * Vector3.Dot(oc, d), c = Vector3.Dot(oc, oc) - radius * radius;
        float disc = b * b - 4 * a * c;
        if (disc < 0) return false;
        float t = (-b - MathF.Sqrt(disc)) / (2 * a);
        return t > 0 && t < maxT;
    }

    static (int X, int Y) ToPixel(Vector3 world)
    {
        var (x, y) = ToPixelF(world);
        return ((int)MathF.Floor(x), (int)MathF.Floor(y));
    }

    static (float X, float Y) ToPixelF(Vector3 world)
    {
        var projection = Matrix4.Perspective(60, TestRender.Width / (float)TestRender.Height, 0.1f, 100);
        Vector3 ndc = Matrix4.MultiplyPoint(projection * PlanarReflection.View, world);
        return ((ndc.X + 1) * 0.5f * TestRender.Width, (1 - ndc.Y) * 0.5f * TestRender.Height);
    }

    static bool Orange(GameFramework.Imaging.RgbaImage image, (int X, int Y) p)
    {
        var (r, _, b, _) = image[p.X, p.Y];
        return r > b + 15;
    }

    /// <summary>At frame 0 the mirrored chin hangs past the mirror's front edge; at 60 the ball hides most of that.</summary>
    [TestCase(0, 10)]
    [TestCase(60, 0)]
    public void TheMirroredHeadShowsInsideTheMirrorAndNowhereElse(int frame, int minimumOutside)
    {
        var probes = Probes(frame);
        var inside = probes.Where(p => p.InMirror).ToList();
        var outside = probes.Where(p => !p.InMirror).ToList();
        Assert.That(inside, Has.Count.GreaterThan(20), "mirrored head triangles seen through the mirror");
        Assert.That(outside, Has.Count.GreaterThanOrEqualTo(minimumOutside), "mirrored head triangles whose line of sight misses the mirror");

        var image = TestRender.Frame("planar-reflection", frame);
        Assert.Multiple(() =>
        {
            var notOrange = inside.Where(p => !Orange(image, p.Pixel)).Select(p => $"{p.Pixel} {image[p.Pixel.X, p.Pixel.Y]}").ToList();
            Assert.That(notOrange, Is.Empty, $"the head's colour (red above blue) in the mirror at {inside.Count} mirrored points");
            foreach (var p in outside) Pixels.AssertColor(image, p.Pixel.X, p.Pixel.Y, Pixels.CadetBlue, 0, "the sky outside the mirror");
        });
    }

    /// <summary>The probes off the mirror are where the mirrored head really would be: without the stencil it is there.</summary>
    [Test]
    public void WithoutTheStencilTheMirroredHeadHangsBelowTheMirror()
    {
        var outside = Probes(0).Where(p => !p.InMirror).ToList();
        Assert.That(outside, Has.Count.GreaterThan(10));
        var image = TestRender.Frame("planar-reflection-unclipped", 0);
        Assert.That(outside.Count(p => Orange(image, p.Pixel)), Is.GreaterThan(outside.Count * 3 / 4));
    }

    /// <summary>The yellow cube hangs under the mirror. Mirrored, it would stand above it, inside the mirror's
    /// outline: the clip plane at y = 0 is what keeps it out of the reflection.</summary>
    [Test]
    public void TheClipPlaneKeepsTheCubeUnderTheMirrorOutOfTheReflection()
    {
        var under = PlanarReflection.UnderCube;
        var pixel = ToPixel(new Vector3(under.X, -under.Y, under.Z));
        static bool Yellow((byte R, byte G, byte B, byte A) c) => c.R > 150 && c.G > 150 && c.B < 100;
        var clipped = TestRender.Frame("planar-reflection", 0);
        var unclipped = TestRender.Frame(() => new PlanarReflection(useStencil: true, useClipPlane: false), 0);
        Assert.Multiple(() =>
        {
            Assert.That(Yellow(clipped[pixel.X, pixel.Y]), Is.False, $"with the clip plane, {pixel}: {clipped[pixel.X, pixel.Y]}");
            Assert.That(Yellow(unclipped[pixel.X, pixel.Y]), Is.True, $"without it the mirrored cube is there, {pixel}: {unclipped[pixel.X, pixel.Y]}");
        });
    }
}
