using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;

namespace Tests.Chapter06;

/// <summary>1.6.7.3 Specular: shininess and the specular colours.</summary>
[TestOf(typeof(MaterialSpecular))]
public sealed class MaterialSpecularTests
{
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
}
