using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.10.1 Projection and LookAt with our own matrices: Mr.Roboto's Perspective helper builds
/// <c>Matrix4.Frustum</c> instead of calling GL.Frustum, and the LookAt helper call is replaced by
/// <c>Matrix4.LookAt</c>; both are multiplied onto GL's stacks with <c>GL.MultMatrix</c>. The model
/// transforms stay GL calls. The picture equals <see cref="MrRoboto"/>'s.
/// </summary>
public sealed class MrRobotoLookAtCustom : MrRoboto
{
    protected override void SetProjection()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        Perspective(60.0f, (float)Width / (float)Height, 0.01f, 1000.0f);
    }

    // The book's Perspective, with our Frustum in place of GL.Frustum.
    static new void Perspective(float fov, float aspectRatio, float zNear, float zFar)
    {
        float yMax = zNear * (float)Math.Tan(fov * (Math.PI / 360.0f));
        float xMax = yMax * aspectRatio;
        // GL.Frustum(-xMax, xMax, -yMax, yMax, zNear, zFar);
        Matrix4 frustum = Matrix4.Frustum(-xMax, xMax, -yMax, yMax, zNear, zFar);
        GL.MultMatrix(Matrix4.Transpose(frustum).Matrix);
    }

    protected override void SetView()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        // LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(10.0f, 5.0f, 15.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.MultMatrix(Matrix4.Transpose(lookAt).Matrix);
    }
}
