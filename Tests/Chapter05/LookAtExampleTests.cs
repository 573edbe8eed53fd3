using GameApplication.Chapters.C05_Transformations;
using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;
using Tests.Support;
using static Tests.Chapter05.Probe;

namespace Tests.Chapter05;

/// <summary>1.5.4.4 a view matrix from LookAt with no projection, and the LookAt helper against our Matrix4.LookAt.</summary>
[TestOf(typeof(LookAtExample))]
public class LookAtExampleTests
{
    sealed class Helpers : MatrixScene
    {
        public static void CallLookAt(Vector3 eye, Vector3 target, Vector3 up) =>
            LookAt(eye.X, eye.Y, eye.Z, target.X, target.Y, target.Z, up.X, up.Y, up.Z);
    }

    [Test]
    public void AxesShow() => AxesProbe.AssertAxesShow("look-at", 0, AxesProbe.NoProjectionLookAt, "XYZ");

    [Test]
    public void AxisTipsSeenFromLookAt() => AssertAxisTipsSeenFromLookAt("look-at");

    /// <summary>
    /// Expected screen positions computed by an independent re-implementation of the book's maths at 800x600: a second
    /// opinion beside the probes projected with Math_Implementation.
    /// </summary>
    [Test]
    public void LookAtAxisTips()
    {
        var image = TestRender.Frame("look-at", 0, 800, 600);
        // Tips X (682.8, 422.5), Y (400, 55.1), Z (117.2, 422.5); probe 90% of the way out from (400, 300).
        Assert.That(Pixels.AnyNear(image, 400 + (int)(0.9 * 282.8), 300 + (int)(0.9 * 122.5), 1, Red), Is.True, "X");
        Assert.That(Pixels.AnyNear(image, 400, 300 - (int)(0.9 * 244.9), 1, Green), Is.True, "Y");
        Assert.That(Pixels.AnyNear(image, 400 - (int)(0.9 * 282.8), 300 + (int)(0.9 * 122.5), 1, Blue), Is.True, "Z");
        Assert.That(Pixels.AnyNear(image, 400, 40, 3, Green), Is.False, "Y stops at 55 (the book's LookAt bug would reach the top edge)");
    }

    [TestCase(10f, 5f, 15f)]
    [TestCase(0.5f, 0.5f, 0.5f)]
    [TestCase(10f, 4f, 0f)]
    [TestCase(-5f, 5f, -2f)]
    public void LookAtHelperBuildsTheSameViewAsMatrix4(float x, float y, float z)
    {
        using var context = new OffscreenContext(8, 8);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        Helpers.CallLookAt(new Vector3(x, y, z), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        var expected = Matrix4.LookAt(new Vector3(x, y, z), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GLMatrices.AssertClose(GLMatrices.Read(GetPName.ModelviewMatrix), expected, 1e-4f, "view");
        // The camera sits at the origin of eye space.
        var eye = Matrix4.MultiplyPoint(GLMatrices.Read(GetPName.ModelviewMatrix), new Vector3(x, y, z));
        Assert.That(eye.Length, Is.LessThan(1e-4f));
    }
}
