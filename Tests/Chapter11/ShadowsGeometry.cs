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
