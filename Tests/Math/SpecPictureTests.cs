using Math_Implementation;

namespace Tests.MathTests;

/// <summary>
/// Screen positions that were computed for section 1.5 with an independent implementation of the book's
/// maths (800x600, origin top-left): our Matrix4/MatrixStack must put the book's scenes in the same places.
/// These are the numbers the 1.5 scenes' pixel probes rely on.
/// </summary>
public class SpecPictureTests
{
    const float W = 800, H = 600;
    static readonly Vector3 Up = new(0, 1, 0);

    static (float x, float y) Pixel(Matrix4 mvp, Vector3 p)
    {
        Vector3 ndc = Matrix4.MultiplyPoint(mvp, p);
        return ((ndc.X + 1) / 2 * W, (1 - ndc.Y) / 2 * H);
    }

    /// <summary>Screen bounding box of the book's DrawCube (−1..+1 on every axis) under <paramref name="mvp"/>.</summary>
    static (float x0, float y0, float x1, float y1) CubeBox(params Matrix4[] mvps)
    {
        float x0 = float.MaxValue, y0 = float.MaxValue, x1 = float.MinValue, y1 = float.MinValue;
        foreach (Matrix4 mvp in mvps)
            for (int i = 0; i < 8; i++)
            {
                var corner = new Vector3((i & 1) == 0 ? -1 : 1, (i & 2) == 0 ? -1 : 1, (i & 4) == 0 ? -1 : 1);
                Assert.That((mvp * new Vector4(corner, 1)).W, Is.GreaterThan(0f), "corner in front of the camera");
                var (x, y) = Pixel(mvp, corner);
                x0 = MathF.Min(x0, x); y0 = MathF.Min(y0, y); x1 = MathF.Max(x1, x); y1 = MathF.Max(y1, y);
            }
        return (x0, y0, x1, y1);
    }

    static void AssertBox((float x0, float y0, float x1, float y1) expected, (float x0, float y0, float x1, float y1) actual, string what, float tol = 1f)
    {
        Assert.That(actual.x0, Is.EqualTo(expected.x0).Within(tol), $"{what}: left of {actual}");
        Assert.That(actual.y0, Is.EqualTo(expected.y0).Within(tol), $"{what}: top of {actual}");
        Assert.That(actual.x1, Is.EqualTo(expected.x1).Within(tol), $"{what}: right of {actual}");
        Assert.That(actual.y1, Is.EqualTo(expected.y1).Within(tol), $"{what}: bottom of {actual}");
    }

    static void AssertPixel((float x, float y) expected, (float x, float y) actual, string what, float tol = 0.15f)
    {
        Assert.That(actual.x, Is.EqualTo(expected.x).Within(tol), $"{what}: x of {actual}");
        Assert.That(actual.y, Is.EqualTo(expected.y).Within(tol), $"{what}: y of {actual}");
    }

    static Matrix4 SolutionCube() =>
        Matrix4.Translate(0.20f, 0f, -0.25f) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.AngleAxis(73, 0, 1, 0) * Matrix4.Scale(0.05f);

    [Test]
    public void BoxDemoSolution()
    {
        // 1.5.5.1: no projection (identity), LookAt(0.5,0.5,0.5 → 0), T(0.20,0,−0.25)·Rx45·Ry73·S0.05.
        Matrix4 view = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Vector3.Zero, Up);
        AssertBox((493, 269, 562, 319), CubeBox(view * SolutionCube()), "red cube");
        AssertPixel((400, 300), Pixel(view, Vector3.Zero), "origin");
    }

    [Test]
    public void OrthoTimesFive()
    {
        // 1.5.7: Ortho(−5, 5, −5, 5, −5, 5) shrinks everything ×0.2 about the centre.
        Matrix4 pv = Matrix4.Ortho(-5, 5, -5, 5, -5, 5) * Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Vector3.Zero, Up);
        AssertPixel((456.6f, 324.5f), Pixel(pv, Vector3.UnitX), "X tip");
        AssertPixel((400, 251), Pixel(pv, Vector3.UnitY), "Y tip");
        AssertPixel((343.4f, 324.5f), Pixel(pv, Vector3.UnitZ), "Z tip");
        AssertBox((419, 294, 432, 304), CubeBox(pv * SolutionCube()), "tiny cube");
    }

    [Test]
    public void ViewportDemo()
    {
        // 1.5.8: Perspective(60, 4/3, 0.1, 100), LookAt(10,10,10 → 0).
        Matrix4 pv = Matrix4.Perspective(60, W / H, 0.1f, 100f) * Matrix4.LookAt(new Vector3(10, 10, 10), Vector3.Zero, Up);
        AssertPixel((400, 153), Pixel(pv, new Vector3(-10, 0, -10)), "far grid corner");
        AssertPixel((806.9f, 294), Pixel(pv, new Vector3(9.5f, 0, -10)), "right grid corner", 0.5f);
        AssertPixel((-6.9f, 294), Pixel(pv, new Vector3(-10, 0, 9.5f)), "left grid corner", 0.5f);
        AssertPixel((421.9f, 312.7f), Pixel(pv, Vector3.UnitX), "X tip");
        AssertPixel((400, 274.7f), Pixel(pv, Vector3.UnitY), "Y tip");
        AssertBox((407, 297, 412, 302), CubeBox(pv * SolutionCube()), "≈5 px cube");
    }

    [Test]
    public void MatrixDemo1()
    {
        // 1.5.10: Perspective(60, 4/3, 0.01, 1000), LookAt(10,4,0 → 0); red and green custom-matrix cubes.
        Matrix4 pv = Matrix4.Perspective(60, W / H, 0.01f, 1000f) * Matrix4.LookAt(new Vector3(10, 4, 0), Vector3.Zero, Up);
        AssertPixel((400, 319.6f), Pixel(pv, Vector3.UnitX), "X axis points down, toward the camera");
        AssertPixel((400, 253.6f), Pixel(pv, Vector3.UnitY), "Y tip");
        AssertPixel((351.8f, 300), Pixel(pv, Vector3.UnitZ), "Z axis points left");
        AssertPixel((659, 204), Pixel(pv, new Vector3(-10, 0, -10)), "far corner", 0.5f);
        AssertPixel((154, 204), Pixel(pv, new Vector3(-10, 0, 9.5f)), "far corner", 0.5f);
        Matrix4 red = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45.0f, 1.0f, 0.0f, 0.0f) * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        AssertBox((237, 195, 306, 264), CubeBox(pv * red), "red cube");
        Matrix4 green = Matrix4.Translate(new Vector3(2, 2, -4)) * Matrix4.AngleAxis(45.0f, 0.0f, 1.0f, 0.0f) * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        AssertBox((605, 189, 706, 274), CubeBox(pv * green), "green cube, wholly on screen");
    }

    [Test]
    public void CustomStackExample()
    {
        // 1.5.10.2, exactly as the book uses the stack: Load(view); Push; Mul(T·R·S); draw; Push; Mul(T·R·S); draw; Pop; Pop.
        Matrix4 projection = Matrix4.Perspective(60.0f, W / H, 0.01f, 1000.0f);
        var stack = new MatrixStack();
        stack.Load(Matrix4.LookAt(new Vector3(-5, 5, -2), new Vector3(0, 0, 0), new Vector3(0, 1, 0)));
        Matrix4 model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        stack.Push();
        stack.Mul(model);
        AssertBox((623, 208, 780, 350), CubeBox(projection * stack.Top), "cubes 1 and 2");
        stack.Push();
        stack.Mul(model);
        AssertBox((786, 313, 877, 381), CubeBox(projection * stack.Top), "sub-cube");
        stack.Pop();
        stack.Pop();
        Assert.That(stack.Count, Is.EqualTo(1));
        AssertPixel((400, 300), Pixel(projection * stack.Top, Vector3.Zero), "origin");
    }

    /// <summary>Mr.Roboto's eight cubes for DrawRobot(−1, 1, 0), each as the stack top when it is drawn.</summary>
    static Dictionary<string, Matrix4> RobotParts(Matrix4 view)
    {
        var parts = new Dictionary<string, Matrix4>();
        var stack = new MatrixStack();
        stack.Load(view);
        stack.Push();
        stack.Mul(Matrix4.Translate(-1, 1, 0));
        void Part(string name, Vector3 t, Vector3 s, Action? inside = null)
        {
            stack.Push();
            stack.Mul(Matrix4.Translate(t) * Matrix4.Scale(s));
            parts[name] = stack.Top;
            inside?.Invoke();
            stack.Pop();
        }
        Part("head", new(1, 4, 0), new(0.5f, 0.5f, 0.5f));
        Part("body", new(1, 2.5f, 0), new(0.75f, 1, 0.5f));
        Part("left arm", new(0, 2.25f, 0), new(0.25f, 1, 0.25f));
        Part("right arm", new(2, 2.25f, 0), new(0.25f, 1, 0.25f));
        // The feet are nested inside the (scaled) legs.
        Part("left leg", new(0.5f, 0.5f, 0), new(0.25f, 1, 0.25f), () => Part("left foot", new(0, -1, 1), new(1, 0.25f, 2)));
        Part("right leg", new(1.5f, 0.5f, 0), new(0.25f, 1, 0.25f), () => Part("right foot", new(0, -1, 1), new(1, 0.25f, 2)));
        stack.Pop();
        Assert.That(stack.Count, Is.EqualTo(1), "balanced");
        return parts;
    }

    [Test]
    public void MrRoboto()
    {
        Matrix4 projection = Matrix4.Perspective(60, W / H, 0.01f, 1000f);
        Matrix4 view = Matrix4.LookAt(new Vector3(10, 5, 15), Vector3.Zero, Up);
        var parts = RobotParts(view);
        AssertBox((379, 140, 421, 172), CubeBox(projection * parts["head"]), "head");
        AssertBox((373, 171, 427, 234), CubeBox(projection * parts["body"]), "body");
        AssertBox((366, 178, 387, 237), CubeBox(projection * parts["left arm"]), "left arm");
        AssertBox((414, 179, 436, 242), CubeBox(projection * parts["right arm"]), "right arm");
        AssertBox((378, 228, 398, 287), CubeBox(projection * parts["left leg"]), "left leg");
        AssertBox((402, 230, 422, 291), CubeBox(projection * parts["right leg"]), "right leg");
        AssertBox((371, 276, 398, 297), CubeBox(projection * parts["left foot"]), "left foot");
        AssertBox((394, 279, 422, 301), CubeBox(projection * parts["right foot"]), "right foot");
        AssertBox((366, 140, 436, 301), CubeBox(parts.Values.Select(m => projection * m).ToArray()), "whole robot");
        AssertPixel((355, 240), Pixel(projection * view, new Vector3(-10, 0, -10)), "grid far corner", 0.5f);
    }

    [Test]
    public void MrRobotoOrtho()
    {
        // 1.5.10.1: Ortho(−25a, 25a, −25, 25, −25, 25), a small orthographic robot about 66 px tall.
        float a = W / H;
        Matrix4 projection = Matrix4.Ortho(-25.0f * a, 25.0f * a, -25.0f, 25.0f, -25.0f, 25.0f);
        Matrix4 view = Matrix4.LookAt(new Vector3(10, 5, 15), Vector3.Zero, Up);
        var parts = RobotParts(view);
        AssertPixel((400, 242), Pixel(projection * parts["head"], Vector3.Zero), "head centre", 0.5f);
        AssertBox((386, 234, 414, 300), CubeBox(parts.Values.Select(m => projection * m).ToArray()), "whole robot");
        // With near/far ±25 the grid's far corner is clipped: z_ndc = 1.28.
        Assert.That(Matrix4.MultiplyPoint(projection * view, new Vector3(-10, 0, -10)).Z, Is.EqualTo(1.28f).Within(0.01f));
    }
}
