using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.5 the box demo's four calls in the right order (left) and reversed (right).</summary>
[TestOf(typeof(FunctionOrder))]
public class FunctionOrderTests
{
    [Test]
    public void FunctionOrderPutsTheCubesApart()
    {
        var image = TestRender.Frame("function-order", 0);
        // Each half is a square viewport, half the width wide and as high, centred in height: NDC maps onto that square,
        // so a unit is as long across as up (not squashed 2:1).
        Matrix4 Half(int side) => Matrix4.Translate(new Vector3(side == 0 ? -0.5f : 0.5f, 0, 0)) * Matrix4.Scale(new Vector3(0.5f, W / 2.0f / H, 1));
        var trs = Matrix4.Translate(new Vector3(0.20f, 0, -0.25f)) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.AngleAxis(73, 0, 1, 0) * Matrix4.Scale(0.15f);
        var srt = Matrix4.Scale(0.15f) * Matrix4.AngleAxis(73, 0, 1, 0) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.Translate(new Vector3(0.20f, 0, -0.25f));
        AssertAt(image, Half(0) * LookAtView * trs, Origin, Red, "right order: cube at (0.2, 0, -0.25)");
        AssertAt(image, Half(1) * LookAtView * srt, Origin, Red, "reversed: cube near the origin");
        AssertAt(image, Half(1) * LookAtView, new Vector3(0.20f, 0, -0.25f), Pixels.CadetBlue, "reversed: nothing at (0.2, 0, -0.25)");
    }
}
