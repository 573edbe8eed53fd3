using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// 1.6.7.1 Test Scene for materials: a still camera at (0, 5, -7), an unlit solid grid and three blue
/// spheres at x = -3, 0, 3 (which the camera, looking toward +Z, shows right, centre and left). With
/// <c>lit</c> a directional light from (0, 1, 1), set in Initialize (eye space), with red ambient, blue
/// diffuse and white specular. The Ambient and Diffuse, Specular and Color Tracking demos derive from it.
/// </summary>
public class MaterialTestScene(bool lit = true) : Game
{
    protected static readonly float[] red = [1f, 0f, 0f, 1f];
    protected static readonly float[] green = [0f, 1f, 0f, 1f];
    protected static readonly float[] blue = [0f, 0f, 1f, 1f];
    protected static readonly float[] white = [1f, 1f, 1f, 1f];
    protected static readonly float[] black = [0f, 0f, 0f, 1f];
    protected Grid grid = null!;

    public override void Initialize()
    {
        grid = new Grid(true);
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace);
        if (lit)
        {
            GL.Enable(EnableCap.Lighting);
            GL.Enable(EnableCap.Light0);
            GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0f, 1f, 1f, 0f });
            GL.Light(LightName.Light0, LightParameter.Ambient, red);
            GL.Light(LightName.Light0, LightParameter.Diffuse, blue);
            GL.Light(LightName.Light0, LightParameter.Specular, white);
        }
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height); // the host has set the viewport to the whole window
        float aspect = (float)width / height;
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, aspect, 0.01f, 1000.0f);
        GL.LoadMatrix(perspective.OpenGL);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        LoadCamera();
        RenderGrid();
        GL.Color3(0f, 0f, 1f);
        for (int i = 0; i < 3; ++i)
        {
            BeforeSphere(i);
            RenderSphere(i);
        }
    }

    /// <summary>The still camera at (0, 5, -7) looking at the origin.</summary>
    protected static void LoadCamera()
    {
        Matrix4 lookAt = Matrix4.LookAt(new Vector3(0, 5, -7), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);
    }

    /// <summary>The floor stays grey: it is drawn with lighting off.</summary>
    protected void RenderGrid()
    {
        bool wasLit = GL.IsEnabled(EnableCap.Lighting);
        GL.Disable(EnableCap.Lighting);
        grid.Render();
        if (wasLit) GL.Enable(EnableCap.Lighting);
    }

    /// <summary>Material or colour calls for sphere <paramref name="index"/> (0 is the book's sphere 1), for
    /// scenes that vary one setting per sphere; the book's own material demos write their Render out.</summary>
    protected virtual void BeforeSphere(int index) { }

    /// <summary>Sphere 1 at (-3, 1, 0), sphere 2 at (0, 1, 0), sphere 3 at (3, 1, 0).</summary>
    protected static void RenderSphere(int index)
    {
        GL.PushMatrix();
        GL.Translate(-3f + 3f * index, 1f, 0f);
        Primitives.DrawSphere(3);
        GL.PopMatrix();
    }

    protected static void Material(MaterialParameter parameter, float[] value) =>
        GL.Material(MaterialFace.FrontAndBack, parameter, value);
}
