using GameFramework;

namespace Tests.Chapter06;

/// <summary>A double-precision 3-vector for the oracle (independent of OpenTK and of the scenes).</summary>
public readonly record struct V3(double X, double Y, double Z)
{
    public static V3 operator +(V3 a, V3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
    public static V3 operator -(V3 a, V3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
    public static V3 operator -(V3 a) => new(-a.X, -a.Y, -a.Z);
    public static V3 operator *(V3 a, double s) => new(a.X * s, a.Y * s, a.Z * s);
    /// <summary>Component-wise product (for colours).</summary>
    public static V3 operator *(V3 a, V3 b) => new(a.X * b.X, a.Y * b.Y, a.Z * b.Z);
    public double Dot(V3 b) => X * b.X + Y * b.Y + Z * b.Z;
    public V3 Cross(V3 b) => new(Y * b.Z - Z * b.Y, Z * b.X - X * b.Z, X * b.Y - Y * b.X);
    public double Length => Math.Sqrt(Dot(this));
    public V3 Normalized => this * (1 / Length);
    public V3 Clamped => new(Math.Clamp(X, 0, 1), Math.Clamp(Y, 0, 1), Math.Clamp(Z, 0, 1));
    public (int R, int G, int B) ToBytes() => ((int)Math.Round(Math.Clamp(X, 0, 1) * 255), (int)Math.Round(Math.Clamp(Y, 0, 1) * 255), (int)Math.Round(Math.Clamp(Z, 0, 1) * 255));
    public override string ToString() => $"({X:0.###}, {Y:0.###}, {Z:0.###})";
}

/// <summary>A material's colours (RGB; alpha plays no part here) and shininess. Defaults are GL's.</summary>
public sealed record OracleMaterial
{
    public V3 Ambient { get; init; } = new(0.2, 0.2, 0.2);
    public V3 Diffuse { get; init; } = new(0.8, 0.8, 0.8);
    public V3 Specular { get; init; } = new(0, 0, 0);
    public V3 Emission { get; init; } = new(0, 0, 0);
    public double Shininess { get; init; }
    public static readonly OracleMaterial Default = new();
}

/// <summary>One light, with its position (w = 0: a direction toward the light) and spot direction already in
/// eye space, as GL stores them. Defaults are GL's for lights other than Light0.</summary>
public sealed record OracleLight
{
    public (V3 Xyz, double W) Position { get; init; } = (new V3(0, 0, 1), 0);
    public V3 Ambient { get; init; } = new(0, 0, 0);
    public V3 Diffuse { get; init; } = new(0, 0, 0);
    public V3 Specular { get; init; } = new(0, 0, 0);
    public V3 SpotDirection { get; init; } = new(0, 0, -1);
    public double SpotExponent { get; init; }
    public double SpotCutoff { get; init; } = 180;
    public double Constant { get; init; } = 1;
    public double Linear { get; init; }
    public double Quadratic { get; init; }
}

/// <summary>The lighting model (section 1.6.9, the GL 2.1 specification's equation 2.1).</summary>
public sealed record LightModel
{
    public V3 GlobalAmbient { get; init; } = new(0.2, 0.2, 0.2);
    public bool LocalViewer { get; init; }
}

/// <summary>
/// The fixed-function lighting equation, evaluated at one vertex in eye space:
/// <c>c = e + a_m·a_global + Σ att·spot·(a_m·a_l + max(N·L,0)·d_m·d_l + f·max(N·H,0)^shininess·s_m·s_l)</c>,
/// each channel clamped to [0, 1].
/// </summary>
public static class LightingEquation
{
    public static V3 Evaluate(V3 vertexEye, V3 normalEye, OracleMaterial m, IEnumerable<OracleLight> lights, LightModel model)
    {
        V3 n = normalEye.Normalized;
        V3 c = m.Emission + m.Ambient * model.GlobalAmbient;
        foreach (var light in lights)
        {
            V3 toLight;
            double attenuation = 1;
            if (light.Position.W == 0)
            {
                toLight = light.Position.Xyz.Normalized;
            }
            else
            {
                V3 p = light.Position.Xyz * (1 / light.Position.W);
                V3 d = p - vertexEye;
                double dist = d.Length;
                toLight = d * (1 / dist);
                attenuation = 1 / (light.Constant + light.Linear * dist + light.Quadratic * dist * dist);
            }
            double spot = 1;
            if (light.SpotCutoff != 180)
            {
                double cos = (-toLight).Dot(light.SpotDirection.Normalized);
                spot = cos >= Math.Cos(light.SpotCutoff * Math.PI / 180) ? Math.Pow(Math.Max(cos, 0), light.SpotExponent) : 0;
            }
            double nDotL = n.Dot(toLight);
            V3 term = m.Ambient * light.Ambient + m.Diffuse * light.Diffuse * Math.Max(nDotL, 0);
            if (nDotL > 0)
            {
                V3 toEye = model.LocalViewer ? (-vertexEye).Normalized : new V3(0, 0, 1);
                V3 h = (toLight + toEye).Normalized;
                double nDotH = Math.Max(n.Dot(h), 0);
                term += m.Specular * light.Specular * (m.Shininess == 0 ? 1 : Math.Pow(nDotH, m.Shininess));
            }
            c += term * (attenuation * spot);
        }
        return c.Clamped;
    }
}

/// <summary>
/// A perspective camera built from its own maths (gluLookAt and gluPerspective conventions), mapping world
/// points to eye space and to image pixels (rows top first, as <c>RgbaImage</c>) and back to rays.
/// </summary>
public sealed class OracleCamera
{
    readonly V3 eye, side, up, back;
    readonly double tanHalf, aspect;
    public int Width { get; }
    public int Height { get; }

    public OracleCamera(V3 eye, V3 target, V3 worldUp, double fovyDegrees, int width, int height)
    {
        this.eye = eye;
        V3 f = (target - eye).Normalized;
        side = f.Cross(worldUp).Normalized;
        up = side.Cross(f);
        back = -f;
        tanHalf = Math.Tan(fovyDegrees * Math.PI / 360);
        aspect = (double)width / height;
        Width = width;
        Height = height;
    }

    /// <summary>The orbit camera of 1.6.5 after <paramref name="frame"/> updates of 1/60 s at 30°/s.</summary>
    public static OracleCamera Orbit(int frame, int width = 400, int height = 300, double degreesPerSecond = 30, double angleY = -25, double distance = 10)
    {
        double ax = frame * degreesPerSecond / 60 * Math.PI / 180, ay = angleY * Math.PI / 180;
        var eye = new V3(distance * -Math.Sin(ax) * Math.Cos(ay), distance * -Math.Sin(ay), -distance * Math.Cos(ax) * Math.Cos(ay));
        return new OracleCamera(eye, new V3(0, 0, 0), new V3(0, 1, 0), 60, width, height);
    }

    public V3 Eye => eye;

    public V3 ToEye(V3 world)
    {
        V3 d = world - eye;
        return new V3(d.Dot(side), d.Dot(up), d.Dot(back));
    }

    public V3 DirectionToEye(V3 world) => new(world.Dot(side), world.Dot(up), world.Dot(back));

    /// <summary>The image position (x right, y down, pixel centres at +0.5) a world point projects to.</summary>
    public (double X, double Y) ToPixel(V3 world)
    {
        V3 e = ToEye(world);
        double ndcX = e.X / (-e.Z * tanHalf * aspect), ndcY = e.Y / (-e.Z * tanHalf);
        return ((ndcX + 1) / 2 * Width, (1 - ndcY) / 2 * Height);
    }

    /// <summary>The world-space ray through the centre of pixel (px, py).</summary>
    public (V3 Origin, V3 Direction) Ray(int px, int py)
    {
        double ndcX = (px + 0.5) / Width * 2 - 1, ndcY = 1 - (py + 0.5) / Height * 2;
        V3 dir = side * (ndcX * tanHalf * aspect) + up * (ndcY * tanHalf) - back;
        return (eye, dir.Normalized);
    }
}

/// <summary>One object for the probe: world-space triangles with per-vertex normals, its material and the
/// lights enabled while it is drawn.</summary>
public sealed record OracleMesh(string Name, V3[] Positions, V3[] Normals, OracleMaterial Material, OracleLight[] Lights)
{
    /// <summary>For a floor from <see cref="Plane"/>: its half size, height and cells per side, so a ray only
    /// needs the triangles of the cell it lands in.</summary>
    public (double HalfSize, double Y, int Cells)? Grid { get; init; }

    /// <summary><see cref="Primitives.PlaneTriangles"/> as a floor, with its cell layout for fast lookup.</summary>
    public static OracleMesh Plane(string name, float halfSize, float y, int subdiv, OracleMaterial material, OracleLight[] lights) =>
        From(name, Primitives.PlaneTriangles(halfSize, y, subdiv), new V3(0, 0, 0), material, lights) with { Grid = (halfSize, y, 1 << subdiv) };

    /// <summary>A <see cref="Primitives"/> triangle list moved by <paramref name="translate"/> (and uniformly scaled).</summary>
    public static OracleMesh From(string name, IReadOnlyList<PrimitiveVertex> triangles, V3 translate, OracleMaterial material, OracleLight[] lights, double scale = 1)
    {
        var p = triangles.Select(v => new V3(v.X, v.Y, v.Z) * scale + translate).ToArray();
        var n = triangles.Select(v => new V3(v.NX, v.NY, v.NZ)).ToArray();
        return new(name, p, n, material, lights);
    }
}

/// <summary>
/// Predicts a pixel of a Gouraud-shaded render without GL: casts the pixel's ray, finds the nearest
/// triangle of the given meshes, lights its three vertices with <see cref="LightingEquation"/> and
/// interpolates the clamped vertex colours with the hit's barycentric weights (perspective-correct, as GL
/// interpolates).
/// </summary>
public sealed class GouraudOracle(OracleCamera camera, LightModel model, params OracleMesh[] meshes)
{
    public OracleCamera Camera => camera;

    public sealed record Hit(string Mesh, V3 Point, V3 Colour);

    public Hit? Predict(int px, int py)
    {
        var (o, d) = camera.Ray(px, py);
        Hit? best = null;
        double bestT = double.MaxValue;
        foreach (var mesh in meshes)
        {
            foreach (int i in Candidates(mesh, o, d))
            {
                V3 a = mesh.Positions[i], b = mesh.Positions[i + 1], c = mesh.Positions[i + 2];
                // Back faces are culled in every lit scene here.
                V3 faceNormal = (b - a).Cross(c - a);
                if (faceNormal.Dot(d) >= 0) continue;
                if (!Intersect(o, d, a, b, c, out double t, out double u, out double v) || t >= bestT) continue;
                bestT = t;
                V3 Colour(int k) => LightingEquation.Evaluate(camera.ToEye(mesh.Positions[k]),
                    camera.DirectionToEye(mesh.Normals[k]), mesh.Material, mesh.Lights, model);
                V3 colour = Colour(i) * (1 - u - v) + Colour(i + 1) * u + Colour(i + 2) * v;
                best = new Hit(mesh.Name, o + d * t, colour);
            }
        }
        return best;
    }

    /// <summary>The first vertex of every triangle the ray may hit: all of them, or for a floor the two
    /// triangles of the cell under the ray's plane crossing and of the cells around it.</summary>
    static IEnumerable<int> Candidates(OracleMesh mesh, V3 o, V3 d)
    {
        if (mesh.Grid is not { } g)
        {
            for (int i = 0; i < mesh.Positions.Length; i += 3) yield return i;
            yield break;
        }
        if (Math.Abs(d.Y) < 1e-12) yield break;
        double t = (g.Y - o.Y) / d.Y;
        if (t <= 0) yield break;
        double step = 2 * g.HalfSize / g.Cells;
        int ci = (int)Math.Floor((o.X + d.X * t + g.HalfSize) / step), ck = (int)Math.Floor((o.Z + d.Z * t + g.HalfSize) / step);
        for (int k = ck - 1; k <= ck + 1; ++k)
            for (int i = ci - 1; i <= ci + 1; ++i)
                if (i >= 0 && k >= 0 && i < g.Cells && k < g.Cells)
                {
                    // PlaneTriangles emits row by row (k), cell by cell (i), two triangles each.
                    int first = (k * g.Cells + i) * 6;
                    yield return first;
                    yield return first + 3;
                }
    }

    /// <summary>Möller–Trumbore ray/triangle intersection; (u, v) are the weights of b and c.</summary>
    static bool Intersect(V3 o, V3 d, V3 a, V3 b, V3 c, out double t, out double u, out double v)
    {
        t = u = v = 0;
        V3 e1 = b - a, e2 = c - a, p = d.Cross(e2);
        double det = e1.Dot(p);
        if (Math.Abs(det) < 1e-12) return false;
        double inv = 1 / det;
        V3 s = o - a;
        u = s.Dot(p) * inv;
        if (u < 0 || u > 1) return false;
        V3 q = s.Cross(e1);
        v = d.Dot(q) * inv;
        if (v < 0 || u + v > 1) return false;
        t = e2.Dot(q) * inv;
        return t > 1e-6;
    }
}
