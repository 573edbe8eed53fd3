using Math_Implementation;

namespace Tests.MathTests;

/// <summary>The book's MatrixStack (1.5.10.2): GL's push/pop/load/multiply semantics, with deep copies.</summary>
public class MatrixStackTests
{
    [Test]
    public void StartsWithOneIdentity()
    {
        var stack = new MatrixStack();
        Assert.That(stack.Count, Is.EqualTo(1));
        Assert.That(stack.Top.Matrix, Is.EqualTo(new Matrix4().Matrix));
        Assert.That(stack.OpenGL, Is.EqualTo(new Matrix4().OpenGL));
    }

    [Test]
    public void MulPostMultipliesLikeGL()
    {
        var stack = new MatrixStack();
        Matrix4 t = Matrix4.Translate(1, 2, 3), r = Matrix4.AngleAxis(30, 0, 1, 0), s = Matrix4.Scale(2f);
        stack.Mul(t);
        stack.Mul(r);
        stack.Mul(s);
        Assert.That(stack.Top.Matrix, Is.EqualTo((t * r * s).Matrix), "T, R, S multiplied in call order give T·R·S");
        Assert.That(stack.OpenGL, Is.EqualTo((t * r * s).OpenGL));
    }

    [Test]
    public void PushPopRestoresExactly()
    {
        var random = new Random(1571);
        var stack = new MatrixStack();
        var model = new List<Matrix4> { new() }; // an independent reference: a list of copies
        for (int step = 0; step < 5000; step++)
        {
            switch (random.Next(4))
            {
                case 0:
                    stack.Push();
                    model.Add(new Matrix4(model[^1]));
                    break;
                case 1 when model.Count > 1:
                    stack.Pop();
                    model.RemoveAt(model.Count - 1);
                    break;
                case 2:
                    Matrix4 m = random.NextModel();
                    stack.Mul(m);
                    model[^1] = model[^1] * m;
                    break;
                default:
                    Matrix4 l = random.NextModel();
                    stack.Load(l);
                    model[^1] = new Matrix4(l);
                    break;
            }
            Assert.That(stack.Count, Is.EqualTo(model.Count), $"depth at step {step}");
            Assert.That(stack.Top.Matrix, Is.EqualTo(model[^1].Matrix), $"top at step {step}");
        }
        // Unwind: every Pop gives back exactly the matrix that was current before its Push.
        while (model.Count > 1)
        {
            stack.Pop();
            model.RemoveAt(model.Count - 1);
            Assert.That(stack.Top.Matrix, Is.EqualTo(model[^1].Matrix));
        }
    }

    [Test]
    public void ChangesAfterPushDoNotLeakBelow()
    {
        var stack = new MatrixStack();
        stack.Load(Matrix4.Translate(1, 0, 0));
        stack.Push();
        stack.Mul(Matrix4.Scale(5f));
        stack.Pop();
        Assert.That(stack.Top.Matrix, Is.EqualTo(Matrix4.Translate(1, 0, 0).Matrix), "the Mul after Push did not leak below");
    }

    [Test]
    public void LoadAndTopCopyTheirMatrices()
    {
        var stack = new MatrixStack();
        var m = Matrix4.Translate(1, 2, 3);
        stack.Load(m);
        m[0, 3] = 100;
        Assert.That(stack.Top[0, 3], Is.EqualTo(1f), "changing the loaded matrix afterwards does not change the stack");
        Matrix4 top = stack.Top;
        top[1, 3] = 100;
        Assert.That(stack.Top[1, 3], Is.EqualTo(2f), "Top is a copy");
        stack.LoadIdentity();
        Assert.That(stack.Top.Matrix, Is.EqualTo(new Matrix4().Matrix));
    }

    [Test]
    public void PoppingTheLastMatrixIsAnError()
    {
        var stack = new MatrixStack();
        var ex = Assert.Throws<InvalidOperationException>(stack.Pop);
        Assert.That(ex!.Message, Does.Contain("underflow"));
        Assert.Throws<ArgumentNullException>(() => stack.Load(null!));
        Assert.Throws<ArgumentNullException>(() => stack.Mul(null!));
    }
}
