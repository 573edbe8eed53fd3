using Math_Implementation;

namespace Tests.MathTests;

public class VectorTests
{
    [Test]
    public void CrossIsRightHanded()
    {
        Assert.That(Vector3.Cross(Vector3.UnitX, Vector3.UnitY), Is.EqualTo(Vector3.UnitZ));
        Assert.That(Vector3.Cross(Vector3.UnitY, Vector3.UnitZ), Is.EqualTo(Vector3.UnitX));
        Assert.That(Vector3.Cross(Vector3.UnitZ, Vector3.UnitX), Is.EqualTo(Vector3.UnitY));
        Assert.That(Vector3.Cross(Vector3.UnitY, Vector3.UnitX), Is.EqualTo(-Vector3.UnitZ));
    }

    [Test]
    public void CrossIsPerpendicularAndItsLengthIsTheParallelogramArea()
    {
        var random = new Random(1591);
        for (int i = 0; i < 500; i++)
        {
            Vector3 a = random.NextVector(5f), b = random.NextVector(5f);
            Vector3 c = Vector3.Cross(a, b);
            Assert.That(Vector3.Dot(c, a), Is.EqualTo(0f).Within(1e-4f));
            Assert.That(Vector3.Dot(c, b), Is.EqualTo(0f).Within(1e-4f));
            float cos = Vector3.Dot(a, b) / (a.Length * b.Length);
            float area = a.Length * b.Length * MathF.Sqrt(MathF.Max(0f, 1f - cos * cos));
            Assert.That(c.Length, Is.EqualTo(area).Within(1e-3f * MathF.Max(1f, area)));
        }
    }

    [Test]
    public void ArithmeticDotAndLength()
    {
        var a = new Vector3(1, 2, 3);
        var b = new Vector3(-4, 5, 0.5f);
        Assert.That(a + b, Is.EqualTo(new Vector3(-3, 7, 3.5f)));
        Assert.That(a - b, Is.EqualTo(new Vector3(5, -3, 2.5f)));
        Assert.That(a * -1.0f, Is.EqualTo(new Vector3(-1, -2, -3)), "the book's position * -1.0f");
        Assert.That(2f * a, Is.EqualTo(new Vector3(2, 4, 6)));
        Assert.That(a / 2f, Is.EqualTo(new Vector3(0.5f, 1, 1.5f)));
        Assert.That(Vector3.Dot(a, b), Is.EqualTo(7.5f));
        Assert.That(new Vector3(2, 3, 6).Length, Is.EqualTo(7f));
        Assert.That(Vector3.Distance(new Vector3(1, 1, 1), new Vector3(3, 4, 7)), Is.EqualTo(7f));
        Assert.That(new Vector4(1, 2, 3, 4) + new Vector4(1, 1, 1, 1), Is.EqualTo(new Vector4(2, 3, 4, 5)));
        Assert.That(Vector4.Dot(new Vector4(1, 2, 3, 4), new Vector4(4, 3, 2, 1)), Is.EqualTo(20f));
        Assert.That(new Vector4(new Vector3(1, 2, 3), 1f).Xyz, Is.EqualTo(a));
        Assert.That(new Vector2(3, 4).Length, Is.EqualTo(5f));
        Assert.That(new Vector2(3, 4) - new Vector2(1, 1), Is.EqualTo(new Vector2(2, 3)));
        Assert.That(a.ToString(), Is.EqualTo("(1, 2, 3)"));
        Assert.That(new Vector3(0.5f, -1.25f, 2).ToString(), Is.EqualTo("(0.5, -1.25, 2)"), "invariant culture");
    }

    [Test]
    public void NormalizeGivesUnitLengthAndRefusesZero()
    {
        var v = new Vector3(3, 0, 4);
        Assert.That(Vector3.Normalize(v), Is.EqualTo(new Vector3(0.6f, 0, 0.8f)));
        v.Normalize(); // in place, as the lighting chapter's redPosition.Normalize()
        Assert.That(v.Length, Is.EqualTo(1f).Within(1e-6f));
        Assert.That(Vector4.Normalize(new Vector4(0, 0, 0, 2)), Is.EqualTo(new Vector4(0, 0, 0, 1)));
        Assert.That(Vector2.Normalize(new Vector2(0, -3)), Is.EqualTo(new Vector2(0, -1)));
        Assert.Throws<ArgumentException>(() => Vector3.Normalize(Vector3.Zero));
        Assert.Throws<ArgumentException>(() => Vector4.Normalize(Vector4.Zero));
        Assert.Throws<ArgumentException>(() => Vector2.Normalize(Vector2.Zero));
        var zero = Vector3.Zero;
        Assert.Throws<InvalidOperationException>(() => zero.Normalize());
    }
}
