using Math_Implementation;

namespace Tests.MathTests;

/// <summary>
/// LookAt's invariants over seeded random cameras, and the two book bugs around it: the gist's up-vector
/// re-normalisation (<c>s[0]*u[0]</c>) and the "faster LookAt" multiplied in the wrong order.
/// </summary>
public class LookAtTests
{
    static readonly Vector3 Up = new(0, 1, 0);

    /// <summary>Random (eye, target, up) with up well away from the view direction.</summary>
    static IEnumerable<(Vector3 eye, Vector3 target, Vector3 up)> Cameras(int seed, int count)
    {
        var random = new Random(seed);
        int made = 0;
        while (made < count)
        {
            Vector3 eye = random.NextVector(30f), target = random.NextVector(10f);
            Vector3 up = random.Next(3) == 0 ? Up : random.NextAxis();
            if ((target - eye).Length < 0.5f) continue;
            if (Vector3.Cross(Vector3.Normalize(target - eye), Vector3.Normalize(up)).Length < 0.1f) continue;
            made++;
            yield return (eye, target, up);
        }
    }

    [Test]
    public void EyeGoesToTheOriginAndTheTargetOntoMinusZ()
    {
        foreach (var (eye, target, up) in Cameras(1541, 1000))
        {
            Matrix4 view = Matrix4.LookAt(eye, target, up);
            float scale = MathF.Max(1f, eye.Length);
            MathAssert.Vector(Vector3.Zero, Matrix4.MultiplyPoint(view, eye), 1e-5f * scale, $"eye {eye}");
            MathAssert.Vector(new Vector3(0, 0, -(target - eye).Length), Matrix4.MultiplyPoint(view, target), 1e-5f * scale,
                $"target {target} seen from {eye}");
            // World up stays in the upper half of the picture: its eye-space Y is non-negative.
            Assert.That(Matrix4.MultiplyVector(view, up).Y, Is.GreaterThanOrEqualTo(0f), "up points up on screen");
            Vector3 rightOnScreen = Matrix4.MultiplyVector(view, Vector3.Cross(target - eye, up));
            Assert.That(rightOnScreen.X, Is.GreaterThan(0f), "forward × up is screen-right");
        }
    }

    [Test]
    public void LookAtIsARigidMotion()
    {
        foreach (var (eye, target, up) in Cameras(1543, 500))
        {
            Matrix4 view = Matrix4.LookAt(eye, target, up);
            for (int i = 0; i < 3; i++)
            {
                var row = new Vector3(view[i, 0], view[i, 1], view[i, 2]);
                Assert.That(row.Length, Is.EqualTo(1f).Within(1e-5f), $"row {i} unit length");
                for (int j = i + 1; j < 3; j++)
                    Assert.That(Vector3.Dot(row, new Vector3(view[j, 0], view[j, 1], view[j, 2])), Is.EqualTo(0f).Within(1e-5f), $"rows {i},{j} orthogonal");
            }
            Assert.That(Matrix4.Determinant(view), Is.EqualTo(1f).Within(1e-5f), "right-handed, no mirror");
            Assert.That(new[] { view[3, 0], view[3, 1], view[3, 2], view[3, 3] }, Is.EqualTo(new[] { 0f, 0f, 0f, 1f }));
        }
    }

    [Test]
    public void LookAtIsTheInverseOfTheCameraWorldMatrixTransRot()
    {
        // The book's first LookAt: rot has columns right, up, -forward; view = Inverse(rot) * Inverse(trans).
        // The camera's world matrix is trans·rot (the text's "rot * trans" is the wrong way round).
        foreach (var (eye, target, up) in Cameras(1545, 300))
        {
            Vector3 f = Vector3.Normalize(target - eye);
            Vector3 r = Vector3.Normalize(Vector3.Cross(f, up));
            Vector3 u = Vector3.Cross(r, f);
            var rot = new Matrix4(r.X, u.X, -f.X, 0, r.Y, u.Y, -f.Y, 0, r.Z, u.Z, -f.Z, 0, 0, 0, 0, 1);
            Matrix4 trans = Matrix4.Translate(eye);
            Matrix4 view = Matrix4.LookAt(eye, target, up);
            MathAssert.Matrix(Matrix4.Inverse(rot) * Matrix4.Inverse(trans), view, 1e-5f, "slow LookAt == LookAt");
            MathAssert.Matrix(trans * rot, Matrix4.Inverse(view), 1e-4f, "Inverse(LookAt) is the camera world matrix trans·rot");
        }
    }

    /// <summary>The book's "faster LookAt" (<paramref name="bookOrder"/>: <c>trans * Transpose(rot)</c>) or the
    /// fixed one (<c>Transpose(rot) * trans</c>), with trans = Translate(position * -1).</summary>
    static Matrix4 FasterLookAt(Vector3 position, Vector3 target, Vector3 worldUp, bool bookOrder)
    {
        Vector3 f = Vector3.Normalize(target - position);
        Vector3 r = Vector3.Normalize(Vector3.Cross(f, worldUp));
        Vector3 u = Vector3.Cross(r, f);
        var rot = new Matrix4(r.X, u.X, -f.X, 0, r.Y, u.Y, -f.Y, 0, r.Z, u.Z, -f.Z, 0, 0, 0, 0, 1);
        Matrix4 trans = Matrix4.Translate(position * -1.0f);
        return bookOrder ? trans * Matrix4.Transpose(rot) : Matrix4.Transpose(rot) * trans;
    }

    [Test]
    public void BookFasterLookAtOrderIsWrong()
    {
        var eye = new Vector3(10, 5, 15);
        MathAssert.Matrix(FasterLookAt(eye, Vector3.Zero, Up, bookOrder: false), Matrix4.LookAt(eye, Vector3.Zero, Up), 1e-6f,
            "the fixed order is our LookAt");

        // The book's order rotates first and translates last: the eye goes to rot⁻¹·eye − eye = (0, 0, |eye|) − eye,
        // 11.8 units from where the camera should be.
        Vector3 eyeSeenByBook = Matrix4.MultiplyPoint(FasterLookAt(eye, Vector3.Zero, Up, bookOrder: true), eye);
        MathAssert.Vector(new Vector3(0, 0, eye.Length) - eye, eyeSeenByBook, 1e-4f, "book's faster LookAt does not send the eye to the origin");

        // With the camera at the origin both orders agree, which is why the bug is easy to miss.
        var target = new Vector3(-10, -5, -15);
        MathAssert.Matrix(FasterLookAt(Vector3.Zero, target, Up, bookOrder: false), FasterLookAt(Vector3.Zero, target, Up, bookOrder: true),
            1e-6f, "orders agree for a camera at the origin");
    }

    /// <summary>
    /// The book's fixed-function LookAt helper (the author's gist) as a matrix: rows s, u, −f from a
    /// column-major array, then <c>GL.Translate(-eye)</c>. With <paramref name="bookBug"/> it divides u by
    /// <c>sqrt(s[0]*u[0] + u[1]*u[1] + u[2]*u[2])</c> as the gist does.
    /// </summary>
    static Matrix4 GistLookAt(float eyeX, float eyeY, float eyeZ, float targetX, float targetY, float targetZ,
                              float upX, float upY, float upZ, bool bookBug)
    {
        float len = MathF.Sqrt(upX * upX + upY * upY + upZ * upZ);
        upX /= len; upY /= len; upZ /= len;
        float[] f = [targetX - eyeX, targetY - eyeY, targetZ - eyeZ];
        len = MathF.Sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        f[0] /= len; f[1] /= len; f[2] /= len;
        float[] s = [f[1] * upZ - f[2] * upY, f[2] * upX - f[0] * upZ, f[0] * upY - f[1] * upX];
        len = MathF.Sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        s[0] /= len; s[1] /= len; s[2] /= len;
        float[] u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]];
        len = bookBug
            ? MathF.Sqrt(s[0] * u[0] + u[1] * u[1] + u[2] * u[2])
            : MathF.Sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        u[0] /= len; u[1] /= len; u[2] /= len;
        float[] result = [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, 0, 0, 0, 1];
        return Matrix4.FromOpenGL(result) * Matrix4.Translate(-eyeX, -eyeY, -eyeZ);
    }

    [TestCase(0.5f, 0.5f, 0.5f, 1.35500f)]
    [TestCase(10f, 10f, 10f, 1.35500f)]
    [TestCase(10f, 5f, 15f, 1.08168f)]
    [TestCase(10f, 4f, 0f, 1.07703f)]
    [TestCase(-5f, 5f, -2f, 1.65234f)]
    public void BookGistLookAtStretchesTheUpRow(float x, float y, float z, float stretch)
    {
        Matrix4 ours = Matrix4.LookAt(new Vector3(x, y, z), Vector3.Zero, Up);
        MathAssert.Matrix(ours, GistLookAt(x, y, z, 0, 0, 0, 0, 1, 0, bookBug: false), 1e-5f, "the gist with u·u is our LookAt");

        Matrix4 book = GistLookAt(x, y, z, 0, 0, 0, 0, 1, 0, bookBug: true);
        for (int j = 0; j < 4; j++)
        {
            Assert.That(book[0, j], Is.EqualTo(ours[0, j]).Within(1e-5f), "right row unchanged");
            Assert.That(book[2, j], Is.EqualTo(ours[2, j]).Within(1e-5f), "forward row unchanged");
            Assert.That(book[1, j], Is.EqualTo(ours[1, j] * stretch).Within(1e-4f), $"up row ×{stretch} (element {j})");
        }
    }

    [Test]
    public void BookGistLookAtMovesTheViewportGridCornerFrom153To101()
    {
        // 1.5.8: Perspective(60, 4/3, 0.1, 100), eye (10,10,10); the grid's far corner (−10,0,−10) on 800x600.
        // The book's screenshot Chapter4_viewport.png shows it at y = 101, the buggy value.
        Matrix4 projection = Matrix4.Perspective(60f, 800f / 600f, 0.1f, 100f);
        var corner = new Vector3(-10, 0, -10);
        Vector3 correct = Matrix4.MultiplyPoint(projection * Matrix4.LookAt(new Vector3(10, 10, 10), Vector3.Zero, Up), corner);
        Vector3 buggy = Matrix4.MultiplyPoint(projection * GistLookAt(10, 10, 10, 0, 0, 0, 0, 1, 0, bookBug: true), corner);
        Assert.That((correct.X + 1) / 2 * 800, Is.EqualTo(400f).Within(0.1f));
        Assert.That((1 - correct.Y) / 2 * 600, Is.EqualTo(153.0f).Within(0.1f), "correct maths");
        Assert.That((1 - buggy.Y) / 2 * 600, Is.EqualTo(100.9f).Within(0.1f), "book-bug maths");
    }

    [Test]
    public void BookGistLookAtMovesTheLookAtExampleAxisTips()
    {
        // 1.5.4.4 LookAtExample: identity projection, eye (0.5,0.5,0.5); tips of the unit axes on 800x600.
        Matrix4 ours = Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Vector3.Zero, Up);
        Matrix4 book = GistLookAt(0.5f, 0.5f, 0.5f, 0, 0, 0, 0, 1, 0, bookBug: true);
        (float x, float y) Pixel(Matrix4 view, Vector3 p)
        {
            Vector3 ndc = Matrix4.MultiplyPoint(view, p);
            return ((ndc.X + 1) / 2 * 800, (1 - ndc.Y) / 2 * 600);
        }
        Assert.That(Pixel(ours, Vector3.UnitX).x, Is.EqualTo(682.8f).Within(0.1f));
        Assert.That(Pixel(ours, Vector3.UnitX).y, Is.EqualTo(422.5f).Within(0.1f));
        Assert.That(Pixel(ours, Vector3.UnitY).y, Is.EqualTo(55.1f).Within(0.1f));
        Assert.That(Pixel(ours, Vector3.UnitZ).x, Is.EqualTo(117.2f).Within(0.1f));
        Assert.That(Pixel(book, Vector3.UnitX).y, Is.EqualTo(466f).Within(0.5f), "book-bug X tip");
        Assert.That(Pixel(book, Vector3.UnitY).y, Is.EqualTo(-31.9f).Within(0.1f), "book-bug Y tip is off the top");
    }

    [Test]
    public void DegenerateCamerasAreRefused()
    {
        Assert.Throws<ArgumentException>(() => Matrix4.LookAt(new Vector3(1, 2, 3), new Vector3(1, 2, 3), Up));
        Assert.Throws<ArgumentException>(() => Matrix4.LookAt(new Vector3(0, 10, 0), Vector3.Zero, Up), "looking straight down with up = Y");
        Assert.Throws<ArgumentException>(() => Matrix4.LookAt(new Vector3(0, 0, 10), Vector3.Zero, Vector3.Zero));
    }
}
