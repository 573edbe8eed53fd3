using Math_Implementation;

namespace Tests.MathTests;

/// <summary>Algebraic identities of Matrix4 over many seeded random inputs.</summary>
public class MatrixIdentityTests
{
    static IEnumerable<Matrix4> Invertibles(int seed, int count)
    {
        var random = new Random(seed);
        for (int i = 0; i < count; i++)
        {
            switch (i % 4)
            {
                case 0: yield return random.NextModel(); break;
                case 1:
                    yield return Matrix4.LookAt(random.NextVector(20f) + new Vector3(0, 0, 25), random.NextVector(5f), new Vector3(0, 1, 0));
                    break;
                case 2:
                    float n = random.Range(0.01f, 2f);
                    yield return Matrix4.Perspective(random.Range(20f, 120f), random.Range(0.5f, 2.5f), n, n + random.Range(1f, 100f));
                    break;
                default:
                    // A general matrix, skipping badly conditioned ones (their inverse is not float-accurate).
                    Matrix4 g;
                    do g = random.NextMatrix(); while (MathF.Abs(Matrix4.Determinant(g)) < 0.05f);
                    yield return g;
                    break;
            }
        }
    }

    [Test]
    public void InverseTimesMatrixIsIdentity()
    {
        int index = 0;
        foreach (Matrix4 m in Invertibles(1551, 1000))
        {
            Matrix4 inverse = Matrix4.Inverse(m);
            MathAssert.Matrix(new Matrix4(), m * inverse, 2e-4f, $"M·M⁻¹ (case {index})\nM =\n{m}");
            MathAssert.Matrix(new Matrix4(), inverse * m, 2e-4f, $"M⁻¹·M (case {index})\nM =\n{m}");
            index++;
        }
    }

    [Test]
    public void InversesOfTheBuildingBlocksAreTheObviousOnes()
    {
        var random = new Random(1553);
        for (int i = 0; i < 200; i++)
        {
            Vector3 t = random.NextVector(10f);
            float angle = random.Range(-360f, 360f);
            Vector3 axis = random.NextAxis();
            var s = new Vector3(random.Range(0.1f, 4f), random.Range(0.1f, 4f), random.Range(0.1f, 4f));
            MathAssert.Matrix(Matrix4.Translate(t * -1f), Matrix4.Inverse(Matrix4.Translate(t)), 1e-5f, "T⁻¹ = T(−t)");
            MathAssert.Matrix(Matrix4.AngleAxis(-angle, axis), Matrix4.Inverse(Matrix4.AngleAxis(angle, axis)), 1e-5f, "R⁻¹ = R(−θ)");
            MathAssert.Matrix(Matrix4.Transpose(Matrix4.AngleAxis(angle, axis)), Matrix4.Inverse(Matrix4.AngleAxis(angle, axis)), 1e-5f, "R⁻¹ = Rᵀ");
            MathAssert.Matrix(Matrix4.Scale(1 / s.X, 1 / s.Y, 1 / s.Z), Matrix4.Inverse(Matrix4.Scale(s)), 1e-5f, "S⁻¹ = S(1/s)");
            // inv(T·R·S) = S⁻¹·R⁻¹·T⁻¹: undo in the reverse order (the book's 1.5.6 "UNDO" gets this wrong).
            Matrix4 model = Matrix4.Translate(t) * Matrix4.AngleAxis(angle, axis) * Matrix4.Scale(s);
            MathAssert.Matrix(Matrix4.Scale(1 / s.X, 1 / s.Y, 1 / s.Z) * Matrix4.AngleAxis(-angle, axis) * Matrix4.Translate(t * -1f),
                Matrix4.Inverse(model), 1e-4f, "inv(T·R·S)");
        }
    }

    [Test]
    public void SingularMatricesAreRefused()
    {
        var ex = Assert.Throws<ArgumentException>(() => Matrix4.Inverse(Matrix4.Scale(1f, 0f, 1f)));
        Assert.That(ex!.Message, Does.Contain("singular"));
        Assert.Throws<ArgumentException>(() => Matrix4.Inverse(new Matrix4(1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1)));
        Assert.That(Matrix4.Determinant(Matrix4.Scale(1f, 0f, 1f)), Is.EqualTo(0f));
    }

    [Test]
    public void TransposeOfAProductIsTheReversedProductOfTransposes()
    {
        var random = new Random(1555);
        for (int i = 0; i < 500; i++)
        {
            Matrix4 a = random.NextMatrix(), b = random.NextMatrix();
            MathAssert.Matrix(Matrix4.Transpose(b) * Matrix4.Transpose(a), Matrix4.Transpose(a * b), 1e-5f, "(AB)ᵀ = BᵀAᵀ");
            MathAssert.Matrix(a, Matrix4.Transpose(Matrix4.Transpose(a)), 0f, "(Aᵀ)ᵀ = A");
            MathAssert.Matrix(a, Matrix4.FromOpenGL(a.OpenGL), 0f, "FromOpenGL(A.OpenGL) = A");
        }
    }

    [Test]
    public void MultiplicationIsAssociativeButNotCommutative()
    {
        var random = new Random(1557);
        int differ = 0;
        for (int i = 0; i < 500; i++)
        {
            Matrix4 a = random.NextModel(), b = random.NextModel(), c = random.NextModel();
            MathAssert.Matrix(a * (b * c), (a * b) * c, 1e-4f, "A(BC) = (AB)C");
            Matrix4 ab = a * b, ba = b * a;
            if (Enumerable.Range(0, 16).Any(k => MathF.Abs(ab.Matrix[k] - ba.Matrix[k]) > 1e-3f)) differ++;
            var v = new Vector4(random.NextVector(5f), 1f);
            Vector4 left = (a * b) * v, right = a * (b * v);
            MathAssert.Elements([left.X, left.Y, left.Z, left.W], [right.X, right.Y, right.Z, right.W], 1e-4f, "(AB)v = A(Bv): B acts first");
        }
        Assert.That(differ, Is.GreaterThan(490), "AB ≠ BA for almost every random pair");
    }

    [Test]
    public void IdentityIsNeutral()
    {
        var random = new Random(1559);
        for (int i = 0; i < 100; i++)
        {
            Matrix4 a = random.NextMatrix();
            MathAssert.Matrix(a, a * Matrix4.Identity, 0f, "A·I");
            MathAssert.Matrix(a, Matrix4.Identity * a, 0f, "I·A");
        }
    }

    [Test]
    public void DeterminantIsMultiplicativeAndKnownForTheBuildingBlocks()
    {
        var random = new Random(1561);
        for (int i = 0; i < 300; i++)
        {
            Matrix4 a = random.NextMatrix(), b = random.NextMatrix();
            Assert.That(Matrix4.Determinant(a * b), Is.EqualTo(Matrix4.Determinant(a) * Matrix4.Determinant(b)).Within(1e-4f), "det(AB) = det A · det B");
            Assert.That(Matrix4.Determinant(Matrix4.Transpose(a)), Is.EqualTo(Matrix4.Determinant(a)).Within(1e-6f), "det Aᵀ = det A");
            Vector3 s = random.NextVector(3f);
            Assert.That(Matrix4.Determinant(Matrix4.Scale(s)), Is.EqualTo(s.X * s.Y * s.Z).Within(1e-5f * MathF.Max(1f, MathF.Abs(s.X * s.Y * s.Z))));
            Assert.That(Matrix4.Determinant(Matrix4.Translate(s)), Is.EqualTo(1f).Within(1e-6f));
            Assert.That(Matrix4.Determinant(Matrix4.AngleAxis(random.Range(-360, 360), random.NextAxis())), Is.EqualTo(1f).Within(1e-5f));
        }
    }

    [Test]
    public void RotationsPreserveLengthsAndComposeByAngle()
    {
        var random = new Random(1563);
        for (int i = 0; i < 300; i++)
        {
            Vector3 axis = random.NextAxis(), v = random.NextVector(5f);
            float a = random.Range(-180f, 180f), b = random.Range(-180f, 180f);
            Matrix4 r = Matrix4.AngleAxis(a, axis);
            Assert.That(Matrix4.MultiplyVector(r, v).Length, Is.EqualTo(v.Length).Within(1e-5f * MathF.Max(1f, v.Length)));
            MathAssert.Vector(Vector3.Normalize(axis), Matrix4.MultiplyVector(r, Vector3.Normalize(axis)), 1e-5f, "the axis is fixed");
            MathAssert.Matrix(Matrix4.AngleAxis(a + b, axis), Matrix4.AngleAxis(a, axis) * Matrix4.AngleAxis(b, axis), 1e-5f, "R(a)R(b) = R(a+b)");
            MathAssert.Matrix(Matrix4.AngleAxis(a, Vector3.Normalize(axis) * 7f), r, 1e-6f, "axis length does not matter");
            MathAssert.Matrix(Matrix4.XRotation(a), Matrix4.AngleAxis(a, 1, 0, 0), 1e-6f, "XRotation = AngleAxis about X");
            MathAssert.Matrix(Matrix4.YRotation(a), Matrix4.AngleAxis(a, 0, 1, 0), 1e-6f, "YRotation = AngleAxis about Y");
            MathAssert.Matrix(Matrix4.ZRotation(a), Matrix4.AngleAxis(a, 0, 0, 1), 1e-6f, "ZRotation = AngleAxis about Z");
        }
        Assert.Throws<ArgumentException>(() => Matrix4.AngleAxis(30, 0, 0, 0));
    }

    [Test]
    public void PointsTranslateAndDirectionsDoNot()
    {
        Matrix4 m = Matrix4.Translate(1, 2, 3) * Matrix4.ZRotation(90) * Matrix4.Scale(2f);
        MathAssert.Vector(new Vector3(1, 4, 3), Matrix4.MultiplyPoint(m, Vector3.UnitX), 1e-6f, "S then R then T, read right to left");
        MathAssert.Vector(new Vector3(0, 2, 0), Matrix4.MultiplyVector(m, Vector3.UnitX), 1e-6f, "a direction ignores the translation");
        MathAssert.Vector(Matrix4.MultiplyPoint(m, Vector3.UnitX), m * Vector3.UnitX, 0f, "m * Vector3 is a point");
        // The book's camera position: the view matrix's inverse applied to the origin.
        MathAssert.Vector(new Vector3(10, 5, 15), Matrix4.Inverse(Matrix4.LookAt(new Vector3(10, 5, 15), Vector3.Zero, Vector3.UnitY)) * new Vector3(0, 0, 0),
            1e-4f, "Inverse(View) * origin = camera position");
        // MultiplyPoint divides by w: a point on the near plane of a perspective lands on NDC z = −1.
        Vector3 ndc = Matrix4.MultiplyPoint(Matrix4.Perspective(60, 1, 0.5f, 10f), new Vector3(0, 0, -0.5f));
        Assert.That(ndc.Z, Is.EqualTo(-1f).Within(1e-5f));
        ndc = Matrix4.MultiplyPoint(Matrix4.Perspective(60, 1, 0.5f, 10f), new Vector3(0, 0, -10f));
        Assert.That(ndc.Z, Is.EqualTo(1f).Within(1e-5f));
    }

    [Test]
    public void BadArgumentsGetClearErrors()
    {
        Assert.Throws<ArgumentException>(() => _ = new Matrix4(new float[15]));
        Assert.Throws<ArgumentException>(() => Matrix4.FromOpenGL(new float[17]));
        Assert.Throws<ArgumentOutOfRangeException>(() => _ = new Matrix4()[4, 0]);
        Assert.Throws<ArgumentOutOfRangeException>(() => _ = new Matrix4()[0, -1]);
        Assert.Throws<ArgumentException>(() => Matrix4.Ortho(1, 1, -1, 1, -1, 1));
        Assert.Throws<ArgumentOutOfRangeException>(() => Matrix4.Frustum(-1, 1, -1, 1, 0, 10), "near must be > 0");
        Assert.Throws<ArgumentOutOfRangeException>(() => Matrix4.Frustum(-1, 1, -1, 1, 5, 2), "far must be > near");
        Assert.Throws<ArgumentOutOfRangeException>(() => Matrix4.Perspective(180, 1, 0.1f, 10));
        var aspect = Assert.Throws<ArgumentOutOfRangeException>(() => Matrix4.Perspective(60, 0, 0.1f, 10), "aspect 0: a zero-height window");
        Assert.That(aspect!.ParamName, Is.EqualTo("aspect"));
    }

    [Test]
    public void MatricesAreIndependentCopies()
    {
        var rows = new float[] { 1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
        var m = new Matrix4(rows);
        rows[3] = 99;
        Assert.That(m[0, 3], Is.EqualTo(5f), "the array constructor copies");
        var copy = new Matrix4(m);
        copy[0, 3] = 7;
        Assert.That(m[0, 3], Is.EqualTo(5f), "the copy constructor is deep");
        float[] gl = m.OpenGL;
        gl[12] = 42;
        Assert.That(m[0, 3], Is.EqualTo(5f), "OpenGL returns a fresh array");
    }
}
