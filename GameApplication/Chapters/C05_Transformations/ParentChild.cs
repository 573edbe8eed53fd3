using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.9.1 Parent Child: the book's pseudo-code hierarchy made real, plus its "On your own" earth and moon.
/// The sun is the parent; Mars is pushed inside the sun's frame, Phobos and Deimos inside Mars's; the
/// earth and its moon likewise. A child multiplies its transform while the parent's matrix is still on
/// the stack, so it is placed relative to its parent. Each body's own scale sits in a Push of its own, so
/// a parent's size does not scale its children's distances (the book's pseudo-code scales first, and
/// has a stray PushMatrix where Deimos's PopMatrix belongs).
/// </summary>
public sealed class ParentChild : MatrixScene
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
        LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.PushMatrix(); // sun
        GL.Translate(0.0f, 2.0f, 0.0f);
        Body(1.0f, 1.0f, 1.0f, 0.0f, 3);

        GL.PushMatrix(); // mars, relative to the sun
        GL.Rotate(30.0f, 0.0f, 1.0f, 0.0f);
        GL.Translate(6.0f, 0.0f, 0.0f);
        Body(0.5f, 0.8f, 0.2f, 0.1f, 1);
        {
            GL.PushMatrix(); // phobos, relative to mars
            GL.Rotate(-15.0f, 0.0f, 1.0f, 0.0f); // beside Mars as the camera sees it, not hidden behind
            GL.Translate(1.0f, 0.0f, 0.0f);
            Body(0.15f, 0.7f, 0.7f, 0.7f, 1);
            GL.PopMatrix();

            GL.PushMatrix(); // deimos, relative to mars
            GL.Rotate(250.0f, 0.0f, 1.0f, 0.0f);
            GL.Translate(1.5f, 0.0f, 0.0f);
            Body(0.12f, 1.0f, 1.0f, 1.0f, 1);
            GL.PopMatrix();
        }
        GL.PopMatrix(); // mars

        GL.PushMatrix(); // earth, relative to the sun
        GL.Rotate(200.0f, 0.0f, 1.0f, 0.0f);
        GL.Translate(3.5f, 0.0f, 0.0f);
        Body(0.45f, 0.0f, 0.3f, 1.0f, 1);
        {
            GL.PushMatrix(); // the moon, relative to the earth
            GL.Rotate(60.0f, 0.0f, 1.0f, 0.0f);
            GL.Translate(1.0f, 0.0f, 0.0f);
            Body(0.15f, 0.8f, 0.8f, 0.8f, 1);
            GL.PopMatrix();
        }
        GL.PopMatrix(); // earth

        GL.PopMatrix(); // sun
    }

    static void Body(float size, float r, float g, float b, int ndiv)
    {
        GL.PushMatrix();
        GL.Scale(size, size, size);
        GL.Color3(r, g, b);
        Primitives.DrawSphere(ndiv);
        GL.PopMatrix();
    }
}
