using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace Tests.Chapter05;

/// <summary>GL's current matrices read back as our Matrix4, for the 1.5 fixtures that compare GL's helpers with ours (no tests here).</summary>
public static class GLMatrices
{
    public static Matrix4 Read(GetPName which)
    {
        var columnMajor = new float[16];
        GL.GetFloat(which, columnMajor);
        return Matrix4.FromOpenGL(columnMajor);
    }

    public static void AssertClose(Matrix4 actual, Matrix4 expected, float tolerance, string what)
    {
        for (int i = 0; i < 16; i++)
            Assert.That(actual.Matrix[i], Is.EqualTo(expected.Matrix[i]).Within(tolerance), $"{what} [{i / 4},{i % 4}]");
    }
}
