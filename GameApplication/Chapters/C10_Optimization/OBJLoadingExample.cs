using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// 1.10.3.2 Test it: the stand-in for the book's monkey, loaded from <c>Assets/Meshes/test_object.obj</c>
/// into one vertex buffer and lit green by a directional light, while the camera orbits it at 30° a
/// second, 25° above the grid and 10 units away.
/// </summary>
public class OBJLoadingExample : Game
{
    OBJModel model = null!;
    // X: orbit angle in degrees, Y: elevation in degrees, Z: distance.
    protected Vector3 cameraAngle = new Vector3(0.0f, -25.0f, 10.0f);
    protected float rads = (float)(Math.PI / 180.0f);

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);

        model = new OBJModel(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));

        // Set while the modelview matrix is the identity: a direction in eye space, up and behind the viewer.
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 1.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.0f, 1.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Specular, new float[] { 1.0f, 1.0f, 1.0f, 1.0f });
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
    }

    public override void Update(float dTime)
    {
        cameraAngle.X += 30.0f * dTime;
    }

    public override void Render()
    {
        Vector3 eyePos = new Vector3();
        eyePos.X = cameraAngle.Z * -(float)Math.Sin(cameraAngle.X * rads) * (float)Math.Cos(cameraAngle.Y * rads);
        eyePos.Y = cameraAngle.Z * -(float)Math.Sin(cameraAngle.Y * rads);
        eyePos.Z = -cameraAngle.Z * (float)Math.Cos(cameraAngle.X * rads) * (float)Math.Cos(cameraAngle.Y * rads);

        Matrix4 lookAt = Matrix4.LookAt(eyePos, new Vector3(0.0f, 0.0f, 0.0f), new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Disable(EnableCap.Lighting);
        GL.Disable(EnableCap.DepthTest);
        new Grid(true).Render();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);

        GL.Color3(1.0f, 1.0f, 1.0f);
        model.Render(true, false);
    }

    public override void Shutdown()
    {
        model.Destroy();
    }
}
