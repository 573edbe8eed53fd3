using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.1 Projection and LookAt: the Ortho test again, with our own <c>Matrix4.Ortho</c> loaded in place
/// of <c>GL.Ortho</c>. Our matrix is stored row by row, GL wants columns: transpose before loading.
/// "The two screens should look the same" as <see cref="MrRobotoOrtho"/>.
/// </summary>
public sealed class MrRobotoOrthoCustom : MrRoboto
{
    protected override void SetProjection()
    {
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = (float)Width / (float)Height;
        Matrix4 ortho = Matrix4.Ortho(-25.0f * aspect, 25.0f * aspect, -25.0f, 25.0f, -25.0f, 25.0f);
        GL.LoadMatrix(Matrix4.Transpose(ortho).Matrix);
    }
}
