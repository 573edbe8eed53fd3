using GameApplication.Chapters.C11_AdvancedTopics;
using GameHosting;
using GameFramework.Imaging;
using Math_Implementation;
using Tests.Support;

namespace Tests.Chapter11;

/// <summary>1.11.12: points of the ball whose reflected view ray (our maths: r = d − 2(d·n)n) points at a cube
/// show that cube's colour — for the cubes on every side, and after the ring has turned.</summary>
[TestOf(typeof(CubeMapReflections))]
public sealed class CubeMapReflectionsTests
{
    const int W = 800, H = 600;

    [TestCase(0)]
    [TestCase(90)]
    public void TheBallShowsTheCubeItsReflectedRayPointsAt(int frame)
    {
        var cubes = CubeMapReflections.Cubes(frame * SceneDriver.FixedTimestep);
        var view = CubeMapReflections.View;
        var projection = Matrix4.Perspective(CubeMapReflections.FieldOfView, W / (float)H, 0.1f, 100);
        var image = TestRender.Frame("cube-map", frame, W, H);
        var hits = new Dictionary<int, (int Seen, int Right)>();
        for (int i = 0; i < 200; i++)
            for (int j = 1; j < 100; j++)
            {
                float phi = i * MathF.PI * 2 / 200, theta = j * MathF.PI / 100;
                var n = new Vector3(MathF.Sin(theta) * MathF.Cos(phi), MathF.Cos(theta), MathF.Sin(theta) * MathF.Sin(phi));
                Vector3 p = n * CubeMapReflections.BallRadius;
                Vector3 d = Vector3.Normalize(p - CubeMapReflections.Eye);
                if (Vector3.Dot(d, n) > -0.2f) continue; // facing the eye, not at the rim
                Vector3 r = d - n * (2 * Vector3.Dot(d, n));
                // The cube map holds what the ball's centre sees: the ray starts there. Only hits well inside a cube count.
                int hit = -1;
                float nearest = float.MaxValue;
                for (int c = 0; c < cubes.Length; c++)
                {
                    var half = new Vector3(1, 1, 1) * (CubeMapReflections.CubeHalfSize * 0.6f);
                    if (ShadowsGeometry.RayBox(Vector3.Zero, r * 100, cubes[c].Centre - half, cubes[c].Centre + half) is float t && t < nearest)
                    { nearest = t; hit = c; }
                }
                if (hit < 0) continue;
                // Nothing of the real scene in front of that ball point (the ring's front cubes).
                Vector3 toEye = CubeMapReflections.Eye - p;
                if (cubes.Any(c => ShadowsGeometry.RayBox(p, toEye, c.Centre - new Vector3(0.5f, 0.5f, 0.5f), c.Centre + new Vector3(0.5f, 0.5f, 0.5f)) is < 1)) continue;
                Vector3 ndc = Matrix4.MultiplyPoint(projection * view, p);
                var (x, y) = TestRender.NdcToPixel(ndc.X, ndc.Y, W, H);
                var (cr, cg, cb) = cubes[hit].Colour;
                var (pr, pg, pb, _) = image[x, y];
                bool right = Math.Abs(pr - cr * 255) < 50 && Math.Abs(pg - cg * 255) < 50 && Math.Abs(pb - cb * 255) < 50;
                var (seen, ok) = hits.GetValueOrDefault(hit);
                hits[hit] = (seen + 1, ok + (right ? 1 : 0));
            }
        var report = string.Join(", ", hits.OrderBy(h => h.Key).Select(h => $"cube {h.Key} {h.Value.Right}/{h.Value.Seen}"));
        Assert.That(hits.Count(h => h.Value.Seen >= 3), Is.GreaterThanOrEqualTo(6), $"cubes on six sides are reflected: {report}");
        Assert.Multiple(() =>
        {
            foreach (var (cube, (seen, right)) in hits.Where(h => h.Value.Seen >= 3))
                Assert.That(right, Is.GreaterThanOrEqualTo(seen * 8 / 10), $"cube {cube} colour {cubes[cube].Colour}: {report}");
        });
    }
}
