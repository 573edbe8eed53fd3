using GameHosting;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace Tests.MathTests;

/// <summary>
/// Our matrices against OpenGL itself (Mesa, in an offscreen context): the same transform is built with the
/// fixed-function calls and read back with <c>GL.GetFloat</c>. GL returns column-major arrays, so each must
/// equal our <see cref="Matrix4.OpenGL"/> element for element; a transposed layout or a wrong sign fails.
/// </summary>
public class OpenGLComparisonTests
{
    const float Tol = 1e-5f;

    static float[] Read(GetPName which)
    {
        var m = new float[16];
        GL.GetFloat(which, m);
        GLCheck.ThrowIfError("GL.GetFloat");
        return m;
    }

    static float[] Modelview() => Read(GetPName.ModelviewMatrix);
    static float[] ProjectionMatrix() => Read(GetPName.ProjectionMatrix);

    [Test]
    public void SingleTranslateRotateScaleMatchGL()
    {
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Modelview);

        GL.LoadIdentity();
        GL.Translate(0.5f, -2f, 3.25f);
        MathAssert.Elements(Modelview(), Matrix4.Translate(new Vector3(0.5f, -2f, 3.25f)).OpenGL, Tol, "Translate");

        GL.LoadIdentity();
        GL.Scale(2f, 0.25f, -1f);
        MathAssert.Elements(Modelview(), Matrix4.Scale(new Vector3(2f, 0.25f, -1f)).OpenGL, Tol, "Scale");

        foreach (float angle in new[] { 7f, 45f, 90f, -33f, 180f, 270f })
        {
            GL.LoadIdentity();
            GL.Rotate(angle, 1f, 0f, 0f);
            MathAssert.Elements(Modelview(), Matrix4.XRotation(angle).OpenGL, Tol, $"Rotate({angle}, X)");
            GL.LoadIdentity();
            GL.Rotate(angle, 0f, 1f, 0f);
            MathAssert.Elements(Modelview(), Matrix4.YRotation(angle).OpenGL, Tol, $"Rotate({angle}, Y)");
            GL.LoadIdentity();
            GL.Rotate(angle, 0f, 0f, 1f);
            MathAssert.Elements(Modelview(), Matrix4.ZRotation(angle).OpenGL, Tol, $"Rotate({angle}, Z)");
            GL.LoadIdentity();
            GL.Rotate(angle, 1f, 2f, -3f); // not normalised: GL normalises, and so does AngleAxis
            MathAssert.Elements(Modelview(), Matrix4.AngleAxis(angle, 1f, 2f, -3f).OpenGL, Tol, $"Rotate({angle}, 1,2,-3)");
        }
        GLCheck.ThrowIfError("single transforms");
    }

    [Test]
    public void BookTransformChainsMatchGL()
    {
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Modelview);

        // 1.5.5.1 solution: T(0.20,0,-0.25) Rx45 Ry73 S0.05, called in that order (C = C·X each time).
        GL.LoadIdentity();
        GL.Translate(0.20f, 0.0f, -0.25f);
        GL.Rotate(45.0f, 1, 0, 0);
        GL.Rotate(73.0f, 0, 1, 0);
        GL.Scale(0.05f, 0.05f, 0.05f);
        Matrix4 ours = Matrix4.Translate(new Vector3(0.20f, 0f, -0.25f)) * Matrix4.AngleAxis(45, 1, 0, 0)
                     * Matrix4.AngleAxis(73, 0, 1, 0) * Matrix4.Scale(new Vector3(0.05f, 0.05f, 0.05f));
        MathAssert.Elements(Modelview(), ours.OpenGL, Tol, "T·Rx·Ry·S of 1.5.5.1");

        // MatrixDemo1's cube: Translate(-2,1,3), Rotate(45, X), Scale(0.5).
        GL.LoadIdentity();
        GL.Translate(-2f, 1f, 3f);
        GL.Rotate(45f, 1f, 0f, 0f);
        GL.Scale(0.5f, 0.5f, 0.5f);
        Matrix4 model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45f, 1f, 0f, 0f) * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        MathAssert.Elements(Modelview(), model.OpenGL, Tol, "MatrixDemo1 model");
        // ... and the book's "Remember to transpose your matrix!" form gives GL the same array.
        Assert.That(Matrix4.Transpose(model).Matrix, Is.EqualTo(model.OpenGL));
    }

    [Test]
    public void RandomTransformChainsMatchGL()
    {
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Modelview);
        var random = new Random(1501);
        for (int chain = 0; chain < 300; chain++)
        {
            GL.LoadIdentity();
            var ours = new Matrix4();
            var log = new List<string>();
            int length = 1 + random.Next(6);
            for (int k = 0; k < length; k++)
            {
                switch (random.Next(3))
                {
                    case 0:
                        Vector3 t = random.NextVector(5f);
                        GL.Translate(t.X, t.Y, t.Z);
                        ours *= Matrix4.Translate(t);
                        log.Add($"T{t}");
                        break;
                    case 1:
                        float angle = random.Range(-360f, 360f);
                        Vector3 axis = random.NextAxis();
                        GL.Rotate(angle, axis.X, axis.Y, axis.Z);
                        ours *= Matrix4.AngleAxis(angle, axis);
                        log.Add($"R({angle}, {axis})");
                        break;
                    default:
                        Vector3 s = new(random.Range(-2f, 2f), random.Range(-2f, 2f), random.Range(-2f, 2f));
                        GL.Scale(s.X, s.Y, s.Z);
                        ours *= Matrix4.Scale(s);
                        log.Add($"S{s}");
                        break;
                }
            }
            MathAssert.Elements(Modelview(), ours.OpenGL, Tol, $"chain {chain}: {string.Join(" ", log)}");
        }
        GLCheck.ThrowIfError("random chains");
    }

    [Test]
    public void FrustumAndOrthoMatchGL()
    {
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Projection);
        var random = new Random(1507);

        // The book's values first, then random (asymmetric) volumes.
        var cases = new List<(float l, float r, float b, float t, float n, float f)>
        {
            (-1, 1, -1, 1, -1, 1), (-5, 5, -5, 5, -5, 5), (-10, 10, -10, 10, -100, 100),
            (-25 * 4f / 3f, 25 * 4f / 3f, -25, 25, -25, 25), (0, 800, 600, 0, -1, 1),
        };
        foreach (var c in cases)
        {
            GL.LoadIdentity();
            GL.Ortho(c.l, c.r, c.b, c.t, c.n, c.f);
            MathAssert.Elements(ProjectionMatrix(), Matrix4.Ortho(c.l, c.r, c.b, c.t, c.n, c.f).OpenGL, Tol, $"Ortho{c}");
        }
        for (int i = 0; i < 200; i++)
        {
            float l = random.Range(-10f, 5f), r = l + random.Range(0.1f, 10f);
            float b = random.Range(-10f, 5f), t = b + random.Range(0.1f, 10f);
            float n = random.Range(0.01f, 5f), f = n + random.Range(0.1f, 1000f);
            GL.LoadIdentity();
            GL.Frustum(l, r, b, t, n, f);
            MathAssert.Elements(ProjectionMatrix(), Matrix4.Frustum(l, r, b, t, n, f).OpenGL, Tol, $"Frustum({l}, {r}, {b}, {t}, {n}, {f})");

            float on = random.Range(-50f, 50f), of = on + random.Range(0.1f, 100f) * (random.Next(2) == 0 ? 1 : -1);
            GL.LoadIdentity();
            GL.Ortho(l, r, b, t, on, of);
            MathAssert.Elements(ProjectionMatrix(), Matrix4.Ortho(l, r, b, t, on, of).OpenGL, Tol, $"Ortho({l}, {r}, {b}, {t}, {on}, {of})");
        }
        GLCheck.ThrowIfError("projections");
    }

    [Test]
    public void BookPerspectiveHelperWithGLFrustumEqualsMatrix4Perspective()
    {
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Projection);
        foreach (var (fov, aspect, near, far) in new[] { (60f, 4f / 3f, 0.01f, 1000f), (60f, 4f / 3f, 0.1f, 100f), (90f, 1f, 1f, 10f), (30f, 2.5f, 0.5f, 70f) })
        {
            // The book's helper: yMax = near·tan(fov·π/360), xMax = yMax·aspect, GL.Frustum(-xMax, xMax, -yMax, yMax, near, far).
            float yMax = near * (float)Math.Tan(fov * Math.PI / 360.0f);
            float xMax = yMax * aspect;
            GL.LoadIdentity();
            GL.Frustum(-xMax, xMax, -yMax, yMax, near, far);
            MathAssert.Elements(ProjectionMatrix(), Matrix4.Perspective(fov, aspect, near, far).OpenGL, Tol, $"Perspective({fov}, {aspect}, {near}, {far})");
        }
    }

    [Test]
    public void LoadMatrixAndMultMatrixTakeTheOpenGLArray()
    {
        // If OpenGL were given the row-major array, the translation would land in the bottom row and
        // GL.Translate after the load would not compose as ours does.
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Modelview);
        var random = new Random(1510);
        for (int i = 0; i < 50; i++)
        {
            Matrix4 a = random.NextModel(), b = random.NextModel();
            GL.LoadMatrix(a.OpenGL);
            GL.MultMatrix(b.OpenGL);
            GL.Translate(1f, 2f, 3f);
            MathAssert.Elements(Modelview(), (a * b * Matrix4.Translate(1, 2, 3)).OpenGL, Tol, $"LoadMatrix/MultMatrix {i}");
            Assert.That(Matrix4.FromOpenGL(Modelview()).Matrix, Is.EqualTo((a * b * Matrix4.Translate(1, 2, 3)).Matrix).Within(1e-4f * 50));
        }
        GLCheck.ThrowIfError("LoadMatrix/MultMatrix");
    }

    [Test]
    public void MatrixStackMatchesTheGLModelviewStack()
    {
        using var ctx = new OffscreenContext(4, 4);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        var stack = new MatrixStack();
        var random = new Random(1519);
        for (int step = 0; step < 2000; step++)
        {
            int op = random.Next(5);
            if (op == 0 && stack.Count < 30)
            {
                GL.PushMatrix();
                stack.Push();
            }
            else if (op == 1 && stack.Count > 1)
            {
                GL.PopMatrix();
                stack.Pop();
            }
            else if (op == 2)
            {
                Matrix4 m = random.NextModel();
                GL.MultMatrix(m.OpenGL);
                stack.Mul(m);
            }
            else if (op == 3 && random.Next(4) == 0)
            {
                Matrix4 m = random.NextModel();
                GL.LoadMatrix(m.OpenGL);
                stack.Load(m);
            }
            else
            {
                // Keep the numbers bounded: a long random product would grow without limit.
                GL.LoadIdentity();
                stack.LoadIdentity();
            }
            MathAssert.Elements(Modelview(), stack.OpenGL, 1e-4f, $"step {step} (op {op}, depth {stack.Count})");
            var depth = new int[1];
            GL.GetInteger(GetPName.ModelviewStackDepth, depth);
            Assert.That(depth[0], Is.EqualTo(stack.Count), $"stack depth after step {step}");
        }
        GLCheck.ThrowIfError("stack");
    }

    [Test]
    public void ProjectedPointsLightThePixelsOurMathsPredicts()
    {
        // End to end: projection, LookAt and a model matrix loaded into GL; each point must light exactly the
        // pixel given by our clip → NDC → window mapping (window origin bottom-left, image rows top first).
        const int W = 160, H = 120;
        using var ctx = new OffscreenContext(W, H);
        GL.Viewport(0, 0, W, H);
        Matrix4 projection = Matrix4.Perspective(60f, (float)W / H, 0.1f, 100f);
        Matrix4 view = Matrix4.LookAt(new Vector3(10, 5, 15), new Vector3(0, 1, 0), new Vector3(0, 1, 0));
        Matrix4 model = Matrix4.Translate(-1, 1, 0) * Matrix4.AngleAxis(30, 0, 1, 0) * Matrix4.Scale(0.5f);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(projection.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadMatrix((view * model).OpenGL);
        GL.ClearColor(0f, 0f, 0f, 1f);
        GL.Clear(ClearBufferMask.ColorBufferBit);
        GL.PointSize(1f);

        var random = new Random(1523);
        var expected = new HashSet<(int x, int y)>();
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Points);
        for (int attempt = 0; expected.Count < 40; attempt++)
        {
            Assert.That(attempt, Is.LessThan(100000), "too few random points land inside the view; is the projection right?");
            Vector3 p = random.NextVector(6f);
            Vector3 ndc = Matrix4.MultiplyPoint(projection * view * model, p);
            if (MathF.Abs(ndc.X) > 0.95f || MathF.Abs(ndc.Y) > 0.95f || MathF.Abs(ndc.Z) > 0.99f) continue;
            float xw = (ndc.X + 1f) / 2f * W, yw = (ndc.Y + 1f) / 2f * H;
            // Skip points near a pixel edge, where float rounding may pick either neighbour.
            if (Frac(xw) < 0.2f || Frac(xw) > 0.8f || Frac(yw) < 0.2f || Frac(yw) > 0.8f) continue;
            var pixel = ((int)MathF.Floor(xw), H - 1 - (int)MathF.Floor(yw));
            if (!expected.Add(pixel)) continue;
            GL.Vertex3(p.X, p.Y, p.Z);
        }
        GL.End();
        GLCheck.ThrowIfError("points");

        var image = ctx.ReadPixels();
        var lit = new HashSet<(int x, int y)>();
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (image[x, y].R > 128) lit.Add((x, y));
        Assert.That(lit, Is.EquivalentTo(expected), "the lit pixels are exactly the ones our maths predicts");
    }

    static float Frac(float v) => v - MathF.Floor(v);
}
