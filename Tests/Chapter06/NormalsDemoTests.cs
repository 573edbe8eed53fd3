using GameApplication.Chapters.C06_ColorsAndLights;
using GameFramework;
using Tests.Support;
using static Tests.Chapter06.LightingProbes;
using Math_Implementation;

namespace Tests.Chapter06;

/// <summary>1.6.8 Normals: GetNormal's cross product.</summary>
[TestOf(typeof(NormalsDemo))]
public sealed class NormalsDemoTests
{
    [Test]
    public void GetNormalOfTheBooksTriangleIsUp()
    {
        var n = NormalsDemo.GetNormal(new Triangle(new Vector3(-3, 0, 2), new Vector3(2, 0, 0), new Vector3(-1, 0, -3)));
        Assert.That((n.X, n.Y, n.Z), Is.EqualTo((0f, 1f, 0f)));
    }
}
