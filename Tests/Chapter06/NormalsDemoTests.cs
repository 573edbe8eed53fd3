using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;
using Math_Implementation;

namespace Tests.Chapter06;

/// <summary>1.6.8 Normals: GetNormal's cross product.</summary>
[TestOf(typeof(NormalsDemo))]
public sealed class NormalsDemoTests
{
    [Test]
    public void GetNormalOfTheBooksTriangleIsUp()
    {
        var n = NormalsDemo.GetNormal(new Triangle(new Vector3(-3, 0, 2), new Vector3(2, 0, 0), new Vector3(-1, 0, -3)));
        Assert.That((n.X, n.Y, n.Z), Is.EqualTo((0f, 1f, 0f)));
    }

    /// <summary>
    /// The two cubes of the normals demo against the oracle: the same triangles, turned 30° about Y and 21° about X,
    /// one with the face normal <see cref="NormalsDemo.GetNormal"/> gives each triangle, one with each corner's normal
    /// pointing away from the centre. Lit by the white light from eye-space (-1, 2, 3) with ColorMaterial's grey, the
    /// face-normal cube's front face is one colour from corner to corner; the corner-normal cube's shades across it.
    /// </summary>
    [Test]
    public void FaceNormalsShadeAFaceFlatCornerNormalsShadeItSoft()
    {
        var camera = new OracleCamera(new V3(0, 2.5, 7), new V3(0, 0, 0), new V3(0, 1, 0), 60, W, H);
        OracleLight[] light = [new() { Position = (new V3(-1, 2, 3), 0), Diffuse = White, Specular = White }];
        var grey = new OracleMaterial { Ambient = new V3(0.7, 0.7, 0.75), Diffuse = new V3(0.7, 0.7, 0.75) };
        V3 Turn(V3 v) => RotateY(RotateX(v, 30 * 0.7), 30);
        var cube = Primitives.CubeTriangles();
        OracleMesh Cube(string name, double x, Func<PrimitiveVertex, V3> normal) => new(name,
            [.. cube.Select(v => Turn(new V3(v.X, v.Y, v.Z) * 0.9) + new V3(x, 0, 0))], [.. cube.Select(v => Turn(normal(v)))], grey, light);
        var oracle = new GouraudOracle(camera, new LightModel(),
            Cube("flat", -3.3, v => new V3(v.NX, v.NY, v.NZ)), Cube("soft", -1.1, v => new V3(v.X, v.Y, v.Z).Normalized));
        Probe OnFront(string mesh, double x, double u, double v) { var p = Turn(new V3(u, v, 1) * 0.9) + new V3(x, 0, 0); return Probe.Object(mesh, p.X, p.Y, p.Z); }
        Probe[] probes = [OnFront("flat", -3.3, -0.6, 0.6), OnFront("flat", -3.3, 0.6, -0.6), OnFront("soft", -1.1, -0.6, 0.6), OnFront("soft", -1.1, 0.6, -0.6)];
        CheckProbes("normals-face-vertex", 0, oracle, probes);
        var image = Render("normals-face-vertex", 0);
        int R(Probe p) { var (x, y, _) = FindPixel(oracle, p); return image[x, y].R; }
        Assert.That(R(probes[0]), Is.EqualTo(R(probes[1])).Within(1), "face normals: one colour across the face");
        Assert.That(Math.Abs(R(probes[2]) - R(probes[3])), Is.GreaterThan(Visible.Levels), "corner normals: the face shades from corner to corner");
    }
}
