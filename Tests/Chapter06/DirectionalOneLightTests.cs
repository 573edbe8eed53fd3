using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.5.1 Adding one light: a blue light set in Initialize is an eye-space direction.</summary>
[TestOf(typeof(DirectionalOneLight))]
public sealed class DirectionalOneLightTests
{
    [TestCase(0)]
    [TestCase(90)]
    public void DirectionalOneLight(int frame)
    {
        var oracle = TestScene(OracleCamera.Orbit(frame), 0, [D1Light]);
        CheckProbes("directional-one-light", frame, oracle,
            Probe.Floor(-4, -3), Probe.Floor(5.5, -2), Probe.Floor(0, -6),
            Probe.Object("cube", -1, 1.5, 0.5), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.5, 1.6, -1.2),
            Probe.Object("torus", 0.8, 2.5, -2.1));
    }

    /// <summary>
    /// The probes tell the book's mistakes from the right answer: a light set in Initialize taken as a world
    /// direction, or a torus with normalised-position normals, would predict colours the render does not have.
    /// </summary>
    [Test]
    public void ProbesDistinguishEyeSpaceLightsAndTrueTorusNormals()
    {
        var camera = OracleCamera.Orbit(90);
        var image = Render("directional-one-light", 90);
        var worldLight = D1Light with { Position = (camera.DirectionToEye(new V3(0, 0.5, 0.5)), 0) };
        var right = TestScene(camera, 0, [D1Light]);
        var wrong = TestScene(camera, 0, [worldLight]);
        var (x, y, hit) = FindPixel(right, Probe.Object("cube", -1, 0.5, -0.5));
        var wrongColour = wrong.Predict(x, y)!.Colour.ToBytes();
        TestContext.Out.WriteLine($"cube at ({x},{y}): eye-space light {hit.Colour.ToBytes()}, world-space light {wrongColour}, rendered {image[x, y]}");
        Assert.That(Math.Abs(image[x, y].B - wrongColour.B), Is.GreaterThan(20), "a world-space light would light the cube's face differently");

        // The lower inside of the torus ring faces up into the hole: lit from above with the true normal, dark
        // if the normal were the vertex position's direction from the torus centre.
        var frame0 = OracleCamera.Orbit(0);
        var torusTriangles = Primitives.TorusTriangles();
        var centre = new V3(0, 2.5, -2);
        var trueTorus = OracleMesh.From("torus", torusTriangles, centre, OracleMaterial.Default, [D1Light]);
        var positionNormals = trueTorus with { Normals = [.. trueTorus.Positions.Select(p => (p - centre).Normalized)] };
        var trueOracle = TestScene(frame0, 0, [D1Light]);
        var naive = new GouraudOracle(frame0, new LightModel(), positionNormals);
        var (tx, ty, trueHit) = FindPixel(trueOracle, Probe.Object("torus", 0, 2.5 - 0.62, -2));
        var naiveColour = naive.Predict(tx, ty)!.Colour.ToBytes();
        var torus = Render("directional-one-light", 0)[tx, ty];
        TestContext.Out.WriteLine($"torus inside at ({tx},{ty}) world {trueHit.Point}: true normals {trueHit.Colour.ToBytes()}, position normals {naiveColour}, rendered {torus}");
        Assert.That(torus.B, Is.EqualTo(trueHit.Colour.ToBytes().B).Within(Tolerance));
        Assert.That(Math.Abs(torus.B - naiveColour.B), Is.GreaterThan(40));
    }
}
