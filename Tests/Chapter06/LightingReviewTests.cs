using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.10 Lighting Review: the good settings.</summary>
[TestOf(typeof(LightingReview))]
public sealed class LightingReviewTests
{
    [TestCase(0)]
    [TestCase(360)]
    public void LightingReviewGoodSettings(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var light = new OracleLight { Position = (camera.DirectionToEye(new V3(1, 1, 0)), 0), Ambient = Black, Diffuse = White, Specular = White };
        OracleMaterial Coloured(V3 c) => new() { Ambient = c, Diffuse = c, Specular = White, Shininess = 32 };
        var oracle = new GouraudOracle(camera, new LightModel(),
            OracleMesh.Plane("floor", 10, -0.01f, 0, Coloured(new V3(0.4, 0.4, 0.4)), [light]),
            OracleMesh.From("torus", Primitives.TorusTriangles(), new V3(0, 2.5, -2), Coloured(Green), [light]),
            OracleMesh.From("sphere", Primitives.SphereTriangles(2), new V3(2.5, 1, -0.5), Coloured(Red), [light]),
            OracleMesh.From("cube", Primitives.CubeTriangles(), new V3(-1, 0.5, 0.5), Coloured(Blue), [light]));
        CheckProbes("lighting-review", frame, oracle,
            Probe.Floor(-4, -3), Probe.Object("cube", -1, 1.5, 0.5), Probe.Object("sphere", 2.5, 1.6, -1.2), Probe.Object("sphere", 2.5, 1.6, 0.2));
    }
}
