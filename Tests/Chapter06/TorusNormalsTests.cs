using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>The torus's normals: the true tube normals of <see cref="Primitives.Torus"/> beside the normals pointing away
/// from the centre that the book's screenshots show.</summary>
[TestOf(typeof(TorusNormals))]
public sealed class TorusNormalsTests
{
    /// <summary>
    /// Both tori against the oracle, each with its own normals, under the red light from world (0, -1, -1): on the true
    /// torus the front of the tube faces the camera at the top of the ring as at the bottom, so both are lit alike, and at the top
    /// the tube's side toward the hole faces down and is lit brighter still; on the book's torus the top's normals point up, away from the light
    /// (dark), the bottom's down toward it (bright), as in Independently Lit Objects' screenshot.
    /// </summary>
    [Test]
    public void TrueNormalsLightTheTubeNotTheRingsLowerHalf()
    {
        var camera = OracleCamera.Orbit(0);
        OracleLight[] light = [new() { Position = (camera.DirectionToEye(new V3(0, -1, -1)), 0), Ambient = Red, Diffuse = Red, Specular = White }];
        V3 trueCentre = new(1.3, 2.5, -2), bookCentre = new(-1.3, 2.5, -2);
        var torus = Primitives.TorusTriangles();
        var trueTorus = OracleMesh.From("true", torus, trueCentre, OracleMaterial.Default, light);
        var bookTorus = OracleMesh.From("book", torus, bookCentre, OracleMaterial.Default, light)
            with { Normals = [.. torus.Select(v => new V3(v.X, v.Y, v.Z).Normalized)] };
        var oracle = new GouraudOracle(camera, new LightModel(), trueTorus, bookTorus);
        Probe Top(string mesh, V3 c) => Probe.Object(mesh, c.X, c.Y + 0.8, c.Z - 0.2);
        Probe Bottom(string mesh, V3 c) => Probe.Object(mesh, c.X, c.Y - 0.8, c.Z - 0.2);
        Probe TopTowardTheHole(string mesh, V3 c) => Probe.Object(mesh, c.X, c.Y + 0.62, c.Z - 0.1);
        Probe[] probes = [Top("true", trueCentre), Bottom("true", trueCentre), TopTowardTheHole("true", trueCentre),
            Top("book", bookCentre), Bottom("book", bookCentre), TopTowardTheHole("book", bookCentre)];
        CheckProbes("torus-normals", 0, oracle, probes);

        var image = Render("torus-normals", 0);
        int R(Probe p) { var (x, y, _) = FindPixel(oracle, p); return image[x, y].R; }
        Assert.That(R(probes[0]), Is.EqualTo(R(probes[1])).Within(Visible.Levels), "true normals: the top of the ring's front lit like its bottom");
        Assert.That(R(probes[2]), Is.GreaterThan(150), "true normals: at the top of the ring the tube's side toward the hole faces down, into the light");
        Assert.That(R(probes[3]), Is.LessThan(80), "the book's normals: the top of the ring dark");
        Assert.That(R(probes[4]), Is.GreaterThan(200), "the book's normals: the bottom of the ring bright");
        Assert.That(R(probes[5]), Is.LessThan(80), "the book's normals: the same point dark, its normal pointing up");
    }
}
