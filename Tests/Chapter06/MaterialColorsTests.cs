using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.7.2 Ambient and Diffuse.</summary>
[TestOf(typeof(MaterialColors))]
public sealed class MaterialColorsTests
{
    [Test]
    public void MaterialColors() =>
        CheckProbes("material-colors", 0, ThreeSpheres(MaterialLight, new LightModel(),
            new OracleMaterial { Ambient = White, Diffuse = Black }, new OracleMaterial { Ambient = Black, Diffuse = White },
            new OracleMaterial { Ambient = White, Diffuse = White }), SphereProbes());
}
