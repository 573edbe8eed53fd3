using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// An aside to 1.6.5.1 on the book's screenshots: the test scene's torus twice, under the red light of Independently
/// Lit Objects' screenshot (a world direction from below and the camera's side). On the left (+X, the screen's left
/// from this still camera) <c>Primitives.Torus()</c> with the true tube normals; on the right the same triangles with
/// each normal pointing away from the torus's centre, which is how the torus of every multi-light screenshot in the
/// book is lit: dark along the top of the ring, bright along the bottom. The true normals light the underside of the
/// tube all round the ring instead, the inside of its top as well as the outside of its bottom.
/// </summary>
public sealed class TorusNormals : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        float[] red = [1f, 0f, 0f, 1f];
        GL.Light(LightName.Light0, LightParameter.Ambient, red);
        GL.Light(LightName.Light0, LightParameter.Diffuse, red);
        GL.Light(LightName.Light0, LightParameter.Specular, new float[] { 1f, 1f, 1f, 1f });
    }

    public override void Update(float dTime)
    {
        // A still camera, as in the screenshot.
    }

    public override void Render()
    {
        LoadCamera();
        // Set after the view: a world direction, 45° up from below on the camera's side.
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0f, -1f, -1f, 0f });
        GL.Disable(EnableCap.Lighting);
        grid.Render();
        GL.Enable(EnableCap.Lighting);

        // The true tube normals: from the middle of the tube out through the surface.
        GL.PushMatrix();
        GL.Translate(1.3f, 2.5f, -2f);
        Primitives.Torus(0.2f, 0.8f, 6, 12);
        GL.PopMatrix();

        // The same triangles, each normal the direction from the torus's centre to the vertex.
        GL.PushMatrix();
        GL.Translate(-1.3f, 2.5f, -2f);
        GL.Begin(PrimitiveType.Triangles);
        foreach (var v in Primitives.TorusTriangles(0.2f, 0.8f, 6, 12))
        {
            float length = MathF.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z);
            GL.Normal3(v.X / length, v.Y / length, v.Z / length);
            GL.Vertex3(v.X, v.Y, v.Z);
        }
        GL.End();
        GL.PopMatrix();
    }
}
