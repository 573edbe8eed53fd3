using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.1.7 Example: the coloured cube of 8 shared corners drawn from client-side vertex arrays with
/// one <c>GL.DrawElements</c> call (36 indices, 12 triangles), over the solid grid.
/// </summary>
public class DrawElementsExample : Game
{
    /// <summary>The 8 corners of the 2x2x2 cube (x, y, z).</summary>
    public static readonly float[] CubeVertices =
    [
        -1.0f, -1.0f, 1.0f,  // V1
        1.0f, -1.0f, 1.0f,   // V2
        1.0f, 1.0f, 1.0f,    // V3
        -1.0f, 1.0f, 1.0f,   // V4
        -1.0f, -1.0f, -1.0f, // V5
        1.0f, -1.0f, -1.0f,  // V6
        1.0f, 1.0f, -1.0f,   // V7
        -1.0f, 1.0f, -1.0f,  // V8
    ];

    /// <summary>One colour per corner (r, g, b): red, green, blue, white, twice.</summary>
    public static readonly float[] CubeColors =
    [
        1.0f, 0.0f, 0.0f, // V1 red
        0.0f, 1.0f, 0.0f, // V2 green
        0.0f, 0.0f, 1.0f, // V3 blue
        1.0f, 1.0f, 1.0f, // V4 white
        1.0f, 0.0f, 0.0f, // V5 red
        0.0f, 1.0f, 0.0f, // V6 green
        0.0f, 0.0f, 1.0f, // V7 blue
        1.0f, 1.0f, 1.0f, // V8 white
    ];

    /// <summary>Two counter-clockwise triangles per face, seen from outside. (The book's comments call
    /// these Front, Top, Back, Bottom, Left, Right; the faces really are +Z, +X, -Z, -X, -Y, +Y.)</summary>
    public static readonly uint[] CubeIndices =
    [
        0, 1, 2, 2, 3, 0, // +Z
        1, 5, 6, 6, 2, 1, // +X
        7, 6, 5, 5, 4, 7, // -Z
        4, 0, 3, 3, 7, 4, // -X
        4, 5, 1, 1, 0, 4, // -Y
        3, 2, 6, 6, 7, 3, // +Y
    ];

    float[] cubeVertices = null!;
    float[] cubeColors = null!;
    uint[] cubeIndices = null!;

    public override void Initialize()
    {
        cubeVertices = CubeVertices;
        cubeColors = CubeColors;
        cubeIndices = CubeIndices;
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = (float)width / (float)height;
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override unsafe void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(-7.0f, 5.0f, -7.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);

        GL.EnableClientState(ArrayCap.VertexArray);
        GL.EnableClientState(ArrayCap.ColorArray);

        // GL keeps only the addresses and reads the arrays when DrawElements runs. OpenTK's float[]
        // overloads pin an array just for the duration of the *Pointer call, so the garbage collector
        // could move it before the draw; fixed keeps all three pinned until the draw has returned.
        fixed (float* vertices = cubeVertices)
        fixed (float* colors = cubeColors)
        fixed (uint* indices = cubeIndices)
        {
            GL.VertexPointer(3, VertexPointerType.Float, 0, (IntPtr)vertices);
            GL.ColorPointer(3, ColorPointerType.Float, 0, (IntPtr)colors);
            GL.DrawElements(PrimitiveType.Triangles, cubeIndices.Length, DrawElementsType.UnsignedInt, (IntPtr)indices);
        }

        GL.DisableClientState(ArrayCap.ColorArray);
        GL.DisableClientState(ArrayCap.VertexArray);
    }
}
