using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// The scaffold the book's 1.5 exercises start from (its SimpleScene template, filled in): depth test,
/// a 60° perspective, the camera at (10, 5, 15) looking at the origin (<see cref="SetView"/>), and the grid. A starter overrides
/// <see cref="RenderScene"/> (and <c>Update</c>, animating with dTime only, never a clock).
/// </summary>
public abstract class GridScaffold : MatrixScene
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
        SetView();
        grid.Render();
        RenderScene();
    }

    /// <summary>
    /// The camera: the book's, at (10, 5, 15) looking at the origin. A starter whose reference is seen from elsewhere
    /// (mr-roboto-elbow, from the robot's side) overrides it with that camera.
    /// </summary>
    protected virtual void SetView() => LookAt(10.0f, 5.0f, 15.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);

    /// <summary>Draw the exercise's scene here, with the view already on the modelview matrix.</summary>
    protected virtual void RenderScene() { }
}

/// <summary>
/// <see cref="GridScaffold"/> with the companion's own matrices (1.5.10): the projection from
/// <c>Matrix4.Perspective</c>, the view from <c>Matrix4.LookAt</c> loaded as the bottom of a
/// <see cref="MatrixStack"/> that <see cref="RenderScene"/> pushes, multiplies and pops.
/// </summary>
public abstract class CustomGridScaffold : MatrixScene
{
    Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid();
        GL.Enable(EnableCap.DepthTest);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(60.0f, (float)width / (float)height, 0.01f, 1000.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        var stack = new MatrixStack();
        stack.Load(Matrix4.LookAt(new Vector3(10.0f, 5.0f, 15.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f)));
        GL.LoadMatrix(stack.OpenGL);
        grid.Render();
        RenderScene(stack);
    }

    /// <summary>Draw here: stack.Push(), stack.Mul(...), GL.LoadMatrix(stack.OpenGL), draw, stack.Pop().</summary>
    protected virtual void RenderScene(MatrixStack stack) { }
}
