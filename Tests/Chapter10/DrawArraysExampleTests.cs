using GameApplication.Chapters.C10_Optimization;

namespace Tests.Chapter10;

/// <summary>1.10.1.5: the cube as 36 unindexed interleaved vertices, one GL.DrawArrays call.</summary>
[TestOf(typeof(DrawArraysExample))]
public sealed class DrawArraysExampleTests
{
    [Test]
    public void Face_centres_have_the_blend_of_their_diagonal() => CubeProbe.AssertFaceCentresBlendTheirDiagonals("draw-arrays-cube");

    [Test]
    public void Renders_exactly_like_the_indexed_cube() => CubeProbe.AssertSameAsDrawElements("draw-arrays-cube");
}
