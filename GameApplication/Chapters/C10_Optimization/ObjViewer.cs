using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// Any OBJ file, through the <see cref="MeshManager"/> (1.10.4.3): lit like the test scene, centred,
/// drawn from both sides, with the camera orbiting at a distance that fits the mesh's bounding box. Left and right arrows
/// turn it, up and down raise and lower the camera. <c>mesh</c>, when given, is the file already read (the view
/// command reads it first to report a broken file before any window opens, and reads it only once).
/// </summary>
public class ObjViewer(string path, ObjMesh? mesh = null) : Game
{
    int handle = -1;
    Vector3 centre;
    float radius = 1.0f;
    float orbit = 0.0f, elevation = 25.0f;

    public override void Initialize()
    {
        MeshManager.Instance.Initialize();
        handle = MeshManager.Instance.LoadModel(path, mesh);
        var model = MeshManager.Instance.GetModel(handle);

        // Any file: no back-face culling (its winding may be either way round), both sides lit, and
        // without normals no lighting at all (it would shade every face alike).
        GL.Enable(EnableCap.DepthTest);
        if (model.HasNormals)
        {
            GL.Enable(EnableCap.Lighting);
            GL.Enable(EnableCap.Light0);
            GL.LightModel(LightModelParameter.LightModelTwoSide, 1);
        }
        centre = (model.BoundsMin + model.BoundsMax) * 0.5f;
        radius = MathF.Max((model.BoundsMax - model.BoundsMin).Length * 0.5f, 1e-3f);

        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0.0f, 0.5f, 0.5f, 0.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 1.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.0f, 1.0f, 0.0f, 1.0f });
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        // Near and far follow the mesh's size so that tiny and huge meshes both show.
        Matrix4 perspective = Matrix4.Perspective(60.0f, (float)width / height, radius * 0.01f, radius * 100.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime)
    {
        orbit += 30.0f * dTime;
        if (Input.KeyDown(Key.Left)) orbit -= 90.0f * dTime;
        if (Input.KeyDown(Key.Right)) orbit += 90.0f * dTime;
        if (Input.KeyDown(Key.Up)) elevation = MathF.Min(elevation + 60.0f * dTime, 89.0f);
        if (Input.KeyDown(Key.Down)) elevation = MathF.Max(elevation - 60.0f * dTime, -89.0f);
    }

    public override void Render()
    {
        // 2.5 bounding radii away: the whole box fits in a 60° view.
        float distance = radius * 2.5f, o = orbit * MathF.PI / 180, e = elevation * MathF.PI / 180;
        var eye = centre + new Vector3(-MathF.Sin(o) * MathF.Cos(e), MathF.Sin(e), -MathF.Cos(o) * MathF.Cos(e)) * distance;
        Matrix4 lookAt = Matrix4.LookAt(eye, centre, new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Color3(0.2f, 0.8f, 0.2f); // shows only when unlit
        MeshManager.Instance.GetModel(handle).Render(true, false);
    }

    public override void Shutdown()
    {
        MeshManager.Instance.UnloadModel(handle);
        MeshManager.Instance.Shutdown();
    }
}
