using GameApplication.Chapters.C04_StatesAndPrimitives;
using GameFramework;
using OpenTK.Graphics.OpenGL;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.8 triangles: the full-screen triangle, the degenerate one that draws nothing, and vertices past a multiple of three.</summary>
[TestOf(typeof(Triangles))]
public sealed class TrianglesTests
{
    [Test]
    public void FullScreenTriangle()
    {
        var image = TestRender.Frame("triangle", 0);
        Pixels.AssertColor(image, 25, 25, Pixels.CadetBlue);
        Pixels.AssertColor(image, 375, 25, Pixels.CadetBlue);
        Pixels.AssertColor(image, 200, 150, Pixels.White);
        Pixels.AssertColor(image, 10, 295, Pixels.White);
    }

    [Test]
    public void TheDegenerateTriangleDrawsNothing() => Assert.That(Drawn.Count(TestRender.Frame("triangle-degenerate", 0)), Is.Zero);

    sealed class FourVertexTriangles : Game
    {
        public override void Render()
        {
            GL.Begin(PrimitiveType.Triangles);
            GL.Vertex3(-0.9f, -0.9f, 0f); GL.Vertex3(-0.1f, -0.9f, 0f); GL.Vertex3(-0.5f, 0.9f, 0f);
            GL.Vertex3(0.9f, 0.9f, 0f); // a fourth vertex: not a multiple of 3, discarded
            GL.End();
        }
    }

    [Test]
    public void ExtraTriangleVerticesAreDiscarded()
    {
        var image = TestRender.Frame(() => new FourVertexTriangles(), 0);
        Pixels.AssertColor(image, 100, 200, Pixels.White, message: "the first triangle");
        Assert.That(Enumerable.Range(201, 199).All(x => Enumerable.Range(0, 300).All(y => !Drawn.At(image, x, y))), Is.True,
            "nothing on the right half");
    }
}
