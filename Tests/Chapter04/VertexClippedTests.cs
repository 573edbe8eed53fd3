using GameApplication.Chapters.C04_StatesAndPrimitives;
using Tests.Support;

namespace Tests.Chapter04;

/// <summary>1.4.4 vertex: the book's line lies wholly outside the NDC box.</summary>
[TestOf(typeof(VertexClipped))]
public sealed class VertexClippedTests
{
    [Test]
    public void TheClippedLineDrawsNothing() => Assert.That(Drawn.Count(TestRender.Frame("vertex-clipped", 0)), Is.Zero);
}
