using GameApplication;
using GameFramework;
using Tests.Support;
using GameFramework.Imaging;

namespace Tests.Chapter06;

/// <summary>
/// Renders of the 1.6 light and material scenes held against <see cref="GouraudOracle"/>: the expected colour
/// of a pixel is computed from the book's light, material, normal and eye values written out again here,
/// through the fixed-function equation, with no GL. Probe pixels are picked near chosen world points, away
/// from silhouettes and grid lines; every probe's prediction and render are written to the test output.
/// </summary>
public class LightingModelTests
{
    const int W = 400, H = 300;
    const int Tolerance = 3;

    static readonly V3 White = new(1, 1, 1), Black = new(0, 0, 0), Red = new(1, 0, 0), Green = new(0, 1, 0),
        Blue = new(0, 0, 1), Yellow = new(1, 1, 0), Purple = new(1, 0, 1);

    // ---------------------------------------------------------------------------------------------------
    // The oracle against the numbers the chapter's own text works out.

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

    // ---------------------------------------------------------------------------------------------------
    // Directional lights (1.6.5.1): lights set in Initialize are in eye space.

    static readonly OracleLight D1Light = new() { Position = (new V3(0, 0.5, 0.5), 0), Ambient = Blue, Diffuse = Blue, Specular = White };
    static readonly OracleLight D3Red = new() { Position = (new V3(0, -0.5, 0.5), 0), Ambient = Red, Diffuse = Red, Specular = White };
    static readonly OracleLight D4Green = new() { Position = (new V3(1, 0, 0), 0), Ambient = Green, Diffuse = Green, Specular = White };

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

    [Test]
    public void DirectionalLightFromBelow() =>
        CheckProbes("directional-light-direction", 0, TestScene(OracleCamera.Orbit(0), 0, [D1Light with { Position = (new V3(0, -0.5, 0.5), 0) }]),
            Probe.Floor(-3, -4), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.5, 0.6, -1.4));

    [Test]
    public void DirectionalTwoLights() =>
        CheckProbes("directional-two-lights", 0, TestScene(OracleCamera.Orbit(0), 0, [D1Light, D3Red]),
            Probe.Floor(-3, -4), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.5, 1.0, -1.5));

    [Test]
    public void DirectionalThreeLights() =>
        CheckProbes("directional-three-lights", 0, TestScene(OracleCamera.Orbit(0), 0, [D1Light, D3Red, D4Green]),
            Probe.Floor(-3, -4), Probe.Object("cube", -1, 0.5, -0.5), Probe.Object("sphere", 2.0, 1.0, -1.3), Probe.Object("sphere", 3.0, 1.0, -1.3));

    /// <summary>Frame 400 (200° round the orbit, as in the book's picture): the cube's +X face looks toward the
    /// screen's right, where the green light comes from, and is plainly green.</summary>
    [Test]
    public void DirectionalThreeLightsGreenFace()
    {
        const int frame = 400;
        var oracle = TestScene(OracleCamera.Orbit(frame), 0, [D1Light, D3Red, D4Green]);
        var face = Probe.Object("cube", 0, 0.8, 0.9);
        CheckProbes("directional-three-lights", frame, oracle,
            face, Probe.Object("cube", -1, 0.8, 1.5), Probe.Object("sphere", 3.2, 1.2, 0.2), Probe.Floor(-4, 4));
        var (x, y, _) = FindPixel(oracle, face);
        var (r, g, b, _) = Render("directional-three-lights", frame)[x, y];
        Assert.That(g, Is.GreaterThan(200), $"the cube's side toward the green light is green: ({r},{g},{b})");
        Assert.That(g, Is.GreaterThan(Math.Max(r, b) + 100), $"and mostly green: ({r},{g},{b})");
    }

    // ---------------------------------------------------------------------------------------------------
    // Moving and rotating (1.6.4.5): the flashlight's scaled body parts need GL.Enable(Normalize) (1.6.8).

    static V3 RotateX(V3 v, double degrees)
    {
        double a = degrees * Math.PI / 180, c = Math.Cos(a), s = Math.Sin(a);
        return new V3(v.X, c * v.Y - s * v.Z, s * v.Y + c * v.Z);
    }

    static V3 RotateY(V3 v, double degrees)
    {
        double a = degrees * Math.PI / 180, c = Math.Cos(a), s = Math.Sin(a);
        return new V3(c * v.X + s * v.Z, v.Y, -s * v.X + c * v.Z);
    }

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

    // ---------------------------------------------------------------------------------------------------
    // Point lights (1.6.5.2): set after the view, so given in world space and moved into eye space here.

    static OracleLight YellowPoint(OracleCamera camera, V3 world, double kc = 1, double kl = 0, double kq = 0) => new()
    {
        Position = (camera.ToEye(world), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
        Constant = kc, Linear = kl, Quadratic = kq,
    };

    [TestCase(0)]
    [TestCase(180)]
    public void PointLight(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var oracle = TestScene(camera, 4, [YellowPoint(camera, new V3(0.5, 1, 0.5))]);
        CheckProbes("point-light", frame, oracle,
            Probe.Floor(0.6, -0.4), Probe.Floor(0.9, -0.9), Probe.Floor(-1.7, -1.2), Probe.Floor(-3, 2.5), Probe.Floor(-4, -4));
    }

    /// <summary>Three quarters of an orbit on, the camera looks from +X at the cube's +X face, which the light
    /// half a unit in front of it lights dimly (N·L from about 0.3 to 0.7).</summary>
    [Test]
    public void PointLightOnTheCubesFace()
    {
        const int frame = 540;
        var camera = OracleCamera.Orbit(frame);
        var oracle = TestScene(camera, 4, [YellowPoint(camera, new V3(0.5, 1, 0.5))]);
        CheckProbes("point-light", frame, oracle,
            Probe.Object("cube", 0, 1.0, 0.5), Probe.Object("cube", 0, 0.2, 1.2), Probe.Object("cube", 0, 1.3, 1.3), Probe.Floor(1.2, 0.8));
    }

    [TestCase("point-attenuation-neutral", 0.25, 0.25, 0.0)]
    [TestCase("point-attenuation-dim", 0.25, 0.25, 0.25)]
    [TestCase("point-attenuation-huge", 0.01, 0.1, 0.0)]
    public void PointLightAttenuation(string id, double kc, double kl, double kq)
    {
        var camera = OracleCamera.Orbit(0);
        var oracle = TestScene(camera, 4, [YellowPoint(camera, new V3(0.5, 1, 0.5), kc, kl, kq)]);
        CheckProbes(id, 0, oracle, Probe.Floor(0.6, -0.4), Probe.Floor(-1.7, -1.2), Probe.Floor(5.5, -2), Probe.Floor(-4, -4));
    }

    // ---------------------------------------------------------------------------------------------------
    // Spot light (1.6.5.3): position after the view (world), direction from Initialize (eye space).

    /// <summary>Frame 400: the camera is on the light's side, so the faces the point light at (0, 3, 3) reaches
    /// are on screen — the cube's +Z face and the sphere's near side lit, the floor's pool around (0, 0, 3).</summary>
    [Test]
    public void SpotDemoPointLightLitSide()
    {
        const int frame = 400;
        var camera = OracleCamera.Orbit(frame);
        var oracle = TestScene(camera, 8, [YellowPoint(camera, new V3(0, 3, 3))]);
        var cubeFace = Probe.Object("cube", -1, 0.7, 1.5);
        CheckProbes("spot-light-point", frame, oracle,
            cubeFace, Probe.Object("sphere", 2.3, 1.3, 0.4), Probe.Floor(0.3, 3.2), Probe.Floor(-3, 5), Probe.Floor(4, -3));
        var (x, y, _) = FindPixel(oracle, cubeFace);
        Assert.That(Render("spot-light-point", frame)[x, y].R, Is.GreaterThan(100), "the cube's face toward the light is lit");
    }

    [TestCase(0)]
    [TestCase(360)]
    public void SpotLightCone(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var spot = new OracleLight
        {
            Position = (camera.ToEye(new V3(0, 3, 3)), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
            SpotCutoff = 15, SpotExponent = 5, SpotDirection = new V3(0, -1, 0),
        };
        // Where the eye-space "down" axis of the spot meets the floor: the middle of the blob.
        V3 axisWorld = WorldDirection(camera, new V3(0, -1, 0));
        V3 centre = new V3(0, 3, 3) + axisWorld * ((3 + 0.01) / -axisWorld.Y);
        var oracle = TestScene(camera, 8, [spot]);
        CheckProbes("spot-light-cone", frame, oracle,
            Probe.Floor(centre.X, centre.Z), Probe.Floor(centre.X + 0.4, centre.Z), Probe.Floor(centre.X, centre.Z - 0.5),
            Probe.Floor(centre.X + 0.6, centre.Z - 0.6), Probe.Floor(-5, -3));
    }

    [Test]
    public void SpotLightNewDirection()
    {
        // Half an orbit on, the camera looks toward -Z and the eye-space direction (-2,-1,-3) throws the beam
        // across the floor in front of the camera and onto the cube's +Z face.
        const int frame = 360;
        var camera = OracleCamera.Orbit(frame);
        var spot = new OracleLight
        {
            Position = (camera.ToEye(new V3(0, 3, 3)), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
            SpotCutoff = 15, SpotExponent = 5, SpotDirection = new V3(-2, -1, -3),
        };
        V3 axis = WorldDirection(camera, new V3(-2, -1, -3).Normalized);
        V3 onFloor = new V3(0, 3, 3) + axis * (3.01 / -axis.Y);
        var oracle = TestScene(camera, 8, [spot]);
        CheckProbes("spot-light-direction", frame, oracle,
            Probe.Floor(onFloor.X, onFloor.Z), Probe.Floor(onFloor.X + 0.5, onFloor.Z + 0.3), Probe.Object("cube", -0.5, 0.3, 1.5),
            Probe.Object("cube", -1.5, 1.0, 1.5), Probe.Floor(-5, -3), Probe.Floor(2, 4));
    }

    /// <summary>The fix: the direction set after the view is a world direction, so the blob's middle is
    /// under the light at (0, 0, 3) whatever the camera angle.</summary>
    [TestCase(180)]
    [TestCase(360)]
    public void SpotLightWorldDirection(int frame)
    {
        var camera = OracleCamera.Orbit(frame);
        var spot = new OracleLight
        {
            Position = (camera.ToEye(new V3(0, 3, 3)), 1), Ambient = Black, Diffuse = Yellow, Specular = White,
            SpotCutoff = 15, SpotExponent = 5, SpotDirection = camera.DirectionToEye(new V3(0, -1, 0)),
        };
        var oracle = TestScene(camera, 8, [spot]);
        CheckProbes("spot-light-world-direction", frame, oracle,
            Probe.Floor(0.1, 3.1), Probe.Floor(0.5, 3.0), Probe.Floor(0, 2.4), Probe.Floor(1.2, 3), Probe.Floor(-5, -3));
        var (x, y, _) = FindPixel(oracle, Probe.Floor(0.1, 3.1));
        Assert.That(Render("spot-light-world-direction", frame)[x, y].R, Is.GreaterThan(150), "the middle of the blob is under the light");
    }

    static V3 WorldDirection(OracleCamera camera, V3 eyeDirection)
    {
        // The camera's axes in world space are the rows of the view rotation; invert by projecting.
        V3 x = camera.DirectionToEye(new V3(1, 0, 0)), y = camera.DirectionToEye(new V3(0, 1, 0)), z = camera.DirectionToEye(new V3(0, 0, 1));
        return new V3(x.Dot(eyeDirection), y.Dot(eyeDirection), z.Dot(eyeDirection));
    }

    // ---------------------------------------------------------------------------------------------------
    // Materials (1.6.7): camera (0,5,-7), light from (0,1,1) in eye space, red ambient, blue diffuse, white specular.

    static readonly OracleCamera MaterialCamera = new(new V3(0, 5, -7), new V3(0, 0, 0), new V3(0, 1, 0), 60, W, H);
    static readonly OracleLight MaterialLight = new() { Position = (new V3(0, 1, 1), 0), Ambient = Red, Diffuse = Blue, Specular = White };

    static GouraudOracle ThreeSpheres(OracleLight light, LightModel model, params OracleMaterial[] materials) =>
        new(MaterialCamera, model, [.. Enumerable.Range(0, 3).Select(i =>
            OracleMesh.From($"sphere{i + 1}", Primitives.SphereTriangles(3), new V3(-3 + 3 * i, 1, 0), materials[i], [light]))]);

    static Probe[] SphereProbes() =>
    [
        // Upper front (toward the camera at -Z), middle and lower part of each sphere.
        .. Enumerable.Range(0, 3).SelectMany(i => new[]
        {
            Probe.Object($"sphere{i + 1}", -3 + 3 * i, 1.75, -0.55),
            Probe.Object($"sphere{i + 1}", -3 + 3 * i + 0.3, 1.2, -0.95),
            Probe.Object($"sphere{i + 1}", -3 + 3 * i - 0.3, 0.45, -0.75),
        }),
    ];

    [Test]
    public void MaterialTestScene() =>
        CheckProbes("material-test", 0, ThreeSpheres(MaterialLight, new LightModel(), OracleMaterial.Default, OracleMaterial.Default, OracleMaterial.Default), SphereProbes());

    [Test]
    public void MaterialColors() =>
        CheckProbes("material-colors", 0, ThreeSpheres(MaterialLight, new LightModel(),
            new OracleMaterial { Ambient = White, Diffuse = Black }, new OracleMaterial { Ambient = Black, Diffuse = White },
            new OracleMaterial { Ambient = White, Diffuse = White }), SphereProbes());

    [Test]
    public void MaterialSpecular() =>
        CheckProbes("material-specular", 0, ThreeSpheres(MaterialLight, new LightModel(),
            new OracleMaterial { Specular = White, Shininess = 0 }, new OracleMaterial { Specular = White, Shininess = 16 },
            new OracleMaterial { Specular = White, Shininess = 128 }), SphereProbes());

    [Test]
    public void MaterialSpecularColour() =>
        CheckProbes("material-specular-colour", 0, ThreeSpheres(MaterialLight with { Specular = Green }, new LightModel(),
            new OracleMaterial { Specular = Black, Shininess = 16 }, new OracleMaterial { Specular = new V3(0.5, 0.5, 0.5), Shininess = 16 },
            new OracleMaterial { Specular = White, Shininess = 16 }), SphereProbes());

    [Test]
    public void ColorTrackingAmbientAndDiffuse() =>
        CheckProbes("color-tracking-ambient-diffuse", 0, ThreeSpheres(MaterialLight, new LightModel(),
            new OracleMaterial { Ambient = Red, Diffuse = Red, Specular = White, Shininess = 20 },
            new OracleMaterial { Ambient = Green, Diffuse = Green, Specular = White, Shininess = 20 },
            new OracleMaterial { Ambient = Blue, Diffuse = Blue, Specular = White, Shininess = 20 }), SphereProbes());

    [Test]
    public void ColorTrackingWhiteLight()
    {
        var light = new OracleLight { Position = (new V3(0, 1, 1), 0), Ambient = new V3(0.2, 0.2, 0.2), Diffuse = new V3(0.8, 0.8, 0.8), Specular = White };
        CheckProbes("color-tracking-white-light", 0, ThreeSpheres(light, new LightModel(),
            new OracleMaterial { Ambient = Red, Diffuse = Red, Specular = White, Shininess = 20 },
            new OracleMaterial { Ambient = Green, Diffuse = Green, Specular = White, Shininess = 20 },
            new OracleMaterial { Ambient = Blue, Diffuse = Blue, Specular = White, Shininess = 20 }), SphereProbes());
    }

    // ---------------------------------------------------------------------------------------------------
    // The lighting model (1.6.9): sphere 1 keeps the defaults, spheres 2 and 3 use the option.

    static readonly OracleLight ModelLight = new() { Position = (new V3(0, 1, 1), 0), Ambient = Black, Diffuse = White, Specular = White };
    static readonly OracleMaterial ModelMaterial = new() { Ambient = new V3(0.3, 0.5, 1), Diffuse = new V3(0.3, 0.5, 1), Specular = White, Shininess = 16 };

    /// <summary>
    /// The global ambient on spheres with a white material ambient, lit from the screen's right (eye-space
    /// (1, 0.5, 0.5)): on each sphere's shadowed side only the global ambient is left, in its own colour —
    /// 0.2 grey on the right sphere, (0, 0.2, 0.3) under water in the centre, black on the left.
    /// </summary>
    [Test]
    public void LightingModelGlobalAmbient()
    {
        var light = ModelLight with { Position = (new V3(1, 0.5, 0.5), 0) };
        var material = ModelMaterial with { Ambient = White };
        V3[] globals = [new(0.2, 0.2, 0.2), new(0, 0.2, 0.3), Black];
        var shadowed = new List<(int R, int G, int B)>();
        for (int i = 0; i < 3; ++i)
        {
            double cx = -3 + 3 * i;
            // World +X is the screen's left from this camera: the shadowed side is toward +X.
            var dark = Probe.Object($"sphere{i + 1}", cx + 0.75, 1.0, -0.55);
            var oracle = ThreeSpheres(light, new LightModel { GlobalAmbient = globals[i] }, material, material, material);
            CheckProbes("lighting-model-ambient", 0, oracle, dark, Probe.Object($"sphere{i + 1}", cx - 0.5, 1.3, -0.7));
            var (x, y, hit) = FindPixel(oracle, dark);
            var (er, eg, eb) = globals[i].ToBytes();
            var (pr, pg, pb) = hit.Colour.ToBytes();
            Assert.That(new[] { pr - er, pg - eg, pb - eb }, Is.All.InRange(-1, 1), $"sphere {i + 1}'s shadowed side is the global ambient alone");
            var (r, g, b, _) = Render("lighting-model-ambient", 0)[x, y];
            shadowed.Add((r, g, b));
        }
        // The three shadows must look plainly different: grey, sea-blue, black.
        Assert.That(shadowed[0].R, Is.GreaterThan(40), $"grey: {shadowed[0]}");
        Assert.That(shadowed[1].B - shadowed[1].R, Is.GreaterThan(60), $"under water: {shadowed[1]}");
        Assert.That(shadowed[2].R + shadowed[2].G + shadowed[2].B, Is.LessThan(10), $"black: {shadowed[2]}");
    }

    [Test]
    public void LightingModelLocalViewer()
    {
        var probes = SphereProbes();
        CheckProbes("lighting-model-local-viewer", 0, ThreeSpheres(ModelLight, new LightModel(), ModelMaterial, ModelMaterial, ModelMaterial), probes[..3]);
        CheckProbes("lighting-model-local-viewer", 0, ThreeSpheres(ModelLight, new LightModel { LocalViewer = true }, ModelMaterial, ModelMaterial, ModelMaterial), probes[3..]);
    }

    // ---------------------------------------------------------------------------------------------------
    // Lighting Review (1.6.10): a white light from (1,1,0) set after the view; GL.Color is the material.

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

    // ---------------------------------------------------------------------------------------------------

    /// <summary>The test scene's floor, torus, sphere and cube, all in the default material, under the same lights.</summary>
    static GouraudOracle TestScene(OracleCamera camera, int floorSubdiv, OracleLight[] lights) => new(camera, new LightModel(),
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

    static readonly Dictionary<(string, int), RgbaImage> renders = [];

    static RgbaImage Render(string id, int frame)
    {
        lock (renders)
        {
            if (!renders.TryGetValue((id, frame), out var image))
                renders[(id, frame)] = image = TestRender.Frame(id, frame, W, H);
            return image;
        }
    }

    static void CheckProbes(string id, int frame, GouraudOracle oracle, params Probe[] probes)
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
    static (int X, int Y, GouraudOracle.Hit Hit) FindPixel(GouraudOracle oracle, Probe probe)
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

    static bool NearGridLine(OracleCamera camera, V3 p, double px, double py)
    {
        double lineX = Math.Round(p.X * 2) / 2, lineZ = Math.Round(p.Z * 2) / 2;
        var (ax, ay) = camera.ToPixel(new V3(lineX, 0, p.Z));
        var (bx, by) = camera.ToPixel(new V3(p.X, 0, lineZ));
        return Math.Sqrt((ax - px) * (ax - px) + (ay - py) * (ay - py)) < 2.0 || Math.Sqrt((bx - px) * (bx - px) + (by - py) * (by - py)) < 2.0;
    }
}
