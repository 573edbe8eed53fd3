using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>One vertex of a primitive: position, unit normal and texture coordinate.</summary>
public readonly record struct PrimitiveVertex(float X, float Y, float Z, float NX, float NY, float NZ, float U, float V);

/// <summary>
/// The book's "Additional Geometry" helper (1.6.5): immediate-mode cube, sphere, torus and floor with a
/// normal and a texture coordinate on every vertex, so the same shapes serve the lighting chapter (1.6)
/// and the texturing chapter (1.8). Every shape is emitted as <c>GL.Begin(Triangles)</c>, counter-clockwise
/// seen from outside, so back-face culling keeps the outside. The triangle lists are public (and cached)
/// for vertex-array code and for tests that check the normals without a GL context.
/// </summary>
public static class Primitives
{
    /// <summary>The book's <c>Cube()</c>: spans -1..1 on every axis, one flat normal per face,
    /// texture coordinates 0..1 on every face, v = 0 at the picture's top row (1.8.8), so a texture
    /// stands upright on the four side faces.</summary>
    public static void Cube() => Emit(CubeTriangles());

    /// <summary>The book's <c>DrawSphere(int ndiv = 2)</c>: a subdivided icosahedron of radius 1,
    /// 20·4^ndiv triangles, smooth normals (the unit position), spherical texture coordinates (u around Y,
    /// v = 0 at the top pole, the picture's top row as 1.8.8 has it, down to 1 at the bottom pole; triangles
    /// across the seam at -X carry u a little past 1, so use Repeat).</summary>
    /// <exception cref="ArgumentOutOfRangeException">ndiv is negative or above <see cref="MaxSphereSubdivision"/>.</exception>
    public static void DrawSphere(int ndiv = 2) => Emit(SphereTriangles(ndiv));

    /// <summary>
    /// The book's <c>Torus(ringRadius, tubeRadius, numc, numt)</c> (the Red Book torus): the ring lies in the
    /// XY plane around the Z axis. <paramref name="ringRadius"/> is how thick the tube is (the minor radius),
    /// <paramref name="tubeRadius"/> the distance from the centre to the middle of the tube (the major
    /// radius), <paramref name="numc"/> the sides of the tube's cross-section, <paramref name="numt"/> the
    /// segments around the ring. Normals are the true tube normals, not the normalised position.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">A radius is not positive, or numc &lt; 3, or numt &lt; 3.</exception>
    public static void Torus(float ringRadius = 0.2f, float tubeRadius = 0.8f, int numc = 6, int numt = 12) =>
        Emit(TorusTriangles(ringRadius, tubeRadius, numc, numt));

    /// <summary>
    /// A flat square in the XZ plane at height <paramref name="y"/>, from -halfSize to +halfSize, facing +Y,
    /// split into 4^subdiv quads (two triangles each) so per-vertex lighting can show a light pool on it.
    /// Texture coordinates run 0..1 across the whole square: u along +X, v along +Z, so v = 0 (the picture's
    /// top row, 1.8.8) is the far edge for a viewer on +Z looking down -Z.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">halfSize is not positive, or subdiv is outside 0..<see cref="MaxPlaneSubdivision"/>.</exception>
    public static void DrawPlane(float halfSize = 1.0f, float y = 0.0f, int subdiv = 0) =>
        Emit(PlaneTriangles(halfSize, y, subdiv));

    public const int MaxSphereSubdivision = 7;
    public const int MaxPlaneSubdivision = 9;

    /// <summary>Emits the triangles of a primitive between one Begin/End pair.</summary>
    public static void Emit(IReadOnlyList<PrimitiveVertex> triangles)
    {
        GL.Begin(PrimitiveType.Triangles);
        foreach (var v in triangles)
        {
            GL.Normal3(v.NX, v.NY, v.NZ);
            GL.TexCoord2(v.U, v.V);
            GL.Vertex3(v.X, v.Y, v.Z);
        }
        GL.End();
    }

    // ---------------------------------------------------------------------------------------------------
    // Geometry (no GL): every list holds whole triangles, three vertices each, CCW seen from outside.

    static PrimitiveVertex[]? cube;
    static readonly PrimitiveVertex[]?[] spheres = new PrimitiveVertex[MaxSphereSubdivision + 1][];
    static readonly Dictionary<(float, float, int, int), PrimitiveVertex[]> tori = [];
    static readonly Dictionary<(float, float, int), PrimitiveVertex[]> planes = [];
    static readonly Lock cacheLock = new();

    public static IReadOnlyList<PrimitiveVertex> CubeTriangles()
    {
        lock (cacheLock) return cube ??= BuildCube();
    }

    /// <exception cref="ArgumentOutOfRangeException">ndiv is negative or above <see cref="MaxSphereSubdivision"/>.</exception>
    public static IReadOnlyList<PrimitiveVertex> SphereTriangles(int ndiv = 2)
    {
        if (ndiv < 0 || ndiv > MaxSphereSubdivision)
            throw new ArgumentOutOfRangeException(nameof(ndiv), $"Primitives.DrawSphere: ndiv {ndiv} is outside 0..{MaxSphereSubdivision} (20·4^ndiv triangles)");
        lock (cacheLock) return spheres[ndiv] ??= BuildSphere(ndiv);
    }

    /// <exception cref="ArgumentOutOfRangeException">A radius is not positive, or numc &lt; 3, or numt &lt; 3.</exception>
    public static IReadOnlyList<PrimitiveVertex> TorusTriangles(float ringRadius = 0.2f, float tubeRadius = 0.8f, int numc = 6, int numt = 12)
    {
        if (!(ringRadius > 0) || !(tubeRadius > 0))
            throw new ArgumentOutOfRangeException(ringRadius > 0 ? nameof(tubeRadius) : nameof(ringRadius), $"Primitives.Torus: ringRadius {ringRadius} and tubeRadius {tubeRadius} must both be positive");
        if (numc < 3 || numt < 3)
            throw new ArgumentOutOfRangeException(numc < 3 ? nameof(numc) : nameof(numt), $"Primitives.Torus: numc {numc} and numt {numt} must both be at least 3");
        lock (cacheLock)
        {
            var key = (ringRadius, tubeRadius, numc, numt);
            if (!tori.TryGetValue(key, out var t)) tori[key] = t = BuildTorus(ringRadius, tubeRadius, numc, numt);
            return t;
        }
    }

    /// <exception cref="ArgumentOutOfRangeException">halfSize is not positive, or subdiv is outside 0..<see cref="MaxPlaneSubdivision"/>.</exception>
    public static IReadOnlyList<PrimitiveVertex> PlaneTriangles(float halfSize = 1.0f, float y = 0.0f, int subdiv = 0)
    {
        if (!(halfSize > 0))
            throw new ArgumentOutOfRangeException(nameof(halfSize), $"Primitives.DrawPlane: halfSize {halfSize} must be positive");
        if (subdiv < 0 || subdiv > MaxPlaneSubdivision)
            throw new ArgumentOutOfRangeException(nameof(subdiv), $"Primitives.DrawPlane: subdiv {subdiv} is outside 0..{MaxPlaneSubdivision} (4^subdiv quads)");
        lock (cacheLock)
        {
            var key = (halfSize, y, subdiv);
            if (!planes.TryGetValue(key, out var p)) planes[key] = p = BuildPlane(halfSize, y, subdiv);
            return p;
        }
    }

    static PrimitiveVertex[] BuildCube()
    {
        // Each face: outward normal n and in-face axes u, v with u × v = n, so (-u-v, +u-v, +u+v, -u+v)
        // runs counter-clockwise seen from outside; the side faces have v = +Y. Texture v runs the other
        // way (1.8.8: v = 0 is the picture's top row), so the top edge gets v = 0 and the picture stands upright.
        (float[] n, float[] u, float[] v)[] faces =
        [
            ([0, 0, 1], [1, 0, 0], [0, 1, 0]),    // +Z front
            ([0, 0, -1], [-1, 0, 0], [0, 1, 0]),  // -Z back
            ([1, 0, 0], [0, 0, -1], [0, 1, 0]),   // +X right
            ([-1, 0, 0], [0, 0, 1], [0, 1, 0]),   // -X left
            ([0, 1, 0], [1, 0, 0], [0, 0, -1]),   // +Y top
            ([0, -1, 0], [1, 0, 0], [0, 0, 1]),   // -Y bottom
        ];
        var result = new List<PrimitiveVertex>(36);
        foreach (var (n, u, v) in faces)
        {
            PrimitiveVertex Corner(float a, float b) => new(
                n[0] + a * u[0] + b * v[0], n[1] + a * u[1] + b * v[1], n[2] + a * u[2] + b * v[2],
                n[0], n[1], n[2], (a + 1) * 0.5f, (1 - b) * 0.5f);
            result.AddRange([Corner(-1, -1), Corner(1, -1), Corner(1, 1)]);
            result.AddRange([Corner(-1, -1), Corner(1, 1), Corner(-1, 1)]);
        }
        return [.. result];
    }

    // The Red Book's icosahedron.
    const double IcoX = 0.525731112119133606;
    const double IcoZ = 0.850650808352039932;
    static readonly double[][] IcoVertices =
    [
        [-IcoX, 0, IcoZ], [IcoX, 0, IcoZ], [-IcoX, 0, -IcoZ], [IcoX, 0, -IcoZ],
        [0, IcoZ, IcoX], [0, IcoZ, -IcoX], [0, -IcoZ, IcoX], [0, -IcoZ, -IcoX],
        [IcoZ, IcoX, 0], [-IcoZ, IcoX, 0], [IcoZ, -IcoX, 0], [-IcoZ, -IcoX, 0],
    ];
    static readonly int[][] IcoTriangles =
    [
        [0, 4, 1], [0, 9, 4], [9, 5, 4], [4, 5, 8], [4, 8, 1],
        [8, 10, 1], [8, 3, 10], [5, 3, 8], [5, 2, 3], [2, 7, 3],
        [7, 10, 3], [7, 6, 10], [7, 11, 6], [11, 0, 6], [0, 1, 6],
        [6, 1, 10], [9, 0, 11], [9, 11, 2], [9, 2, 5], [7, 2, 11],
    ];

    static PrimitiveVertex[] BuildSphere(int ndiv)
    {
        var result = new List<PrimitiveVertex>(60 << (2 * ndiv));
        // The classic index triples are clockwise seen from outside, so each is emitted as (b, a, c).
        foreach (var t in IcoTriangles)
            Subdivide(IcoVertices[t[1]], IcoVertices[t[0]], IcoVertices[t[2]], ndiv, result);
        return [.. result];
    }

    static void Subdivide(double[] a, double[] b, double[] c, int depth, List<PrimitiveVertex> result)
    {
        if (depth == 0)
        {
            AddSphereTriangle(a, b, c, result);
            return;
        }
        // Edge midpoints pushed out onto the unit sphere.
        double[] ab = Normalized(a[0] + b[0], a[1] + b[1], a[2] + b[2]);
        double[] bc = Normalized(b[0] + c[0], b[1] + c[1], b[2] + c[2]);
        double[] ca = Normalized(c[0] + a[0], c[1] + a[1], c[2] + a[2]);
        Subdivide(a, ab, ca, depth - 1, result);
        Subdivide(ab, b, bc, depth - 1, result);
        Subdivide(ca, bc, c, depth - 1, result);
        Subdivide(ab, bc, ca, depth - 1, result);
    }

    static void AddSphereTriangle(double[] a, double[] b, double[] c, List<PrimitiveVertex> result)
    {
        // Spherical mapping: u = longitude around Y (0.5 at +X, the wrap at -X), v = latitude from 0 at +Y
        // (the picture's top row, 1.8.8) to 1 at -Y.
        // A triangle that straddles the wrap gets its small u values lifted by 1, and a vertex at a pole
        // (where u is undefined) takes the mean u of the other two.
        double[] us = [Longitude(a), Longitude(b), Longitude(c)];
        double[][] p = [a, b, c];
        if (us.Max() - us.Min() > 0.5)
            for (int i = 0; i < 3; ++i) if (us[i] < 0.5) us[i] += 1.0;
        for (int i = 0; i < 3; ++i)
            if (Math.Abs(p[i][1]) > 1 - 1e-9) us[i] = (us[(i + 1) % 3] + us[(i + 2) % 3]) * 0.5;
        for (int i = 0; i < 3; ++i)
        {
            var q = p[i];
            float v = (float)(0.5 - Math.Asin(Math.Clamp(q[1], -1, 1)) / Math.PI);
            result.Add(new((float)q[0], (float)q[1], (float)q[2], (float)q[0], (float)q[1], (float)q[2], (float)us[i], v));
        }
    }

    static double Longitude(double[] q) => Math.Atan2(-q[2], q[0]) / (2 * Math.PI) + 0.5;

    static double[] Normalized(double x, double y, double z)
    {
        double len = Math.Sqrt(x * x + y * y + z * z);
        return [x / len, y / len, z / len];
    }

    static PrimitiveVertex[] BuildTorus(float ringRadius, float tubeRadius, int numc, int numt)
    {
        // The Red Book's parametrisation: s walks around the tube's cross-section (numc sides, offset by half
        // a side as in the book), t around the ring (numt segments).
        PrimitiveVertex At(int si, int ti)
        {
            double s = (si + 0.5) * 2 * Math.PI / numc;
            double t = ti * 2 * Math.PI / numt;
            double cs = Math.Cos(s), ss = Math.Sin(s), ct = Math.Cos(t), st = Math.Sin(t);
            double ring = tubeRadius + ringRadius * cs;
            // The true tube normal: from the centre line of the tube out to the surface.
            return new((float)(ring * ct), (float)(ring * st), (float)(ringRadius * ss),
                (float)(cs * ct), (float)(cs * st), (float)ss,
                (float)ti / numt, (float)si / numc);
        }

        var result = new List<PrimitiveVertex>(numc * numt * 6);
        for (int i = 0; i < numc; ++i)
        {
            for (int j = 0; j < numt; ++j)
            {
                // The Red Book's quad strip order (i+1, j), (i, j), (i, j+1), (i+1, j+1) is CCW from outside.
                var a = At(i + 1, j);
                var b = At(i, j);
                var c = At(i, j + 1);
                var d = At(i + 1, j + 1);
                result.AddRange([a, b, c]);
                result.AddRange([a, c, d]);
            }
        }
        return [.. result];
    }

    static PrimitiveVertex[] BuildPlane(float halfSize, float y, int subdiv)
    {
        int cells = 1 << subdiv;
        float step = 2 * halfSize / cells;
        var result = new List<PrimitiveVertex>(cells * cells * 6);
        PrimitiveVertex At(int i, int k)
        {
            float x = -halfSize + i * step, z = -halfSize + k * step;
            return new(x, y, z, 0, 1, 0, (float)i / cells, (float)k / cells);
        }
        for (int k = 0; k < cells; ++k)
        {
            for (int i = 0; i < cells; ++i)
            {
                // As the book's SubdivideQuad: (l,t), (l,b), (r,b) and (l,t), (r,b), (r,t), with t the far (-Z)
                // edge and b the near one, which is CCW seen from above.
                var lt = At(i, k);
                var lb = At(i, k + 1);
                var rb = At(i + 1, k + 1);
                var rt = At(i + 1, k);
                result.AddRange([lt, lb, rb]);
                result.AddRange([lt, rb, rt]);
            }
        }
        return [.. result];
    }
}
