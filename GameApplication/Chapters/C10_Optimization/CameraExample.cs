using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.5 Implementing a camera: the OBJ test scene with the orbit replaced by a free-look camera
/// (<see cref="Camera.Move3DCamera"/>): it starts 10 units back on +Z at eye level with the grid,
/// looking at the head; W/S move along the view, A/D sideways, a left-drag turns.
/// </summary>
public class CameraExample : Game
{
    protected OBJModel model = null!;
    protected Camera camera = new Camera();
    protected Matrix4 viewMatrix = new Matrix4();

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);

        model = new OBJModel(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));

        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 1.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.0f, 1.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Specular, new float[] { 1.0f, 1.0f, 1.0f, 1.0f });

        // The mouse where it is now is the start of the first drag; the first view needs no input.
        viewMatrix = camera.Initialize(Input);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        float aspect = (float)width / (float)height;
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        camera.SetAspect(aspect);
    }

    public override void Update(float dTime)
    {
        viewMatrix = camera.Move3DCamera(Input, dTime);
    }

    public override void Render()
    {
        GL.LoadMatrix(Matrix4.Transpose(viewMatrix).Matrix);

        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);

        RenderModels();
    }

    protected virtual void RenderModels()
    {
        GL.Color3(1.0f, 1.0f, 1.0f);
        model.Render(true, false);
    }

    public override void Shutdown()
    {
        model.Destroy();
    }
}
