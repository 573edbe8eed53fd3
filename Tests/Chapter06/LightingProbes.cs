using GameFramework;
using GameFramework.Imaging;
using Tests.Support;

namespace Tests.Chapter06;

/// <summary>
/// What the 1.6 scene fixtures share (no tests here): the book's lights and cameras written out again for
/// <see cref="GouraudOracle"/>, and probes — the expected colour of a pixel computed from light, material, normal and
/// eye values through the fixed-function equation, with no GL. Probe pixels are picked near chosen world points, away
/// from silhouettes and grid lines; every probe's prediction and render are written to the test output.
/// </summary>
public static class LightingProbes
{
    public const int W = 400, H = 300;

    public const int Tolerance = 3;

    public static readonly V3 White = new(1, 1, 1), Black = new(0, 0, 0), Red = new(1, 0, 0), Green = new(0, 1, 0),
        Blue = new(0, 0, 1), Yellow = new(1, 1, 0), Purple = new(1, 0, 1);

    public static readonly OracleLight D1Light = new() { Position = (new V3(0, 0.5, 0.5), 0), Ambient = Blue, Diffuse = Blue, Specular = White };

    public static readonly OracleLight D3Red = new() { Position = (new V3(0, -0.5, 0.5), 0), Ambient = Red, Diffuse = Red, Specular = White };

    public static readonly OracleLight D4Green = new() { Position = (new V3(1, 0, 0), 0), Ambient = Green, Diffuse = Green, Specular = White };

    public static OracleLight YellowPoint(OracleCamera camera, V3 world, double kc = 1, double kl = 0, double kq = 0) => new()
    {
        Position = (camera.ToEye(world), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
        Constant = kc, Linear = kl, Quadratic = kq,
    };

    public static V3 WorldDirection(OracleCamera camera, V3 eyeDirection)
    {
        // The camera's axes in world space are the rows of the view rotation; invert by projecting.
        V3 x = camera.DirectionToEye(new V3(1, 0, 0)), y = camera.DirectionToEye(new V3(0, 1, 0)), z = camera.DirectionToEye(new V3(0, 0, 1));
        return new V3(x.Dot(eyeDirection), y.Dot(eyeDirection), z.Dot(eyeDirection));
    }

    public static readonly OracleCamera MaterialCamera = new(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, W, H);

    public static readonly OracleLight MaterialLight = new() { Position = (new V3(0, 1, 1), 0), Ambient = Red, Diffuse = Blue, Specular = White };

    public static GouraudOracle ThreeSpheres(OracleLight light, LightModel model, params OracleMaterial[] materials) =>
        new(MaterialCamera, model, [.. Enumerable.Range(0, 3).Select(i =>
            OracleMesh.From($"sphere{i + 1}", Primitives.SphereTriangles(3), new V3(-3 + 3 * i, 1, 0), materials[i], [light]))]);

    public static Probe[] SphereProbes() =>
    [
        // Upper front (toward the camera at -Z), middle and lower part of each sphere.
        .. Enumerable.Range(0, 3).SelectMany(i => new[]
        {
            Probe.Object($"sphere{i + 1}", -3 + 3 * i, 1.75, -0.55),
            Probe.Object($"sphere{i + 1}", -3 + 3 * i + 0.3, 1.2, -0.95),
            Probe.Object($"sphere{i + 1}", -3 + 3 * i - 0.3, 0.45, -0.75),
        }),
    ];

    /// <summary>The test scene's floor, torus, sphere and cube, all in the default material, under the same lights.</summary>
    public static GouraudOracle TestScene(OracleCamera camera, int floorSubdiv, OracleLight[] lights) => new(camera, new LightModel(),
        OracleMesh.Plane("floor", 10, -0.01f, floorSubdiv, OracleMaterial.Default, lights),
        OracleMesh.From("torus", Primitives.TorusTriangles(), new V3(0, 2.5, -2), OracleMaterial.Default, lights),
        OracleMesh.From("sphere", Primitives.SphereTriangles(2), new V3(2.5, 1, -0.5), OracleMaterial.Default, lights),
        OracleMesh.From("cube", Primitives.CubeTriangles(), new V3(-1, 0.5, 0.5), OracleMaterial.Default, lights));

    /// <summary>A world point to probe near: on the floor (at y = -0.01) or on a named object's surface.</summary>
    public sealed record Probe(string Mesh, V3 Point)
    {
        public static Probe Floor(double x, double z) => new("floor", new V3(x, -0.01, z));
        public static Probe Object(string mesh, double x, double y, double z) => new(mesh, new V3(x, y, z));
    }

    public static void CheckProbes(string id, int frame, GouraudOracle oracle, params Probe[] probes)
    {
        var image = Render(id, frame);
        var failures = new List<string>();
        foreach (var probe in probes)
        {
            var (px, py, hit) = FindPixel(oracle, probe);
            var expected = hit.Colour.ToBytes();
            var (r, g, b, _) = image[px, py];
            string line = $"{id} frame {frame}: {probe.Mesh} near {probe.Point} -> pixel ({px},{py}) world {hit.Point}: predicted {expected}, rendered ({r},{g},{b})";
            TestContext.Out.WriteLine(line);
            if (Math.Abs(r - expected.R) > Tolerance || Math.Abs(g - expected.G) > Tolerance || Math.Abs(b - expected.B) > Tolerance)
                failures.Add(line);
        }
        Assert.That(failures, Is.Empty, string.Join("\n", failures));
    }

    /// <summary>
    /// The pixel nearest the probe's projection whose ray, and its eight neighbours' rays, hit the probe's
    /// mesh (so not on a silhouette), and — on the floor — at least 2 pixels from any grid line, which is
    /// drawn over the floor with colours of its own.
    /// </summary>
    public static (int X, int Y, GouraudOracle.Hit Hit) FindPixel(GouraudOracle oracle, Probe probe)
    {
        var (fx, fy) = oracle.Camera.ToPixel(probe.Point);
        int cx = (int)Math.Floor(fx), cy = (int)Math.Floor(fy);
        for (int radius = 0; radius <= 12; ++radius)
        {
            for (int dy = -radius; dy <= radius; ++dy)
            {
                for (int dx = -radius; dx <= radius; ++dx)
                {
                    if (Math.Max(Math.Abs(dx), Math.Abs(dy)) != radius) continue;
                    int x = cx + dx, y = cy + dy;
                    if (x < 1 || y < 1 || x >= W - 1 || y >= H - 1) continue;
                    var hit = oracle.Predict(x, y);
                    if (hit == null || hit.Mesh != probe.Mesh) continue;
                    if (probe.Mesh == "floor" && NearGridLine(oracle.Camera, hit.Point, x + 0.5, y + 0.5)) continue;
                    bool interior = true;
                    for (int ny = -1; ny <= 1 && interior; ++ny)
                        for (int nx = -1; nx <= 1 && interior; ++nx)
                            if ((nx != 0 || ny != 0) && oracle.Predict(x + nx, y + ny)?.Mesh != probe.Mesh) interior = false;
                    if (interior) return (x, y, hit);
                }
            }
        }
        throw new AssertionException($"no clean pixel of {probe.Mesh} near {probe.Point} (projects to {fx:0.0},{fy:0.0})");
    }

    public static bool NearGridLine(OracleCamera camera, V3 p, double px, double py)
    {
        double lineX = Math.Round(p.X * 2) / 2, lineZ = Math.Round(p.Z * 2) / 2;
        var (ax, ay) = camera.ToPixel(new V3(lineX, 0, p.Z));
        var (bx, by) = camera.ToPixel(new V3(p.X, 0, lineZ));
        return Math.Sqrt((ax - px) * (ax - px) + (ay - py) * (ay - py)) < 2.0 || Math.Sqrt((bx - px) * (bx - px) + (by - py) * (by - py)) < 2.0;
    }

    public static (int X, int Y) Pixel(OracleCamera camera, V3 world)
    {
        var (x, y) = camera.ToPixel(world);
        return ((int)Math.Floor(x), (int)Math.Floor(y));
    }

    /// <summary>A rotation about the axis by degrees, counter-clockwise looking down it (GL.Rotate's sense).</summary>
    public static V3 RotateX(V3 v, double degrees)
    {
        double a = degrees * Math.PI / 180, c = Math.Cos(a), s = Math.Sin(a);
        return new V3(v.X, c * v.Y - s * v.Z, s * v.Y + c * v.Z);
    }

    /// <summary>A rotation about the axis by degrees, counter-clockwise looking down it (GL.Rotate's sense).</summary>
    public static V3 RotateY(V3 v, double degrees)
    {
        double a = degrees * Math.PI / 180, c = Math.Cos(a), s = Math.Sin(a);
        return new V3(c * v.X + s * v.Z, v.Y, -s * v.X + c * v.Z);
    }

    /// <summary>A catalogue scene's frame at the probes' size (rendered once per run).</summary>
    public static RgbaImage Render(string id, int frame) => TestRender.Frame(id, frame, W, H);
}
