using GameApplication.Chapters.C10_Optimization;

namespace Tests.Chapter10;

/// <summary>1.10.1.7: the cube from 8 shared corners and 36 indices, one GL.DrawElements call.</summary>
[TestOf(typeof(DrawElementsExample))]
public sealed class DrawElementsExampleTests
{
    [Test]
    public void Face_centres_have_the_blend_of_their_diagonal() => CubeProbe.AssertFaceCentresBlendTheirDiagonals("draw-elements-cube");
}
