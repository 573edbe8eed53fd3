using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.4.4 Sample Usage: two <see cref="TexturedModel"/>s of the same textured cube (<c>Assets/Meshes/cube.obj</c>,
/// quads in <c>v/vt/vn</c> form) with the taxi picture, side by side over the grid and turning. The
/// managers load the mesh and the texture once and count two references to each.
/// </summary>
public class TexturedModelExample : Game
{
    TexturedModel left = null!;
    TexturedModel right = null!;
    float angle = 0f;

    public TexturedModel Left => left;
    public TexturedModel Right => right;

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        TextureManager.Instance.Initialize();
        MeshManager.Instance.Initialize();
        left = new TexturedModel("Assets/Meshes/cube.obj", "Assets/crazy_taxi.png");
        right = new TexturedModel("Assets/Meshes/cube.obj", "Assets/crazy_taxi.png");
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

    public override void Update(float dTime)
    {
        angle += 45.0f * dTime;
    }

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(0.0f, 4.0f, 8.0f), new Vector3(0.0f, 0.5f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);

        GL.Enable(EnableCap.Texture2D);
        GL.Color3(1.0f, 1.0f, 1.0f);
        GL.PushMatrix();
        GL.Translate(-2.0f, 1.0f, 0.0f);
        GL.Rotate(angle, 0.0f, 1.0f, 0.0f);
        left.Render();
        GL.PopMatrix();
        GL.PushMatrix();
        GL.Translate(2.0f, 1.0f, 0.0f);
        GL.Rotate(-angle, 0.0f, 1.0f, 0.0f);
        right.Render();
        GL.PopMatrix();
        GL.Disable(EnableCap.Texture2D);
    }

    public override void Shutdown()
    {
        left.Shutdown();
        right.Shutdown();
        MeshManager.Instance.Shutdown();
        TextureManager.Instance.Shutdown();
    }
}
