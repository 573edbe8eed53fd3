using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C10_Optimization;

/// <summary>
/// Any OBJ file, through the <see cref="MeshManager"/> (1.10.4.3): lit like the test scene, centred,
/// drawn from both sides, with the camera orbiting at a distance that fits the mesh's bounding box, starting in front
/// of the model (on its +Z side, where exporters put a model's face; the test scene starts behind it, as the book's
/// does). Left and right arrows turn it, up and down raise and lower the camera. <c>mesh</c>, when given, is the file
/// already read (the view command reads it first to report a broken file before any window opens, and reads it only
/// once).
/// </summary>
/// <remarks>
/// A file without normals gets them here, smoothed by angle (<see cref="MeshNormals.Smooth"/>), so that its faces
/// differ in shade and the shape shows, not a one-colour silhouette. The viewer's job is to show any file readably;
/// the book's loader (<see cref="OBJModel"/>, and <c>OBJLoadingExample</c> with it) draws what the file says.
/// </remarks>
public class ObjViewer(string path, ObjMesh? mesh = null) : Game
{
    int handle = -1;
    Vector3 centre;
    float radius = 1.0f;
    float orbit = 0.0f, elevation = 25.0f;

    public override void Initialize()
    {
        var shown = mesh ?? ObjLoader.Load(MeshManager.ResolvePath(path));
        if (!shown.HasNormals) shown = shown with { Normals = MeshNormals.Smooth(shown.Positions) };
        MeshManager.Instance.Initialize();
        handle = MeshManager.Instance.LoadModel(path, shown);
        var model = MeshManager.Instance.GetModel(handle);

        // Any file: no back-face culling (its winding may be either way round) and both sides lit (the
        // side facing away from its normals gets them reversed).
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.LightModel(LightModelParameter.LightModelTwoSide, 1);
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
        // 2.5 bounding radii away: the whole box fits in a 60° view. Orbit 0 is on the +Z side, looking at the model's front.
        float distance = radius * 2.5f, o = orbit * MathF.PI / 180, e = elevation * MathF.PI / 180;
        var eye = centre + new Vector3(MathF.Sin(o) * MathF.Cos(e), MathF.Sin(e), MathF.Cos(o) * MathF.Cos(e)) * distance;
        Matrix4 lookAt = Matrix4.LookAt(eye, centre, new Vector3(0.0f, 1.0f, 0.0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        MeshManager.Instance.GetModel(handle).Render(true, false);
    }

    public override void Shutdown()
    {
        MeshManager.Instance.UnloadModel(handle);
        MeshManager.Instance.Shutdown();
    }
}
