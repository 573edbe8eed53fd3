using GameApplication.Chapters.C05_Transformations;
using Math_Implementation;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.8 two viewports in one frame, each with its own camera and its half's aspect ratio.</summary>
[TestOf(typeof(SplitScreen))]
public class SplitScreenTests
{
    [Test]
    public void SplitScreenShowsTheRedCubeInBothViewports()
    {
        var image = TestRender.Frame("viewport", 0);
        var projection = Matrix4.Perspective(60, (W / 2f) / H, 0.1f, 100);
        foreach (var (side, eye) in new[] { (-0.5f, new Vector3(10, 10, 10)), (0.5f, new Vector3(-8, 6, 6)) })
        {
            var toWindow = Matrix4.Translate(new Vector3(side, 0, 0)) * Matrix4.Scale(new Vector3(0.5f, 1, 1));
            var pv = toWindow * projection * Matrix4.LookAt(eye, Origin, Up);
            AssertAt(image, pv, new Vector3(0, 0.5f, 0), Red, $"red cube, viewport {side}");
            AssertAt(image, pv, new Vector3(3, 0.5f, 0), Green, $"green cube, viewport {side}");
            AssertAt(image, pv, new Vector3(0, 0.5f, 3), Blue, $"blue cube, viewport {side}");
        }
    }
}
