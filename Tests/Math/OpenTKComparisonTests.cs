using Math_Implementation;
using TK = OpenTK;

namespace Tests.MathTests;

/// <summary>
/// Our Matrix4 against OpenTK's, where OpenTK documents its conventions: OpenTK uses <b>row</b> vectors
/// (v' = v·M, translation in Row3), so an OpenTK matrix is the transpose of ours, and its row-major fields
/// read in order are exactly our column-major <see cref="Matrix4.OpenGL"/> array. The same reason makes
/// OpenTK compose left to right: tk(A)·tk(B) = (B·A)ᵀ.
/// </summary>
public class OpenTKComparisonTests
{
    const float Tol = 1e-5f;

    static float[] Flatten(TK.Matrix4 m) =>
    [
        m.M11, m.M12, m.M13, m.M14, m.M21, m.M22, m.M23, m.M24,
        m.M31, m.M32, m.M33, m.M34, m.M41, m.M42, m.M43, m.M44,
    ];

    static TK.Matrix4 ToOpenTK(Matrix4 ours)
    {
        float[] a = ours.OpenGL;
        return new TK.Matrix4(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12], a[13], a[14], a[15]);
    }

    static TK.Vector3 ToOpenTK(Vector3 v) => new(v.X, v.Y, v.Z);

    static float Radians(float degrees) => degrees * MathF.PI / 180f;

    [Test]
    public void TranslationScaleAndRotationsMatchOpenTK()
    {
        var random = new Random(1531);
        for (int i = 0; i < 200; i++)
        {
            Vector3 v = random.NextVector(10f);
            float angle = random.Range(-360f, 360f);
            MathAssert.Elements(Flatten(TK.Matrix4.CreateTranslation(v.X, v.Y, v.Z)), Matrix4.Translate(v).OpenGL, Tol, "CreateTranslation");
            MathAssert.Elements(Flatten(TK.Matrix4.CreateScale(v.X, v.Y, v.Z)), Matrix4.Scale(v).OpenGL, Tol, "CreateScale");
            MathAssert.Elements(Flatten(TK.Matrix4.CreateRotationX(Radians(angle))), Matrix4.XRotation(angle).OpenGL, Tol, $"CreateRotationX({angle}°)");
            MathAssert.Elements(Flatten(TK.Matrix4.CreateRotationY(Radians(angle))), Matrix4.YRotation(angle).OpenGL, Tol, $"CreateRotationY({angle}°)");
            MathAssert.Elements(Flatten(TK.Matrix4.CreateRotationZ(Radians(angle))), Matrix4.ZRotation(angle).OpenGL, Tol, $"CreateRotationZ({angle}°)");
            Vector3 axis = Vector3.Normalize(random.NextAxis());
            MathAssert.Elements(Flatten(TK.Matrix4.CreateFromAxisAngle(ToOpenTK(axis), Radians(angle))),
                Matrix4.AngleAxis(angle, axis).OpenGL, Tol, $"CreateFromAxisAngle({axis}, {angle}°)");
        }
    }

    [Test]
    public void ProjectionsMatchOpenTK()
    {
        var random = new Random(1533);
        for (int i = 0; i < 200; i++)
        {
            float l = random.Range(-10f, 5f), r = l + random.Range(0.1f, 10f);
            float b = random.Range(-10f, 5f), t = b + random.Range(0.1f, 10f);
            float n = random.Range(0.01f, 5f), f = n + random.Range(0.1f, 1000f);
            MathAssert.Elements(Flatten(TK.Matrix4.CreatePerspectiveOffCenter(l, r, b, t, n, f)),
                Matrix4.Frustum(l, r, b, t, n, f).OpenGL, Tol, "CreatePerspectiveOffCenter");
            MathAssert.Elements(Flatten(TK.Matrix4.CreateOrthographicOffCenter(l, r, b, t, -n, f)),
                Matrix4.Ortho(l, r, b, t, -n, f).OpenGL, Tol, "CreateOrthographicOffCenter");
            float fov = random.Range(10f, 170f), aspect = random.Range(0.25f, 4f);
            MathAssert.Elements(Flatten(TK.Matrix4.CreatePerspectiveFieldOfView(Radians(fov), aspect, n, f)),
                Matrix4.Perspective(fov, aspect, n, f).OpenGL, 2e-5f, $"CreatePerspectiveFieldOfView({fov}°, {aspect})");
        }
    }

    [Test]
    public void LookAtMatchesOpenTK()
    {
        var random = new Random(1535);
        for (int i = 0; i < 300; i++)
        {
            Vector3 eye = random.NextVector(20f), target = random.NextVector(5f), up = random.NextAxis();
            if (Vector3.Cross(Vector3.Normalize(target - eye), Vector3.Normalize(up)).Length < 0.1f) continue;
            MathAssert.Elements(Flatten(TK.Matrix4.LookAt(ToOpenTK(eye), ToOpenTK(target), ToOpenTK(up))),
                Matrix4.LookAt(eye, target, up).OpenGL, 2e-5f, $"LookAt({eye}, {target}, {up})");
        }
    }

    [Test]
    public void ProductInverseAndDeterminantMatchOpenTKWithItsReversedOrder()
    {
        var random = new Random(1537);
        for (int i = 0; i < 200; i++)
        {
            Matrix4 a = random.NextModel(), b = random.NextModel();
            // Row vectors: OpenTK's a*b applies a first, so it is our b·a.
            MathAssert.Elements(Flatten(ToOpenTK(a) * ToOpenTK(b)), (b * a).OpenGL, 1e-5f, "tk(a)·tk(b) = (b·a)ᵀ");
            MathAssert.Elements(Flatten(TK.Matrix4.Invert(ToOpenTK(a))), Matrix4.Inverse(a).OpenGL, 1e-4f, "Invert");
            Matrix4 g = random.NextMatrix();
            float expected = ToOpenTK(g).Determinant;
            Assert.That(Matrix4.Determinant(g), Is.EqualTo(expected).Within(1e-5f), "Determinant (unchanged by transposing)");
        }
    }
}
