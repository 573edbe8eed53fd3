using Math_Implementation;

namespace Tests.MathTests;

/// <summary>Comparisons and seeded random inputs shared by the maths tests.</summary>
static class MathAssert
{
    /// <summary>Each element equal within <paramref name="tolerance"/> · max(1, |expected|).</summary>
    public static void Elements(float[] expected, float[] actual, float tolerance, string what) =>
        Elements(expected, actual, tolerance, () => what);

    static void Elements(float[] expected, float[] actual, float tolerance, Func<string> what)
    {
        Assert.That(actual, Has.Length.EqualTo(expected.Length), what);
        for (int i = 0; i < expected.Length; i++)
        {
            float allowed = tolerance * MathF.Max(1f, MathF.Abs(expected[i]));
            if (MathF.Abs(actual[i] - expected[i]) <= allowed) continue; // messages are built only for failures
            Assert.That(actual[i], Is.EqualTo(expected[i]).Within(allowed),
                $"{what()}: element {i} differs\nexpected {Format(expected)}\nactual   {Format(actual)}");
        }
    }

    /// <summary>Compares row-major element arrays (<see cref="Matrix4.Matrix"/>).</summary>
    public static void Matrix(Matrix4 expected, Matrix4 actual, float tolerance, string what) =>
        Elements(expected.Matrix, actual.Matrix, tolerance, () => what + $"\nexpected\n{expected}\nactual\n{actual}\n");

    /// <summary>Compares with a matrix written as its four rows.</summary>
    public static void Rows(float[,] expectedRows, Matrix4 actual, float tolerance, string what)
    {
        var expected = new float[16];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) expected[i * 4 + j] = expectedRows[i, j];
        Matrix(new Matrix4(expected), actual, tolerance, what);
    }

    public static void Vector(Vector3 expected, Vector3 actual, float tolerance, string what)
    {
        Assert.That(actual.X, Is.EqualTo(expected.X).Within(tolerance), $"{what}: X of {actual}, expected {expected}");
        Assert.That(actual.Y, Is.EqualTo(expected.Y).Within(tolerance), $"{what}: Y of {actual}, expected {expected}");
        Assert.That(actual.Z, Is.EqualTo(expected.Z).Within(tolerance), $"{what}: Z of {actual}, expected {expected}");
    }

    public static string Format(float[] values) =>
        "{" + string.Join(", ", values.Select(v => v.ToString("0.######", System.Globalization.CultureInfo.InvariantCulture))) + "}";

    // ---- seeded random inputs --------------------------------------------------------------------

    public static float Range(this Random random, float min, float max) => min + (float)random.NextDouble() * (max - min);

    public static Vector3 NextVector(this Random random, float extent) =>
        new(random.Range(-extent, extent), random.Range(-extent, extent), random.Range(-extent, extent));

    /// <summary>A random direction that is not close to zero (for rotation axes).</summary>
    public static Vector3 NextAxis(this Random random)
    {
        while (true)
        {
            Vector3 v = random.NextVector(1f);
            if (v.Length > 0.2f) return v;
        }
    }

    /// <summary>A random general 4x4 matrix with elements in [-1, 1].</summary>
    public static Matrix4 NextMatrix(this Random random)
    {
        var m = new float[16];
        for (int i = 0; i < 16; i++) m[i] = random.Range(-1f, 1f);
        return new Matrix4(m);
    }

    /// <summary>A random model matrix T·R·S (scale factors 0.25..3, possibly mirrored).</summary>
    public static Matrix4 NextModel(this Random random)
    {
        Vector3 scale = new(random.Range(0.25f, 3f), random.Range(0.25f, 3f), random.Range(0.25f, 3f));
        if (random.Next(4) == 0) scale.X = -scale.X;
        return Matrix4.Translate(random.NextVector(10f))
             * Matrix4.AngleAxis(random.Range(-360f, 360f), random.NextAxis())
             * Matrix4.Scale(scale);
    }
}
