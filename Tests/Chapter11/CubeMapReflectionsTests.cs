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
        foreach (var (p, r) in BallPoints(200, -0.2f))
        {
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

    /// <summary>
    /// The static sky: each face carries its name in big letters (and clouds, a sun, a checked ground). For points of
    /// the ball (reflected ray r = d − 2(d·n)n, our maths) and for the sky box behind it (the view ray), the face and
    /// texel GL's cube-map rule picks for that direction are looked up in the committed pictures: where the texel and
    /// its neighbours are inside a letter's stroke the pixel is the letters' colour, where none of them is the pixel
    /// is not — for the letters of at least three faces in the ball and of −Z behind it.
    /// </summary>
    [Test]
    public void TheSkyBallShowsEachFacesLettersWhereItsReflectedRayPoints()
    {
        var faces = AssetGen.SurfaceAssets.SkyFaces.Select(f => SurfacesProbe.Asset(f.Name)).ToArray();
        var image = TestRender.Frame("cube-map-sky", 0, W, H);
        var view = CubeMapReflections.View;
        var projection = Matrix4.Perspective(CubeMapReflections.FieldOfView, W / (float)H, 0.1f, 100);
        var letters = new Dictionary<string, (int Seen, int Right)>();
        int plain = 0, plainWrong = 0;
        void Probe(Vector3 direction, (int X, int Y) pixel, string where)
        {
            var (face, x, y) = CubeTexel(direction);
            int inside = 0, count = 0;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++, count++)
                    if (IsLetter(faces[face][Math.Clamp(x + dx, 0, 127), Math.Clamp(y + dy, 0, 127)])) inside++;
            bool shows = IsLetter(image[pixel.X, pixel.Y]);
            if (inside == count)
            {
                string key = $"{where} {AssetGen.SurfaceAssets.SkyFaces[face].Label}";
                var (seen, right) = letters.GetValueOrDefault(key);
                letters[key] = (seen + 1, right + (shows ? 1 : 0));
            }
            else if (inside == 0 && !NearLetter(faces[face], x, y))
            {
                plain++;
                if (shows) plainWrong++;
            }
        }
        foreach (var (p, r) in BallPoints(400, -0.3f))
        {
            Vector3 ndc = Matrix4.MultiplyPoint(projection * view, p);
            Probe(r, TestRender.NdcToPixel(ndc.X, ndc.Y, W, H), "ball");
        }
        var inverse = Matrix4.Inverse(projection * view);
        for (int y = 2; y < H; y += 4)
            for (int x = 2; x < W; x += 4)
            {
                var far = inverse * new Vector4((x + 0.5f) / W * 2 - 1, 1 - (y + 0.5f) / H * 2, 1, 1);
                Vector3 d = Vector3.Normalize(new Vector3(far.X / far.W, far.Y / far.W, far.Z / far.W) - CubeMapReflections.Eye);
                // Rays that miss the ball (with a margin) see the sky box.
                Vector3 toCentre = -CubeMapReflections.Eye;
                float along = Vector3.Dot(toCentre, d);
                if ((toCentre - d * along).Length < CubeMapReflections.BallRadius + 0.1f) continue;
                Probe(d, (x, y), "sky");
            }
        var report = string.Join(", ", letters.OrderBy(l => l.Key).Select(l => $"{l.Key} {l.Value.Right}/{l.Value.Seen}"));
        Assert.That(letters.Count(l => l.Key.StartsWith("ball", StringComparison.Ordinal) && l.Value.Seen >= 10), Is.GreaterThanOrEqualTo(3), $"the ball reflects the letters of three faces: {report}");
        Assert.That(letters.GetValueOrDefault("sky -Z").Seen, Is.GreaterThan(50), $"the sky box shows −Z behind the ball: {report}");
        Assert.Multiple(() =>
        {
            foreach (var (key, (seen, right)) in letters.Where(l => l.Value.Seen >= 10))
                Assert.That(right, Is.GreaterThanOrEqualTo(seen * 85 / 100), $"{key}: {report}");
            Assert.That(plain, Is.GreaterThan(1000));
            Assert.That(plainWrong, Is.LessThan(plain / 100), $"{plainWrong} of {plain} pixels away from every letter show the letters' colour");
        });
    }

    /// <summary>Points of the ball on a grid of <paramref name="around"/> × <paramref name="around"/>/2 angles that face
    /// the eye (cos ≤ <paramref name="facing"/>, so not at the rim), each with its reflected view ray r = d − 2(d·n)n.</summary>
    static IEnumerable<(Vector3 Point, Vector3 Reflected)> BallPoints(int around, float facing)
    {
        for (int i = 0; i < around; i++)
            for (int j = 1; j < around / 2; j++)
            {
                float phi = i * MathF.PI * 2 / around, theta = j * MathF.PI / (around / 2);
                var n = new Vector3(MathF.Sin(theta) * MathF.Cos(phi), MathF.Cos(theta), MathF.Sin(theta) * MathF.Sin(phi));
                Vector3 p = n * CubeMapReflections.BallRadius;
                Vector3 d = Vector3.Normalize(p - CubeMapReflections.Eye);
                if (Vector3.Dot(d, n) > facing) continue;
                yield return (p, d - n * (2 * Vector3.Dot(d, n)));
            }
    }

    static bool IsLetter((byte R, byte G, byte B, byte A) c)
    {
        var letter = AssetGen.SurfaceAssets.LetterColour;
        return Math.Abs(c.R - letter.R) <= 40 && Math.Abs(c.G - letter.G) <= 40 && Math.Abs(c.B - letter.B) <= 40;
    }

    /// <summary>Whether a letter texel is within 4 texels (the per-vertex interpolation of the reflection on the
    /// tessellated ball moves the picture by about that much).</summary>
    static bool NearLetter(RgbaImage face, int x, int y)
    {
        for (int dy = -4; dy <= 4; dy++)
            for (int dx = -4; dx <= 4; dx++)
                if (IsLetter(face[Math.Clamp(x + dx, 0, face.Width - 1), Math.Clamp(y + dy, 0, face.Height - 1)])) return true;
        return false;
    }

    /// <summary>The face (GL's order +X, −X, +Y, −Y, +Z, −Z) and texel (column, row from the picture's top) GL's
    /// cube-map rule selects for a direction: the major axis picks the face, (sc/|ma| + 1)/2 and (tc/|ma| + 1)/2 the texel
    /// (OpenGL 1.3, table 3.19).</summary>
    static (int Face, int X, int Y) CubeTexel(Vector3 r)
    {
        float ax = MathF.Abs(r.X), ay = MathF.Abs(r.Y), az = MathF.Abs(r.Z);
        (int face, float sc, float tc, float ma) = ax >= ay && ax >= az
            ? (r.X > 0 ? (0, -r.Z, -r.Y, ax) : (1, r.Z, -r.Y, ax))
            : ay >= az
                ? (r.Y > 0 ? (2, r.X, r.Z, ay) : (3, r.X, -r.Z, ay))
                : (r.Z > 0 ? (4, r.X, -r.Y, az) : (5, -r.X, -r.Y, az));
        int size = AssetGen.SurfaceAssets.SkySize;
        return (face, Math.Clamp((int)((sc / ma + 1) / 2 * size), 0, size - 1), Math.Clamp((int)((tc / ma + 1) / 2 * size), 0, size - 1));
    }
}
