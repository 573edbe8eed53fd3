using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.11: <c>GLGeometry.DrawSphere(ndiv)</c>, the Red Book's unit sphere: an icosahedron whose triangles
/// are split into four <paramref name="ndiv"/> times, new vertices pushed back onto the sphere, giving
/// 20·4^ndiv triangles. The Red Book's index triples are clockwise seen from outside; they are reversed
/// here so the sphere's outside faces the front (culling comes in later chapters).
/// </summary>
public static class GLGeometry
{
    const float X = 0.525731112119133606f, Z = 0.850650808352039932f;

    static readonly float[][] Icosahedron =
    [
        [-X, 0, Z], [X, 0, Z], [-X, 0, -Z], [X, 0, -Z],
        [0, Z, X], [0, Z, -X], [0, -Z, X], [0, -Z, -X],
        [Z, X, 0], [-Z, X, 0], [Z, -X, 0], [-Z, -X, 0],
    ];

    static readonly int[][] Faces =
    [
        [1, 4, 0], [4, 9, 0], [4, 5, 9], [8, 5, 4], [1, 8, 4], [1, 10, 8], [10, 3, 8], [8, 3, 5], [3, 2, 5], [3, 7, 2],
        [3, 10, 7], [10, 6, 7], [6, 11, 7], [6, 0, 11], [6, 1, 0], [10, 1, 6], [11, 0, 9], [2, 11, 9], [5, 2, 9], [11, 2, 7],
    ];

    static readonly Dictionary<int, float[]> Cache = [];

    /// <summary>Draws the unit sphere at the origin; the normal of each vertex is its position.</summary>
    public static void DrawSphere(int ndiv)
    {
        if (ndiv < 0 || ndiv > 6) throw new ArgumentOutOfRangeException(nameof(ndiv), ndiv, "subdivisions must be 0..6");
        float[] v = Triangles(ndiv);
        GL.Begin(PrimitiveType.Triangles);
        for (int i = 0; i < v.Length; i += 3)
        {
            GL.Normal3(v[i], v[i + 1], v[i + 2]);
            GL.Vertex3(v[i], v[i + 1], v[i + 2]);
        }
        GL.End();
    }

    /// <summary>The sphere's vertices, three floats each, three vertices per triangle.</summary>
    public static float[] Triangles(int ndiv)
    {
        lock (Cache)
        {
            if (Cache.TryGetValue(ndiv, out var cached)) return cached;
            var list = new List<float>();
            foreach (var f in Faces) Subdivide(Icosahedron[f[0]], Icosahedron[f[1]], Icosahedron[f[2]], ndiv, list);
            return Cache[ndiv] = [.. list];
        }
    }

    static void Subdivide(float[] v1, float[] v2, float[] v3, int depth, List<float> into)
    {
        if (depth == 0)
        {
            into.AddRange(v1); into.AddRange(v2); into.AddRange(v3);
            return;
        }
        float[] v12 = Midpoint(v1, v2), v23 = Midpoint(v2, v3), v31 = Midpoint(v3, v1);
        Subdivide(v1, v12, v31, depth - 1, into);
        Subdivide(v2, v23, v12, depth - 1, into);
        Subdivide(v3, v31, v23, depth - 1, into);
        Subdivide(v12, v23, v31, depth - 1, into);
    }

    static float[] Midpoint(float[] a, float[] b)
    {
        float x = a[0] + b[0], y = a[1] + b[1], z = a[2] + b[2];
        float len = MathF.Sqrt(x * x + y * y + z * z);
        return [x / len, y / len, z / len];
    }
}
