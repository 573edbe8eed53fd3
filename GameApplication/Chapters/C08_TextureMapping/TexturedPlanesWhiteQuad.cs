using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S2: S1 with, appended to Render, two white triangles on the plane x = 1 (y 0..4, z -2..2), wound to face
/// the camera so they survive back-face culling. Texturing is on but nothing is bound, so the quad is white. Each step of the section is a scene of its own written out in full, from Game, so its file reads like the book's listing for that step.
/// </summary>
public sealed class TexturedPlanesWhiteQuad : Game
{
    Grid grid = null!;

    public override void Initialize()
    {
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
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(-7.0f, 5.0f, -7.0f), new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        // The grid writes no depth: the houses (S4) reach 1 unit below the floor and are drawn over it.
        GL.Disable(EnableCap.Texture2D);
        GL.Disable(EnableCap.DepthTest);
        grid.Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Texture2D);

        // The quad the taxi goes on in S3, wound to face the camera. Texturing is on but nothing is bound: white.
        GL.Color3(1f, 1f, 1f);
        GL.Begin(PrimitiveType.Triangles);
        GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.Vertex3(1f, 4f, -2f);  // Top Left
        GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.Vertex3(1f, 4f, 2f);   // Top Right
        GL.Vertex3(1f, 0f, -2f);  // Bottom Left
        GL.Vertex3(1f, 0f, 2f);   // Bottom Right
        GL.End();
    }
}
