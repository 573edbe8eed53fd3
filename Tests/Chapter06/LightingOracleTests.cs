using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>The oracle and its camera against the numbers the chapter's text and its projected centres work out (no GL).</summary>
public sealed class LightingOracleTests
{
    [Test]
    public void OracleReproducesTheBooksWorkedNumbers()
    {
        var up = new V3(0, 0.9063, 0.4226); // the floor normal in eye space for the orbit camera's 25° pitch
        var d1 = new OracleLight { Position = (new V3(0, 0.5, 0.5), 0), Ambient = Blue, Diffuse = Blue, Specular = White };
        Assert.That(Floor([d1]), Is.EqualTo((10, 10, 253)), "D1 floor");
        Assert.That(Floor([d1 with { Position = (new V3(0, -0.5, 0.5), 0) }]), Is.EqualTo((10, 10, 61)), "D2 floor");
        var red = new OracleLight { Position = (new V3(0, -0.5, 0.5), 0), Ambient = Red, Diffuse = Red, Specular = White };
        Assert.That(Floor([d1, red]), Is.EqualTo((61, 10, 253)), "D3 floor");
        var green = new OracleLight { Position = (new V3(1, 0, 0), 0), Ambient = Green, Diffuse = Green, Specular = White };
        Assert.That(Floor([d1, red, green]), Is.EqualTo((61, 61, 253)), "D4 floor");

        // MaterialColors sphere 1: ambient white, diffuse black under a red-ambient light: flat (255, 51, 51).
        var materialLight = new OracleLight { Position = (new V3(0, 1, 1), 0), Ambient = Red, Diffuse = Blue, Specular = White };
        var allAmbient = new OracleMaterial { Ambient = White, Diffuse = Black };
        Assert.That(LightingEquation.Evaluate(new V3(0, 0, -5), new V3(0, 0, 1), allAmbient, [materialLight], new LightModel()).ToBytes(),
            Is.EqualTo((255, 51, 51)));
        // Shininess 0: the specular is full wherever N·L > 0.
        var shiny0 = new OracleMaterial { Specular = White, Shininess = 0 };
        Assert.That(LightingEquation.Evaluate(new V3(0, 0, -5), new V3(0, 0.1, 1), shiny0, [materialLight], new LightModel()).ToBytes(),
            Is.EqualTo((255, 255, 255)));
        // The spot's default 180° cutoff is no spot at all; a cone of 15° cuts off at 15°.
        var spot = new OracleLight { Position = (new V3(0, 0, 0), 1), Diffuse = White, SpotCutoff = 15, SpotDirection = new V3(0, 0, -1) };
        var inside = LightingEquation.Evaluate(new V3(Math.Tan(14 * Math.PI / 180), 0, -1), new V3(0, 0, 1), OracleMaterial.Default, [spot], new LightModel { GlobalAmbient = Black });
        var outside = LightingEquation.Evaluate(new V3(Math.Tan(16 * Math.PI / 180), 0, -1), new V3(0, 0, 1), OracleMaterial.Default, [spot], new LightModel { GlobalAmbient = Black });
        Assert.That(inside.X, Is.GreaterThan(0.7));
        Assert.That(outside.X, Is.EqualTo(0));

        (int, int, int) Floor(OracleLight[] lights) =>
            LightingEquation.Evaluate(new V3(0, -3, -8), up, OracleMaterial.Default, lights, new LightModel()).ToBytes();
    }

    /// <summary>The oracle's camera maths against the projected centres computed independently for the 1.6 scenes at 800×600.</summary>
    [Test]
    public void CameraMathsMatchTheSpecsProjectedCentres()
    {
        var up = new V3(0, 1, 0);
        var staticCamera = new OracleCamera(new V3(0, 5, 10), new V3(0, 0, 0), up, 60, 800, 600);
        var orbit = OracleCamera.Orbit(0, 800, 600);
        var material = new OracleCamera(new V3(0, 5, -7), new V3(0, 0, 0), up, 60, 800, 600);
        var triangle = new OracleCamera(new V3(0, 0, 30), new V3(0, 0, 0), up, 60, 800, 600);
        (OracleCamera Camera, V3 Point, double X, double Y, string What)[] cases =
        [
            (staticCamera, new V3(0, 2.5, -2), 400, 163, "static: torus"), (staticCamera, new V3(2.5, 1, -0.5), 516, 248, "static: sphere"),
            (staticCamera, new V3(-1, 0.5, 0.5), 351, 289, "static: cube"), (staticCamera, new V3(0, 0, 0), 400, 300, "static: origin"),
            (orbit, new V3(2.5, 1, -0.5), 258, 260, "orbit: sphere"), (orbit, new V3(-1, 0.5, 0.5), 451, 266, "orbit: cube"),
            (orbit, new V3(0, 2.5, -2), 400, 196, "orbit: torus"),
            (material, new V3(-3, 1, 0), 594, 247, "material: sphere 1"), (material, new V3(0, 1, 0), 400, 247, "material: sphere 2"),
            (material, new V3(3, 1, 0), 206, 247, "material: sphere 3"),
            (triangle, new V3(-10, -10, -5), 252, 448, "triangle: red"), (triangle, new V3(20, -10, -5), 697, 448, "triangle: green"),
            (triangle, new V3(-10, 20, -5), 252, 3, "triangle: blue"),
        ];
        foreach (var (camera, point, x, y, what) in cases)
        {
            var (px, py) = camera.ToPixel(point);
            Assert.That(px, Is.EqualTo(x).Within(1.5), what);
            Assert.That(py, Is.EqualTo(y).Within(1.5), what);
        }
        Assert.That(orbit.Eye.Y, Is.EqualTo(4.226).Within(0.001));
        Assert.That(orbit.Eye.Z, Is.EqualTo(-9.063).Within(0.001));
    }
}
