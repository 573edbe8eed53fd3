using Math_Implementation;

namespace Tests.MathTests;

/// <summary>
/// Reference matrices for section 1.5's helpers, computed
/// independently of this library. Row-major, column-vector convention; a transposed layout or a wrong sign
/// fails these.
/// </summary>
public class ReferenceMatrixTests
{
    const float Tol = 1e-5f;

    [Test]
    public void StorageIsRowMajorWithTranslationInColumnThree()
    {
        Matrix4 t = Matrix4.Translate(new Vector3(1, 2, 3));
        Assert.That(t[0, 3], Is.EqualTo(1f));
        Assert.That(t[1, 3], Is.EqualTo(2f));
        Assert.That(t[2, 3], Is.EqualTo(3f));
        Assert.That(t.Matrix[3], Is.EqualTo(1f), "[i,j] = Matrix[i*4+j], so [0,3] is index 3");
        Assert.That(t.Matrix[7], Is.EqualTo(2f));
        Assert.That(t.Matrix[11], Is.EqualTo(3f));
    }

    [Test]
    public void OpenGLArrayOfATranslationHasTheTranslationAtTwelveToFourteen()
    {
        float[] expected = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1];
        Assert.That(Matrix4.Translate(new Vector3(1, 2, 3)).OpenGL, Is.EqualTo(expected));
    }

    [Test]
    public void OpenGLIsTheTransposeOfTheRowMajorStorage()
    {
        // The book's exercise (with its "I G K L" typo fixed): A..P row by row.
        float[] letters = Enumerable.Range(0, 16).Select(i => (float)i).ToArray(); // A=0 … P=15
        var m = new Matrix4(letters);
        // GL storage: A E I M B F J N C G K O D H L P
        float[] expected = [0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15];
        Assert.That(m.OpenGL, Is.EqualTo(expected));
        Assert.That(Matrix4.Transpose(m).Matrix, Is.EqualTo(expected));
        Assert.That(Matrix4.FromOpenGL(expected).Matrix, Is.EqualTo(letters));
    }

    [Test]
    public void SixteenFloatConstructorIsRowMajor()
    {
        var m = new Matrix4(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
        Assert.That(m[1, 0], Is.EqualTo(5f));
        Assert.That(m[0, 1], Is.EqualTo(2f));
        Assert.That(m[3, 3], Is.EqualTo(16f));
    }

    [Test]
    public void DefaultConstructorIsIdentity()
    {
        Assert.That(new Matrix4().Matrix, Is.EqualTo(new float[] { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }));
    }

    [Test]
    public void AngleAxis90AboutZ()
    {
        MathAssert.Rows(new float[,] { { 0, -1, 0, 0 }, { 1, 0, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } },
            Matrix4.AngleAxis(90, 0, 0, 1), Tol, "AngleAxis(90, 0,0,1)");
    }

    [Test]
    public void RotationsAreCounterClockwise()
    {
        // Looking down each axis towards the origin, +90° turns the next axis into the one after it.
        MathAssert.Vector(new Vector3(0, 0, 1), Matrix4.MultiplyVector(Matrix4.XRotation(90), Vector3.UnitY), Tol, "Rx(90)·Y = Z");
        MathAssert.Vector(new Vector3(1, 0, 0), Matrix4.MultiplyVector(Matrix4.YRotation(90), Vector3.UnitZ), Tol, "Ry(90)·Z = X");
        MathAssert.Vector(new Vector3(0, 1, 0), Matrix4.MultiplyVector(Matrix4.ZRotation(90), Vector3.UnitX), Tol, "Rz(90)·X = Y");
    }

    [Test]
    public void RotateSampleMapsXyzToMinusXMinusZMinusY()
    {
        // 1.5.4.2 "On your own": Rx(90)·Rz(180) maps (x, y, z) to (−x, −z, −y).
        Matrix4 m = Matrix4.AngleAxis(90, 1, 0, 0) * Matrix4.AngleAxis(180, 0, 0, 1);
        MathAssert.Vector(new Vector3(-1, -3, -2), Matrix4.MultiplyPoint(m, new Vector3(1, 2, 3)), Tol, "Rx90·Rz180");
    }

    [Test]
    public void Perspective60_4by3_Near001_Far1000()
    {
        MathAssert.Rows(new float[,] { { 1.29904f, 0, 0, 0 }, { 0, 1.73205f, 0, 0 }, { 0, 0, -1.00002f, -0.02000f }, { 0, 0, -1, 0 } },
            Matrix4.Perspective(60, 4f / 3f, 0.01f, 1000f), Tol, "Perspective(60, 4/3, 0.01, 1000)");
    }

    [Test]
    public void Perspective60_4by3_Near01_Far100()
    {
        MathAssert.Rows(new float[,] { { 1.29904f, 0, 0, 0 }, { 0, 1.73205f, 0, 0 }, { 0, 0, -1.00200f, -0.20020f }, { 0, 0, -1, 0 } },
            Matrix4.Perspective(60, 4f / 3f, 0.1f, 100f), Tol, "Perspective(60, 4/3, 0.1, 100)");
    }

    [Test]
    public void FrustumHasMinusOneAtThreeTwoAndZeroAtThreeThree()
    {
        Matrix4 f = Matrix4.Frustum(-1, 2, -3, 4, 1, 10);
        Assert.That(f[3, 2], Is.EqualTo(-1f));
        Assert.That(f[3, 3], Is.EqualTo(0f));
        Assert.That(f[0, 2], Is.EqualTo(1f / 3f).Within(Tol), "A = (r+l)/(r-l)");
        Assert.That(f[1, 2], Is.EqualTo(1f / 7f).Within(Tol), "B = (t+b)/(t-b)");
        Assert.That(f[2, 3], Is.EqualTo(-20f / 9f).Within(Tol), "D = -2fn/(f-n)");
    }

    [Test]
    public void SymmetricFrustumEqualsPerspective()
    {
        float yMax = 0.1f * MathF.Tan(60f * MathF.PI / 360f);
        MathAssert.Matrix(Matrix4.Frustum(-yMax * 1.5f, yMax * 1.5f, -yMax, yMax, 0.1f, 50f),
            Matrix4.Perspective(60, 1.5f, 0.1f, 50f), Tol, "Frustum(-x,x,-y,y,n,f) == Perspective");
    }

    [Test]
    public void OrthoFives()
    {
        MathAssert.Rows(new float[,] { { 0.2f, 0, 0, 0 }, { 0, 0.2f, 0, 0 }, { 0, 0, -0.2f, 0 }, { 0, 0, 0, 1 } },
            Matrix4.Ortho(-5, 5, -5, 5, -5, 5), Tol, "Ortho(±5)");
    }

    [Test]
    public void OrthoRobot()
    {
        float a = 4f / 3f;
        MathAssert.Rows(new float[,] { { 0.03f, 0, 0, 0 }, { 0, 0.04f, 0, 0 }, { 0, 0, -0.04f, 0 }, { 0, 0, 0, 1 } },
            Matrix4.Ortho(-25 * a, 25 * a, -25, 25, -25, 25), Tol, "Ortho(±25a, ±25, ±25)");
    }

    [Test]
    public void OrthoPixelPerfectHasYDown()
    {
        MathAssert.Rows(new float[,] { { 0.0025f, 0, 0, -1 }, { 0, -0.003333333f, 0, 1 }, { 0, 0, -1, 0 }, { 0, 0, 0, 1 } },
            Matrix4.Ortho(0, 800, 600, 0, -1, 1), Tol, "Ortho(0,800,600,0,-1,1)");
    }

    static readonly Vector3 Up = new(0, 1, 0);

    [Test]
    public void LookAtRoboto()
    {
        MathAssert.Rows(new float[,]
            {
                { 0.83205f, 0, -0.55470f, 0 },
                { -0.14825f, 0.96362f, -0.22237f, 0 },
                { 0.53452f, 0.26726f, 0.80178f, -18.70829f },
                { 0, 0, 0, 1 },
            }, Matrix4.LookAt(new Vector3(10, 5, 15), Vector3.Zero, Up), Tol, "LookAt((10,5,15), 0, up)");
    }

    [Test]
    public void LookAtHalfHalfHalf()
    {
        MathAssert.Rows(new float[,]
            {
                { 0.70711f, 0, -0.70711f, 0 },
                { -0.40825f, 0.81650f, -0.40825f, 0 },
                { 0.57735f, 0.57735f, 0.57735f, -0.86603f },
                { 0, 0, 0, 1 },
            }, Matrix4.LookAt(new Vector3(0.5f, 0.5f, 0.5f), Vector3.Zero, Up), Tol, "LookAt((0.5,0.5,0.5), 0, up)");
        Assert.That(Matrix4.LookAt(new Vector3(10, 10, 10), Vector3.Zero, Up)[2, 3], Is.EqualTo(-17.32051f).Within(Tol));
    }

    [Test]
    public void LookAtMatrixDemo1()
    {
        MathAssert.Rows(new float[,]
            {
                { 0, 0, -1, 0 },
                { -0.37139f, 0.92848f, 0, 0 },
                { 0.92848f, 0.37139f, 0, -10.77033f },
                { 0, 0, 0, 1 },
            }, Matrix4.LookAt(new Vector3(10, 4, 0), Vector3.Zero, Up), Tol, "LookAt((10,4,0), 0, up)");
    }

    [Test]
    public void LookAtCustomStackExample()
    {
        MathAssert.Rows(new float[,]
            {
                { -0.37139f, 0, 0.92848f, 0 },
                { 0.63175f, 0.73283f, 0.25270f, 0 },
                { -0.68041f, 0.68041f, -0.27217f, -7.34847f },
                { 0, 0, 0, 1 },
            }, Matrix4.LookAt(new Vector3(-5, 5, -2), Vector3.Zero, Up), Tol, "LookAt((-5,5,-2), 0, up)");
    }

    [Test]
    public void WorkedExampleOfDocsMath()
    {
        // docs/math.md, "Worked example": MatrixDemo1's cube, model = T(-2,1,3) · Rx(45) · S(0.5).
        Matrix4 model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45, 1, 0, 0) * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        const float h = 0.35355339f; // 0.5 · cos 45° = 0.5 · sin 45°
        MathAssert.Elements([0.5f, 0, 0, -2, 0, h, -h, 1, 0, h, h, 3, 0, 0, 0, 1], model.Matrix, Tol, "row-major Matrix");
        MathAssert.Elements([0.5f, 0, 0, 0, 0, h, h, 0, 0, -h, h, 0, -2, 1, 3, 1], model.OpenGL, Tol, "column-major OpenGL");
        MathAssert.Vector(new Vector3(-1.5f, 1f, 3.70710678f), Matrix4.MultiplyPoint(model, new Vector3(1, 1, 1)), Tol, "corner (1,1,1)");
    }
}
