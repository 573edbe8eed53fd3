using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.4.4 Sample Usage: a mesh and a texture that belong together, both held through their managers by
/// handle, so any number of these share one vertex buffer and one GL texture.
/// </summary>
public class TexturedModel
{
    protected int objHandle = -1;
    protected int texHandle = -1;

    public TexturedModel(string obj, string texture)
    {
        texHandle = TextureManager.Instance.LoadTexture(texture);
        objHandle = MeshManager.Instance.LoadModel(obj);
    }

    public int MeshHandle => objHandle;
    public int TextureHandle => texHandle;

    public void Shutdown()
    {
        TextureManager.Instance.UnloadTexture(texHandle);
        MeshManager.Instance.UnloadModel(objHandle);
        texHandle = -1;
        objHandle = -1;
    }

    /// <summary>Draws with normals and texture coordinates; the caller enables <c>Texture2D</c>.</summary>
    public void Render()
    {
        int texture = TextureManager.Instance.GetGLHandle(texHandle);
        OBJModel model = MeshManager.Instance.GetModel(objHandle);
        GL.BindTexture(TextureTarget.Texture2D, texture);
        model.Render();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }
}
