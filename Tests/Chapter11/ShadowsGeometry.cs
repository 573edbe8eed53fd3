using GameApplication.Chapters.C11_AdvancedTopics;
using GameFramework;
using GameFramework.Imaging;
using Math_Implementation;

namespace Tests.Chapter11;

/// <summary>The shadow scenes' set as plain maths, for probes: where a world point lands on screen, and what a
/// ray meets (the head's triangles and the pillar's box), independent of GL.</summary>
static class ShadowsGeometry
{
    public static readonly EdgeMesh Head = new(ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject)).Positions, ShadowStage.HeadModel);

    /// <summary>The pixel (column, row from the top) of a world point seen with the stage's camera.</summary>
    public static (int X, int Y) ToPixel(Vector3 world, Vector3 eye, Vector3 target, int width = 400, int height = 300)
    {
        var projection = Matrix4.Perspective(ShadowStage.FieldOfView, width / (float)height, ShadowStage.Near, ShadowStage.Far);
        Vector3 ndc = Matrix4.MultiplyPoint(projection * ShadowStage.View(eye, target), world);
        return ((int)MathF.Floor((ndc.X + 1) * 0.5f * width), (int)MathF.Floor((1 - ndc.Y) * 0.5f * height));
    }

    /// <summary>Whether the open segment from <paramref name="from"/> to <paramref name="to"/> meets the head or the pillar.</summary>
    public static bool Blocked(Vector3 from, Vector3 to)
    {
        Vector3 d = to - from;
        for (int t = 0; t < Head.TriangleCount; t++)
        {
            float? hit = RayTriangle(from, d, Head.Vertices[Head.Triangles[t * 3]], Head.Vertices[Head.Triangles[t * 3 + 1]], Head.Vertices[Head.Triangles[t * 3 + 2]]);
            if (hit is > 1e-4f and < 1 - 1e-4f) return true;
        }
        return RayBox(from, d, ShadowStage.PillarCentre - ShadowStage.PillarHalfSize, ShadowStage.PillarCentre + ShadowStage.PillarHalfSize) is > 1e-4f and < 1 - 1e-4f;
    }

    /// <summary>Möller–Trumbore: the ray parameter of the hit, or null.</summary>
    public static float? RayTriangle(Vector3 o, Vector3 d, Vector3 a, Vector3 b, Vector3 c)
    {
        Vector3 e1 = b - a, e2 = c - a, p = Vector3.Cross(d, e2);
        float det = Vector3.Dot(e1, p);
        if (MathF.Abs(det) < 1e-12f) return null;
        Vector3 s = o - a;
        float u = Vector3.Dot(s, p) / det;
        if (u < 0 || u > 1) return null;
        Vector3 q = Vector3.Cross(s, e1);
        float v = Vector3.Dot(d, q) / det;
        if (v < 0 || u + v > 1) return null;
        return Vector3.Dot(e2, q) / det;
    }

    /// <summary>Slab test: the entry parameter of the ray into the box, or null.</summary>
    public static float? RayBox(Vector3 o, Vector3 d, Vector3 min, Vector3 max)
    {
        float near = float.NegativeInfinity, far = float.PositiveInfinity;
        float[] oo = [o.X, o.Y, o.Z], dd = [d.X, d.Y, d.Z], lo = [min.X, min.Y, min.Z], hi = [max.X, max.Y, max.Z];
        for (int i = 0; i < 3; i++)
        {
            if (MathF.Abs(dd[i]) < 1e-12f) { if (oo[i] < lo[i] || oo[i] > hi[i]) return null; continue; }
            float t1 = (lo[i] - oo[i]) / dd[i], t2 = (hi[i] - oo[i]) / dd[i];
            near = MathF.Max(near, MathF.Min(t1, t2));
            far = MathF.Min(far, MathF.Max(t1, t2));
        }
        return near <= far && far > 0 ? MathF.Max(near, 0) : null;
    }

    /// <summary>The light's marker is drawn where our projection of the light lands: the 3×3 pixels there are its
    /// unlit yellow.</summary>
    public static void AssertLightMarkerAt(RgbaImage image, Vector3 light, Vector3 eye, Vector3 target, string what)
    {
        var (x, y) = ToPixel(light, eye, target, image.Width, image.Height);
        Assert.That(x >= 1 && y >= 1 && x < image.Width - 1 && y < image.Height - 1, Is.True, $"{what}: the light {light} projects to ({x},{y}), inside the frame");
        var (mr, mg, mb) = ShadowStage.MarkerColour;
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++)
            {
                var (r, g, b, _) = image[x + dx, y + dy];
                Assert.That(Math.Abs(r - mr * 255) <= 3 && Math.Abs(g - mg * 255) <= 3 && Math.Abs(b - mb * 255) <= 3, Is.True,
                    $"{what}: pixel ({x + dx},{y + dy}) at the light {light} is the marker's yellow, got ({r},{g},{b})");
            }
    }

    /// <summary>
    /// The cue "the shadow falls away from the light": floor points beyond the head on the far side from the light
    /// (around where the shadow matrix puts the head's centre) that our ray casts find in shadow are darker (all below 0.6×) in the
    /// picture than the floor points mirrored through the head's foot, on the light's side, that the light reaches.
    /// </summary>
    public static void AssertShadowFallsAwayFromTheLight(RgbaImage image, Vector3 light, Vector3 eye, Vector3 target, string what)
    {
        var foot = new Vector3(ShadowStage.HeadPosition.X, 0, ShadowStage.HeadPosition.Z);
        Vector3 away = ShadowMatrix.ShadowOf(ShadowStage.FloorPlane, new Vector4(light, 1), ShadowStage.HeadPosition) - foot;
        var across = Vector3.Normalize(Vector3.Cross(away, Vector3.UnitY));
        var far = new List<int>();
        var near = new List<int>();
        for (float k = 0.6f; k <= 1.31f; k += 0.1f)
            for (float side = -0.4f; side <= 0.41f; side += 0.2f)
                foreach (int sign in new[] { 1, -1 })
                {
                    Vector3 p = foot + away * (sign * k) + across * side;
                    if (MathF.Abs(p.X) > ShadowStage.FloorHalfSize - 0.1f || MathF.Abs(p.Z) > ShadowStage.FloorHalfSize - 0.1f) continue;
                    if (Blocked(eye, p)) continue;
                    var pixel = ToPixel(p, eye, target, image.Width, image.Height);
                    if (pixel.X < 0 || pixel.Y < 0 || pixel.X >= image.Width || pixel.Y >= image.Height) continue;
                    bool shadowed = Blocked(p, light);
                    if (sign > 0 && shadowed) far.Add(Brightest(image, pixel));
                    if (sign < 0 && !shadowed) near.Add(Brightest(image, pixel));
                }
        Assert.That(far, Has.Count.GreaterThanOrEqualTo(3), $"{what}: floor points in the shadow beyond the head, away from the light {light}");
        Assert.That(near, Has.Count.GreaterThanOrEqualTo(3), $"{what}: lit floor points on the light's side of the head");
        Assert.That(far.Max(), Is.LessThan(near.Min() * 0.6f),
            $"{what}: the floor away from the light (brightest {far.Max()} of {far.Count}) is in shadow, the floor towards it (darkest {near.Min()} of {near.Count}) is lit");
    }

    public static int Brightest(RgbaImage image, (int X, int Y) p)
    {
        var (r, g, b, _) = image[p.X, p.Y];
        return Math.Max(r, Math.Max(g, b));
    }

    public static bool IsGrey(RgbaImage image, (int X, int Y) p, int tolerance = 20)
    {
        var (r, g, b, _) = image[p.X, p.Y];
        return Math.Abs(r - g) <= tolerance && Math.Abs(g - b) <= tolerance && Math.Abs(r - b) <= tolerance;
    }
}
