using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

/// <summary>
/// 1.4.10 Attributes: the book's <c>RenderModel</c> pushes the polygon and texture attribute groups,
/// may switch to wireframe, draws its triangles and pops, so whatever it changed is restored. The model is
/// drawn twice, wireframe on the left and filled on the right; after each, a plain quad is drawn
/// below it with no state set: both quads are filled, because PopAttrib put the polygon mode back.
/// </summary>
public sealed class Attributes : Game
{
    public readonly record struct Vertex(float x, float y, float z);
    public readonly record struct Triangle(Vertex v1, Vertex v2, Vertex v3);

    List<Triangle> leftModel = [], rightModel = [];

    public override void Initialize()
    {
        leftModel = Hexagon(-0.5f);
        rightModel = Hexagon(0.5f);
    }

    // A small "model": a fan of six triangles around (centreX, 0.35), a hexagon. No matrices yet
    // (they come in 1.5), so each copy has its own vertices.
    static List<Triangle> Hexagon(float centreX)
    {
        var model = new List<Triangle>();
        for (int i = 0; i < 6; ++i)
        {
            double a0 = i * Math.PI / 3.0, a1 = (i + 1) * Math.PI / 3.0;
            model.Add(new Triangle(
                new Vertex(centreX, 0.35f, 0.0f),
                new Vertex(centreX + 0.3f * (float)Math.Cos(a0), 0.35f + 0.4f * (float)Math.Sin(a0), 0.0f),
                new Vertex(centreX + 0.3f * (float)Math.Cos(a1), 0.35f + 0.4f * (float)Math.Sin(a1), 0.0f)));
        }
        return model;
    }

    public override void Render()
    {
        foreach (var (centreX, model, wireframe) in new[] { (-0.5f, leftModel, true), (0.5f, rightModel, false) })
        {
            RenderModel(model, renderWireframe: wireframe);

            // Drawn with whatever state RenderModel left behind: filled, since it popped its changes.
            GL.Begin(PrimitiveType.Quads);
            GL.Vertex3(centreX - 0.25f, -0.75f, 0.0f);
            GL.Vertex3(centreX + 0.25f, -0.75f, 0.0f);
            GL.Vertex3(centreX + 0.25f, -0.35f, 0.0f);
            GL.Vertex3(centreX - 0.25f, -0.35f, 0.0f);
            GL.End();
        }
    }

    static void RenderModel(List<Triangle> triangles, bool renderWireframe)
    {
        // This model might be rendered in wireframe, or without textures, depending on a variable:
        // save the polygon and texture state first.
        GL.PushAttrib(AttribMask.PolygonBit | AttribMask.TextureBit);
        if (renderWireframe)
            GL.PolygonMode(MaterialFace.FrontAndBack, PolygonMode.Line);
        DoTexturing(); // This function might change texturing paramaters!

        GL.Begin(PrimitiveType.Triangles);
        foreach (Triangle t in triangles)
        {
            GL.Vertex3(t.v1.x, t.v1.y, t.v1.z);
            GL.Vertex3(t.v2.x, t.v2.y, t.v2.z);
            GL.Vertex3(t.v3.x, t.v3.y, t.v3.z);
        }
        GL.End();
        GL.PopAttrib(); // polygon mode and texturing are as they were before
    }

    // The model has no texture: texturing is switched off, a texture-group state the Pop restores.
    static void DoTexturing() => GL.Disable(EnableCap.Texture2D);
}
