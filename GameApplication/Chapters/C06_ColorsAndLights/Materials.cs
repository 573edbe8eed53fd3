using Math_Implementation;
using GameFramework;
using OpenTK.Graphics.OpenGL;
using Grid = GameApplication.Chapters.C05_Transformations.Grid;

namespace GameApplication.Chapters.C06_ColorsAndLights;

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

/// <summary>
/// 1.6.7.2 Ambient and Diffuse (<c>MaterialColors</c>): sphere 1 all ambient, sphere 2 all diffuse, sphere 3
/// both at full white ("AWEFUL"); with <c>defaults</c> sphere 3 gets the material defaults 0.2 / 0.8.
/// </summary>
public sealed class MaterialColors(bool defaults = false) : MaterialTestScene
{
    public override void Render()
    {
        LoadCamera();
        RenderGrid();
        GL.Color3(0f, 0f, 1f);

        // Sphere 1: all ambient
        Material(MaterialParameter.Ambient, [1f, 1f, 1f, 1f]);
        Material(MaterialParameter.Diffuse, [0f, 0f, 0f, 1f]);
        RenderSphere(0);

        // Sphere 2: all diffuse
        Material(MaterialParameter.Ambient, [0f, 0f, 0f, 1f]);
        Material(MaterialParameter.Diffuse, [1f, 1f, 1f, 1f]);
        RenderSphere(1);

        // Sphere 3: both white, or the material defaults
        Material(MaterialParameter.Ambient, defaults ? [0.2f, 0.2f, 0.2f, 1f] : [1f, 1f, 1f, 1f]);
        Material(MaterialParameter.Diffuse, defaults ? [0.8f, 0.8f, 0.8f, 1f] : [1f, 1f, 1f, 1f]);
        RenderSphere(2);
    }
}

/// <summary>What the Specular demo's spheres get.</summary>
public enum SpecularStep
{
    /// <summary>White specular, shininess 0 / 16 / 128.</summary>
    Shininess,
    /// <summary>Exercise part 1: the light's specular made green.</summary>
    GreenLight,
    /// <summary>Exercise part 2: green light, shininess 16 on all, material specular black / half / white.</summary>
    GreenLightSpecularColour,
}

/// <summary>
/// 1.6.7.3 Specular (the book's <c>MateiralSpecular</c>): ambient and diffuse reset to their defaults before
/// every sphere (material state persists), then a white specular with shininess 0, 16 and 128. With
/// exponent 0, (N·H)^0 = 1 everywhere the light reaches, so sphere 1 is white over its whole lit half.
/// </summary>
public sealed class MaterialSpecular(SpecularStep step = SpecularStep.Shininess) : MaterialTestScene
{
    public override void Initialize()
    {
        base.Initialize();
        if (step != SpecularStep.Shininess)
            GL.Light(LightName.Light0, LightParameter.Specular, green);
    }

    public override void Render()
    {
        LoadCamera();
        RenderGrid();
        GL.Color3(0f, 0f, 1f);
        bool colours = step == SpecularStep.GreenLightSpecularColour;

        // Sphere 1: shininess 0 (part 2: no specular)
        ResetAmbientAndDiffuse();
        Material(MaterialParameter.Specular, colours ? [0f, 0f, 0f, 1f] : [1f, 1f, 1f, 1f]);
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, colours ? 16.0f : 0.0f);
        RenderSphere(0);

        // Sphere 2: shininess 16 (part 2: half specular)
        ResetAmbientAndDiffuse();
        Material(MaterialParameter.Specular, colours ? [0.5f, 0.5f, 0.5f, 1f] : [1f, 1f, 1f, 1f]);
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, 16.0f);
        RenderSphere(1);

        // Sphere 3: shininess 128 (part 2: white specular, shininess 16)
        ResetAmbientAndDiffuse();
        Material(MaterialParameter.Specular, [1f, 1f, 1f, 1f]);
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, colours ? 16.0f : 128.0f);
        RenderSphere(2);
    }

    /// <summary>Material state persists, so each sphere sets the defaults again before its specular.</summary>
    static void ResetAmbientAndDiffuse()
    {
        Material(MaterialParameter.Ambient, [0.2f, 0.2f, 0.2f, 1f]);
        Material(MaterialParameter.Diffuse, [0.8f, 0.8f, 0.8f, 1f]);
    }
}

/// <summary>The three Color Tracking examples.</summary>
public enum ColorTrackingExample
{
    /// <summary>ColorMaterial(AmbientAndDiffuse): GL.Color sets ambient and diffuse; red and green get only ambient.</summary>
    AmbientAndDiffuse,
    /// <summary>Ambient fixed at 0.2, ColorMaterial(Diffuse): GL.Color sets the diffuse only.</summary>
    DiffuseOnly,
    /// <summary>A white light (0.2 ambient, 0.8 diffuse) and the colour in the material: "always have a white light".</summary>
    WhiteLight,
}

/// <summary>
/// 1.6.7.4 Color Tracking (<c>ColorTrackingDemo</c>): with <c>GL.Enable(ColorMaterial)</c>, <c>GL.Color</c> sets
/// material terms. Spheres 1, 2 and 3 get red, green and blue; all have a white specular with shininess 20.
/// </summary>
public sealed class ColorTrackingDemo(ColorTrackingExample example) : MaterialTestScene
{
    public override void Initialize()
    {
        base.Initialize();
        if (example == ColorTrackingExample.WhiteLight)
        {
            GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { .2f, .2f, .2f, 1f });
            GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { .8f, .8f, .8f, 1f });
            GL.Light(LightName.Light0, LightParameter.Specular, white);
        }
        Material(MaterialParameter.Specular, [1f, 1f, 1f, 1f]);
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, 20.0f);
        switch (example)
        {
            case ColorTrackingExample.DiffuseOnly:
                Material(MaterialParameter.Ambient, [.2f, .2f, .2f, 1f]);
                // Choose the tracked term before enabling: some drivers copy the current colour into the tracked
                // terms the moment ColorMaterial is enabled (the book's screenshot shows its ambient turned white).
                GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.Diffuse);
                GL.Enable(EnableCap.ColorMaterial);
                break;
            default:
                GL.Enable(EnableCap.ColorMaterial);
                GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.AmbientAndDiffuse);
                break;
        }
    }

    public override void Render()
    {
        LoadCamera();
        RenderGrid();

        GL.Color3(1f, 0f, 0f); // Draw first sphere
        RenderSphere(0);
        GL.Color3(0f, 1f, 0f); // Draw second sphere
        RenderSphere(1);
        GL.Color3(0f, 0f, 1f); // Draw third sphere
        RenderSphere(2);
    }
}
