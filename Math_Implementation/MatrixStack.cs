namespace Math_Implementation;

/// <summary>
/// The book's own matrix stack (1.5.10.2), with OpenGL's semantics: it starts with one identity matrix,
/// <see cref="Push"/> duplicates the top, <see cref="Pop"/> discards it, <see cref="Mul"/> post-multiplies
/// (top = top · m, like <c>GL.MultMatrix</c>, <c>GL.Translate</c>, …) and <see cref="Load"/> replaces it.
/// OpenGL no longer sees these multiplications: load <see cref="OpenGL"/> with <c>GL.LoadMatrix</c> before
/// every draw.
/// </summary>
public class MatrixStack
{
    /// <summary>Bottom first; never empty. Holds private copies, so callers can keep changing their matrices.</summary>
    protected List<Matrix4> stack;

    public MatrixStack()
    {
        stack = [new Matrix4()];
    }

    /// <summary>How many matrices are on the stack (1 when nothing is pushed).</summary>
    public int Count => stack.Count;

    /// <summary>A copy of the top matrix.</summary>
    public Matrix4 Top => new(stack[^1]);

    /// <summary>Pushes a deep copy of the top, so that changes after the push can be popped off.</summary>
    public void Push() => stack.Add(new Matrix4(stack[^1]));

    /// <summary>Discards the top. The last matrix cannot be popped (like GL's stack underflow error).</summary>
    public void Pop()
    {
        if (stack.Count == 1)
            throw new InvalidOperationException("MatrixStack.Pop: stack underflow, every Pop needs an earlier Push");
        stack.RemoveAt(stack.Count - 1);
    }

    /// <summary>Replaces the top with a copy of <paramref name="mat"/> (the book types it <c>Matrix</c>).</summary>
    public void Load(Matrix4 mat)
    {
        ArgumentNullException.ThrowIfNull(mat);
        stack[^1] = new Matrix4(mat);
    }

    /// <summary>Replaces the top with the identity.</summary>
    public void LoadIdentity() => stack[^1] = new Matrix4();

    /// <summary>top = top · <paramref name="mat"/>: <paramref name="mat"/> acts on vertices first, as in GL.</summary>
    public void Mul(Matrix4 mat)
    {
        ArgumentNullException.ThrowIfNull(mat);
        stack[^1] = stack[^1] * mat;
    }

    /// <summary>The top in OpenGL's column-major order, for <c>GL.LoadMatrix(stack.OpenGL)</c>.</summary>
    public float[] OpenGL => stack[^1].OpenGL;
}
