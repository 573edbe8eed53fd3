using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// The two matrices every lit demo of 1.6 loads: the book's <c>Matrix4.Perspective(60, aspect, 0.01, 1000)</c>
/// and <c>Matrix4.LookAt(eye, target, up)</c> followed by <c>GL.LoadMatrix</c>. Built here with OpenTK's
/// matrix type, which already has OpenGL's memory layout, so no transpose is needed.
/// </summary>
public static class View
{
    /// <summary>Selects the projection matrix, loads a perspective with a vertical field of view in degrees,
    /// and leaves the modelview matrix selected.</summary>
    public static void LoadPerspective(float fovDegrees, float aspect, float zNear, float zFar)
    {
        var perspective = OpenTK.Matrix4.CreatePerspectiveFieldOfView(fovDegrees * MathF.PI / 180.0f, aspect, zNear, zFar);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(ref perspective);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    /// <summary>Replaces the modelview matrix with the view of a camera at <paramref name="eye"/> looking at
    /// <paramref name="target"/>.</summary>
    public static void LoadLookAt((float X, float Y, float Z) eye, (float X, float Y, float Z) target, (float X, float Y, float Z) up)
    {
        var lookAt = LookAt(eye, target, up);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadMatrix(ref lookAt);
    }

    /// <summary>Multiplies the view onto the current modelview matrix (the book's <c>GL.MultMatrix(lookAt.OpenGL)</c>).</summary>
    public static void MultLookAt((float X, float Y, float Z) eye, (float X, float Y, float Z) target, (float X, float Y, float Z) up)
    {
        var lookAt = LookAt(eye, target, up);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.MultMatrix(ref lookAt);
    }

    static OpenTK.Matrix4 LookAt((float X, float Y, float Z) eye, (float X, float Y, float Z) target, (float X, float Y, float Z) up) =>
        OpenTK.Matrix4.LookAt(new OpenTK.Vector3(eye.X, eye.Y, eye.Z), new OpenTK.Vector3(target.X, target.Y, target.Z),
            new OpenTK.Vector3(up.X, up.Y, up.Z));

    /// <summary>The orbit camera of 1.6.5: <c>distance</c> from the origin, <c>angleX</c> degrees around Y
    /// (0 looks from -Z toward +Z), <c>angleY</c> degrees of pitch (negative is above the floor).</summary>
    public static (float X, float Y, float Z) OrbitEye(float angleX, float angleY, float distance)
    {
        float ax = angleX * MathF.PI / 180.0f, ay = angleY * MathF.PI / 180.0f;
        return (distance * -MathF.Sin(ax) * MathF.Cos(ay), distance * -MathF.Sin(ay), -distance * MathF.Cos(ax) * MathF.Cos(ay));
    }
}
