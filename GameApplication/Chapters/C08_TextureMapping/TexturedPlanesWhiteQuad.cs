using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S2: appended to Render, two white triangles on the plane x = 1 (y 0..4, z -2..2), wound to face
/// the camera so they survive back-face culling. Texturing is on but nothing is bound, so the quad is white.
/// </summary>
public class TexturedPlanesWhiteQuad : TexturedPlanes
{
    protected override void RenderWorld()
    {
        base.RenderWorld();
        RenderTaxiPlane();
    }

    /// <summary>The quad the taxi goes on in S3.</summary>
    protected virtual void RenderTaxiPlane()
    {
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
