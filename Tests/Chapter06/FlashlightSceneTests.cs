using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.4.5 Moving and rotating: the flashlight's scaled body parts need Normalize (1.6.8).</summary>
[TestOf(typeof(FlashlightScene))]
public sealed class FlashlightSceneTests
{
    /// <summary>
    /// Frame 0 of the flashlight (body angle 0, arm raised 35°, camera 70° round the orbit): the arm is a cube
    /// scaled (0.15, 0.15, 0.6), and with Normalize its top face takes the fill light (0.35 white from
    /// (-0.8, 1, -0.3)) at the face's true angle — a dim grey, not the white a 1/0.15-times-long normal gives.
    /// </summary>
    [Test]
    public void FlashlightArmIsLitWithUnitNormals()
    {
        const double armAngle = 35, bodyAngle = 0;
        var camera = OracleCamera.Orbit(70, W, H, degreesPerSecond: 60);
        V3 shoulder = new(0.5, 1.5, -4), armOffset = new(0.7, 1.2, 0);
        V3 Arm(V3 p) => shoulder + RotateY(armOffset + RotateX(new V3(0, 0, 0.6) + new V3(p.X * 0.15, p.Y * 0.15, p.Z * 0.6), armAngle), bodyAngle);
        V3 ArmNormal(V3 n) => RotateY(RotateX(new V3(n.X / 0.15, n.Y / 0.15, n.Z / 0.6), armAngle), bodyAngle).Normalized;
        V3 Torso(V3 p) => shoulder + RotateY(new V3(p.X * 0.5, p.Y * 1.5, p.Z * 0.3), bodyAngle);
        V3 TorsoNormal(V3 n) => RotateY(new V3(n.X / 0.5, n.Y / 1.5, n.Z / 0.3), bodyAngle).Normalized;
        var fill = new OracleLight { Position = (camera.DirectionToEye(new V3(-0.8, 1, -0.3)), 0), Diffuse = new V3(0.35, 0.35, 0.35) };
        var flashlight = new OracleLight
        {
            Position = (camera.ToEye(shoulder + RotateY(armOffset + RotateX(new V3(0, 0, 1.2), armAngle), bodyAngle)), 1),
            Diffuse = new V3(1, 1, 0.8), Specular = White, SpotCutoff = 20, SpotExponent = 4,
            SpotDirection = camera.DirectionToEye(RotateY(RotateX(new V3(0, 0, 1), armAngle), bodyAngle)),
        };
        var cube = Primitives.CubeTriangles();
        OracleMesh Part(string name, Func<V3, V3> place, Func<V3, V3> normal) => new(name,
            [.. cube.Select(v => place(new V3(v.X, v.Y, v.Z)))], [.. cube.Select(v => normal(new V3(v.NX, v.NY, v.NZ)))],
            OracleMaterial.Default, [fill, flashlight]);
        var oracle = new GouraudOracle(camera, new LightModel(), Part("arm", Arm, ArmNormal), Part("torso", Torso, TorsoNormal));
        var top = Probe.Object("arm", Arm(new V3(0, 1, 0)).X, Arm(new V3(0, 1, 0)).Y, Arm(new V3(0, 1, 0)).Z);
        CheckProbes("moving-lights-flashlight", 0, oracle, top, Probe.Object("torso", Torso(new V3(-1, 0.3, 0)).X, Torso(new V3(-1, 0.3, 0)).Y, Torso(new V3(-1, 0.3, 0)).Z));

        var (x, y, hit) = FindPixel(oracle, top);
        Assert.That(hit.Colour.ToBytes().R, Is.LessThan(160), "the arm's top face is grey with unit normals");
        Assert.That(Render("moving-lights-flashlight-unnormalized", 0)[x, y].R, Is.GreaterThan(250),
            "without Normalize the scaled normal is 6.7 long and the same face saturates");
    }
}
