using OpenTK.Graphics.OpenGL;
using OpenTK.Input;
using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.7 Projections, the shape of an orthographic box: <c>GL.Ortho(-10, 10, -10, 10, -100, 100)</c> maps a
/// square onto the window, so in a window wider than tall everything is stretched sideways. Multiplying
/// left and right by the aspect ratio (width / height) keeps a unit a unit in both directions. The
/// grid and a cube at the origin, seen from (0.5, 0.5, 0.5); A switches the aspect correction off and on.
/// </summary>
public sealed class OrthoAspect : MatrixScene
{
    Grid grid = null!;
    bool useAspect = true;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Update(float dTime)
    {
        if (Input.KeyPressed(Key.A)) useAspect = !useAspect;
    }

    public override void Render()
    {
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        if (useAspect)
        {
            float aspect = (float)Width / (float)Height;
            GL.Ortho(-10f * aspect, 10f * aspect, -10f, 10f, -100f, 100f);
        }
        else
        {
            GL.Ortho(-10f, 10f, -10f, 10f, -100f, 100f);
        }

        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        LookAt(0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);
        grid.Render();

        GL.Color3(1.0f, 0.0f, 0.0f);
        DrawCube();
    }
}
