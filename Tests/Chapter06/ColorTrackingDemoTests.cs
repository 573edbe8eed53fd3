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

    /// <summary>Example 2 as the companion orders it (the mode chosen, then enabled): the ambient stays 0.2 and GL.Color
    /// sets only the diffuse, so the red and green spheres get no diffuse under the blue light: dark maroon.</summary>
    [Test]
    public void ColorTrackingDiffuseKeepsTheAmbient() =>
        CheckProbes("color-tracking-diffuse", 0, ThreeSpheres(MaterialLight, new LightModel(),
            new OracleMaterial { Diffuse = Red, Specular = White, Shininess = 20 },
            new OracleMaterial { Diffuse = Green, Specular = White, Shininess = 20 },
            new OracleMaterial { Diffuse = Blue, Specular = White, Shininess = 20 }), SphereProbes());

    /// <summary>
    /// Example 2 in the book's order: enabled while the mode is still AmbientAndDiffuse, colour tracking copies the
    /// current colour, white, into the ambient, and the ambient stays white after the mode moves to Diffuse. Every
    /// sphere is salmon (255, 51, 51) where the blue light does not reach, the blue one magenta toward the top — and
    /// the probes differ plainly from the 0.2 ambient the other order keeps.
    /// </summary>
    [Test]
    public void ColorTrackingEnabledBeforeItsModeTurnsTheAmbientWhite()
    {
        OracleMaterial Tracked(V3 diffuse, V3 ambient) => new() { Ambient = ambient, Diffuse = diffuse, Specular = White, Shininess = 20 };
        var grey = new V3(0.2, 0.2, 0.2);
        var white = ThreeSpheres(MaterialLight, new LightModel(), Tracked(Red, White), Tracked(Green, White), Tracked(Blue, White));
        var kept = ThreeSpheres(MaterialLight, new LightModel(), Tracked(Red, grey), Tracked(Green, grey), Tracked(Blue, grey));
        CheckProbes("color-tracking-diffuse-enabled-first", 0, white, SphereProbes());
        // Each sphere's first probe lies in its white highlight, the same in both orders; the other two do not.
        foreach (var probe in SphereProbes().Where((_, i) => i % 3 != 0))
        {
            var (x, y, hit) = FindPixel(white, probe);
            Assert.That(hit.Colour.ToBytes().R - kept.Predict(x, y)!.Colour.ToBytes().R, Is.GreaterThan(150),
                $"{probe.Mesh} near {probe.Point}: a white ambient under the red light ambient is far redder than 0.2");
        }
        var lowerRed = FindPixel(white, SphereProbes()[2]);
        Pixels.AssertColor(Render("color-tracking-diffuse-enabled-first", 0), lowerRed.X, lowerRed.Y, (255, 51, 51), 3, "the red sphere's lower part: salmon");
    }
}
