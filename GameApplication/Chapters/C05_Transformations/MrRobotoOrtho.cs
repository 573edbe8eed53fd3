using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.1 Projection and LookAt, the Ortho test: Mr.Roboto with his projection replaced by
/// <c>GL.Ortho(-25·aspect, 25·aspect, -25, 25, -25, 25)</c>. A small robot with no foreshortening; the
/// grid's far corner falls outside the ±25 depth range and is clipped.
/// </summary>
public sealed class MrRobotoOrtho : MrRoboto
{
    protected override void SetProjection()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        float aspect = (float)Width / (float)Height;
        GL.Ortho(-25.0f * aspect, 25.0f * aspect, -25.0f, 25.0f, -25.0f, 25.0f);
    }
}
