using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C11_AdvancedTopics;

/// <summary>
/// 1.11.7 Outlines, the precise form: the head's edge list (<see cref="EdgeMesh"/>: every edge with the two
/// triangles it joins). Each frame the eye is taken into the model's space; an edge is on the silhouette when
/// one of its triangles faces the eye and the other does not, and those edges are drawn as 4-pixel black lines
/// over the model as it turns. The book tests the triangles against the light's direction: that finds the
/// silhouette the light sees, the one a shadow volume extrudes (1.11.9); an outline is what the viewer sees, so
/// it uses the direction to the eye.
/// </summary>
public class SilhouetteEdges : Game
{
    OBJModel head = null!;
    EdgeMesh edges = null!;
    float time;

    public override void Initialize()
    {
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        // Lighting, as the shadow scenes light their stage: colour material, a dim global ambient and a white
        // diffuse light 0 (placed in Render, after the view).
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.Front, ColorMaterialParameter.AmbientAndDiffuse);
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0.3f, 0.3f, 0.3f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0.0f, 0.0f, 0.0f, 1.0f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 0.8f, 0.8f, 0.8f, 1.0f });
        var mesh = ObjLoader.Load(Path.Combine(AppContext.BaseDirectory, AssetPaths.TestObject));
        head = new OBJModel(mesh);
        edges = new EdgeMesh(mesh.Positions);
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadMatrix(Matrix4.Perspective(60.0f, (float)width / height, 0.1f, 100.0f).OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Update(float dTime) => time += dTime;

    /// <summary>The silhouette seen from the scene's eye at a time, in model space.</summary>
    public static List<(Vector3 A, Vector3 B)> Silhouette(EdgeMesh mesh, float seconds)
    {
        Vector3 eye = Matrix4.MultiplyPoint(Matrix4.Inverse(Outlines.Model(seconds)), Outlines.Eye);
        return mesh.Silhouette(mesh.FacesTowards(new Vector4(eye, 1.0f)))
            .Select(e => (mesh.Vertices[e.A], mesh.Vertices[e.B])).ToList();
    }

    public override void Render()
    {
        GL.LoadMatrix(Outlines.View.OpenGL);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 2.0f, 3.0f, 5.0f, 1.0f });
        GL.MultMatrix(Outlines.Model(time).OpenGL);

        // The model pushed back a little in depth, so lines along its own edges are in front of it.
        GL.Enable(EnableCap.PolygonOffsetFill);
        GL.PolygonOffset(1.0f, 1.0f);
        GL.Color3(0.95f, 0.6f, 0.3f);
        head.Render(true, false);
        GL.Disable(EnableCap.PolygonOffsetFill);

        GL.Disable(EnableCap.Lighting);
        GL.LineWidth(4.0f);
        GL.Color3(0.0f, 0.0f, 0.0f);
        GL.Begin(PrimitiveType.Lines);
        foreach (var (a, b) in Silhouette(edges, time))
        {
            GL.Vertex3(a.X, a.Y, a.Z);
            GL.Vertex3(b.X, b.Y, b.Z);
        }
        GL.End();
        GL.LineWidth(1.0f);
        GL.Enable(EnableCap.Lighting);
    }

    public override void Shutdown() => head.Destroy();
}
