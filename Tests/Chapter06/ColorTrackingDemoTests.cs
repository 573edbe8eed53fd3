using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.7.4 Color Tracking: which material terms GL.Color sets.</summary>
[TestOf(typeof(ColorTrackingDemo))]
public sealed class ColorTrackingDemoTests
{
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
}
