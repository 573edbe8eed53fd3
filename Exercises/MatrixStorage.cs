using GameFramework;
using GameFramework.Exercises;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>matrix-storage</c> (book 1.5.10 Custom Matrices):
/// Write out how the matrix A B C D / E F G H / I J K L / M N O P is stored by our Matrix4 and by
/// OpenGL. Then prove it: build the red cube's model matrix with Matrix4 (translate (-2, 1, 3),
/// rotate 45 degrees about X, scale 0.5), copy its 16 elements into OpenGL's order by your rule and
/// give them to GL.MultMatrix; draw the cube with DrawCube under the perspective camera below.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check matrix-storage</c> (see docs/exercises.md).
/// </summary>
[Exercise("matrix-storage")]
public class MatrixStorageExercise : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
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
        // Your Matrix4, your copy into OpenGL's order, GL.MultMatrix and the red cube here.
    }
}
