using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 "Putting it all together", step S1: the book's <c>TexturedPlanes</c> scene with the solid grid only,
/// seen from (-7, 5, -7). No lighting. Each later step of the section is a class of its own that derives from
/// the step before and overrides only what the book changes (S2 <see cref="TexturedPlanesWhiteQuad"/>, S3
/// <see cref="TexturedPlanesTaxi"/>, S4 <see cref="TexturedPlanesWhiteHouses"/>, S5 <see cref="TexturedPlanesHouses"/>,
/// S6 <see cref="TexturedPlanesBlended"/>, S7 <see cref="TexturedPlanesWrongOrder"/>, then
/// <see cref="TexturedPlanesSorted"/>, <see cref="TexturedPlanesMipmapped"/> (1.8.10), <see cref="TexturedPlanesRepeat"/>
/// (1.8.11) and <see cref="TexturedPlanesUI"/> (1.8.12)), so each file reads like the book's listing for its step.
/// </summary>
public class TexturedPlanes : Game
{
    /// <summary>The camera of every step.</summary>
    public static readonly Vector3 CameraPosition = new(-7.0f, 5.0f, -7.0f);
    public static Matrix4 View => Matrix4.LookAt(CameraPosition, new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));

    protected Grid grid = null!;

    public override void Initialize()
    {
        base.Initialize();
        grid = new Grid(true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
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

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(CameraPosition, new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
        RenderWorld();
    }

    /// <summary>Everything in the world; later steps append to it.</summary>
    protected virtual void RenderWorld()
    {
        // The grid writes no depth: the houses (S4) reach 1 unit below the floor and are drawn over it.
        GL.Disable(EnableCap.Texture2D);
        GL.Disable(EnableCap.DepthTest);
        grid.Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Texture2D);
    }
}
