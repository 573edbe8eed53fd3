using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// The two matrices every lit demo of 1.6 loads, built with the book's own maths: the projection
/// <c>Matrix4.Perspective(60, aspect, 0.01, 1000)</c> and the view <c>Matrix4.LookAt(eye, target, up)</c>,
/// each handed to GL in its column-major order.
/// </summary>
public static class View
{
    /// <summary>Selects the projection matrix, loads a perspective with a vertical field of view in degrees,
    /// and leaves the modelview matrix selected.</summary>
    public static void LoadPerspective(float fov, float aspect, float zNear, float zFar)
    {
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(fov, aspect, zNear, zFar);
        GL.LoadMatrix(perspective.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    /// <summary>Replaces the modelview matrix with the view of a camera at <paramref name="eye"/> looking at
    /// <paramref name="target"/>.</summary>
    public static void LoadLookAt(Vector3 eye, Vector3 target, Vector3 up)
    {
        Matrix4 lookAt = Matrix4.LookAt(eye, target, up);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
    }

    /// <summary>Multiplies the view onto the current modelview matrix (the book's <c>GL.MultMatrix(lookAt.OpenGL)</c>).</summary>
    public static void MultLookAt(Vector3 eye, Vector3 target, Vector3 up)
    {
        Matrix4 lookAt = Matrix4.LookAt(eye, target, up);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.MultMatrix(lookAt.OpenGL);
    }

    /// <summary>The orbit camera of 1.6.5: <c>distance</c> from the origin, <c>angleX</c> degrees around Y
    /// (0 looks from -Z toward +Z), <c>angleY</c> degrees of pitch (negative is above the floor).</summary>
    public static Vector3 OrbitEye(float angleX, float angleY, float distance)
    {
        float ax = angleX * MathF.PI / 180.0f, ay = angleY * MathF.PI / 180.0f;
        return new Vector3(distance * -MathF.Sin(ax) * MathF.Cos(ay), distance * -MathF.Sin(ay), -distance * MathF.Cos(ax) * MathF.Cos(ay));
    }
}
