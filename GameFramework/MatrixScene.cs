using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// The helpers the book copies into every scene of 1.5: <c>LookAt</c> (gluLookAt with GL calls),
/// <c>Perspective</c> (gluPerspective on top of GL.Frustum) and <c>DrawCube</c>. One copy here, in the
/// student's library, for the chapter's scenes and the 1.5 exercise starters; MrRoboto, which the book writes out
/// whole, carries its own.
/// </summary>
public abstract class MatrixScene : Game
{
    /// <summary>
    /// Multiplies the current matrix by a view matrix: camera at eye, looking at target, with up roughly
    /// up. Rows of the rotation are side, up and -forward; then the world is moved by -eye.
    /// The book's gist re-normalises up with <c>s[0]*u[0] + u[1]*u[1] + u[2]*u[2]</c>, which stretches
    /// the picture vertically; up is already unit length, so it is not re-normalised here (see errata).
    /// </summary>
    protected static void LookAt(float eyeX, float eyeY, float eyeZ, float targetX, float targetY, float targetZ,
        float upX, float upY, float upZ)
    {
        float len = (float)Math.Sqrt(upX * upX + upY * upY + upZ * upZ);
        upX /= len; upY /= len; upZ /= len;

        float[] f = [targetX - eyeX, targetY - eyeY, targetZ - eyeZ];
        len = (float)Math.Sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        f[0] /= len; f[1] /= len; f[2] /= len;

        // side = forward x up
        float[] s = [f[1] * upZ - f[2] * upY, f[2] * upX - f[0] * upZ, f[0] * upY - f[1] * upX];
        len = (float)Math.Sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        s[0] /= len; s[1] /= len; s[2] /= len;

        // up = side x forward, unit length because side and forward are unit and perpendicular
        float[] u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]];

        float[] result =
        [
            s[0], u[0], -f[0], 0.0f,
            s[1], u[1], -f[1], 0.0f,
            s[2], u[2], -f[2], 0.0f,
            0.0f, 0.0f, 0.0f, 1.0f,
        ];
        GL.MultMatrix(result);
        GL.Translate(-eyeX, -eyeY, -eyeZ);
    }

    /// <summary>
    /// Multiplies the current matrix by a symmetric perspective frustum: <paramref name="fov"/> is the full
    /// vertical field of view in degrees, <paramref name="aspectRatio"/> width / height.
    /// </summary>
    public static void Perspective(float fov, float aspectRatio, float znear, float zfar)
    {
        float ymax = znear * (float)Math.Tan(fov * Math.PI / 360.0f);
        float xmax = ymax * aspectRatio;
        GL.Frustum(-xmax, xmax, -ymax, ymax, znear, zfar);
    }

    /// <summary>A cube from -1 to 1 on every axis, as 12 triangles counter-clockwise seen from outside.</summary>
    public static void DrawCube()
    {
        GL.Begin(PrimitiveType.Triangles);
        foreach (var (x, y, z) in CubeVertices) GL.Vertex3(x, y, z);
        GL.End();
    }

    static readonly (float X, float Y, float Z)[] CubeVertices =
    [
        (-1, -1, -1), (-1, -1, 1), (-1, 1, 1),
        (1, 1, -1), (-1, -1, -1), (-1, 1, -1),
        (1, -1, 1), (-1, -1, -1), (1, -1, -1),
        (1, 1, -1), (1, -1, -1), (-1, -1, -1),
        (-1, -1, -1), (-1, 1, 1), (-1, 1, -1),
        (1, -1, 1), (-1, -1, 1), (-1, -1, -1),
        (-1, 1, 1), (-1, -1, 1), (1, -1, 1),
        (1, 1, 1), (1, -1, -1), (1, 1, -1),
        (1, -1, -1), (1, 1, 1), (1, -1, 1),
        (1, 1, 1), (1, 1, -1), (-1, 1, -1),
        (1, 1, 1), (-1, 1, -1), (-1, 1, 1),
        (1, 1, 1), (-1, 1, 1), (1, -1, 1),
    ];

    /// <summary>Width / height of the drawable area, as floats ("Don't forget to cast these to floats!").</summary>
    protected float Aspect => (float)Width / (float)Height;
}
