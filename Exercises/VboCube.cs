using GameFramework;
using GameFramework.Exercises;
using OpenTK.Graphics.OpenGL;

namespace MyExercises;

/// <summary>
/// Starter for the exercise <c>vbo-cube</c> (book 1.10.2.6 VBO Practice, On Your Own):
/// Convert the vertex-array cube (DrawElementsExample) to a vertex buffer and an index buffer
/// (GL.GenBuffers, BindBuffer, BufferData) drawn with byte offsets; delete the buffers in Shutdown.
/// Check it against the reference with
/// <c>dotnet run --project GameApplication -- check vbo-cube</c> (see docs/exercises.md).
/// </summary>
[Exercise("vbo-cube")]
public class VboCubeExercise : Game
{
    public override void Initialize()
    {
    }

    public override void Render()
    {
        // Your drawing here. The host has cleared the screen to CadetBlue and reset the matrices.
    }
}
