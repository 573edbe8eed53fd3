using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10 Custom Matrices, the storage exercise: the matrix
/// <c>A B C D / E F G H / I J K L / M N O P</c> is stored by our Matrix4 row by row
/// (A B C D E F G H I J K L M N O P) and by OpenGL column by column (A E I M B F J N C G K O D H L P).
/// The scene builds MatrixDemo1's red cube matrix with our Matrix4, copies its 16 elements into GL's
/// order by hand with that rule, and loads the result with GL.MultMatrix: the cube lands at (-2, 1, 3).
/// </summary>
public sealed class MatrixStorage : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    /// <summary>Row-major (ours) to column-major (OpenGL's): element [row, col] goes to col * 4 + row.</summary>
    public static float[] ToColumnMajor(float[] rowMajor)
    {
        var columnMajor = new float[16];
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col)
                columnMajor[col * 4 + row] = rowMajor[row * 4 + col];
        return columnMajor;
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(10.0f, 4.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        Matrix4 model = Matrix4.Translate(new Vector3(-2, 1, 3)) * Matrix4.AngleAxis(45.0f, 1.0f, 0.0f, 0.0f)
                        * Matrix4.Scale(new Vector3(0.5f, 0.5f, 0.5f));
        GL.Color3(1.0f, 0.0f, 0.0f);
        GL.PushMatrix();
        GL.MultMatrix(ToColumnMajor(model.Matrix)); // the translation lands at 12, 13, 14
        DrawCube();
        GL.PopMatrix();
    }
}
