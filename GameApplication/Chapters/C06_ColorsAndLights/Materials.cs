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
        base.Resize(width, height);
        View.LoadPerspective(60.0f, (float)width / height, 0.01f, 1000.0f);
    }

    public override void Render()
    {
        View.LoadLookAt(new Vector3(0, 5, -7), new Vector3(0, 0, 0), new Vector3(0, 1, 0));
        RenderGrid();
        GL.Color3(0f, 0f, 1f);
        for (int i = 0; i < 3; ++i)
        {
            BeforeSphere(i);
            RenderSphere(i);
        }
    }

    /// <summary>The floor stays grey: it is drawn with lighting off.</summary>
    protected void RenderGrid()
    {
        bool wasLit = GL.IsEnabled(EnableCap.Lighting);
        GL.Disable(EnableCap.Lighting);
        grid.Render();
        if (wasLit) GL.Enable(EnableCap.Lighting);
    }

    /// <summary>Material or colour calls for sphere <paramref name="index"/> (0 is the book's sphere 1).</summary>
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
    protected override void BeforeSphere(int index)
    {
        switch (index)
        {
            case 0:
                Material(MaterialParameter.Ambient, [1f, 1f, 1f, 1f]);
                Material(MaterialParameter.Diffuse, [0f, 0f, 0f, 1f]);
                break;
            case 1:
                Material(MaterialParameter.Ambient, [0f, 0f, 0f, 1f]);
                Material(MaterialParameter.Diffuse, [1f, 1f, 1f, 1f]);
                break;
            default:
                Material(MaterialParameter.Ambient, defaults ? [0.2f, 0.2f, 0.2f, 1f] : [1f, 1f, 1f, 1f]);
                Material(MaterialParameter.Diffuse, defaults ? [0.8f, 0.8f, 0.8f, 1f] : [1f, 1f, 1f, 1f]);
                break;
        }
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

    protected override void BeforeSphere(int index)
    {
        Material(MaterialParameter.Ambient, [0.2f, 0.2f, 0.2f, 1f]);
        Material(MaterialParameter.Diffuse, [0.8f, 0.8f, 0.8f, 1f]);
        if (step == SpecularStep.GreenLightSpecularColour)
        {
            float[][] specular = [[0f, 0f, 0f, 1f], [0.5f, 0.5f, 0.5f, 1f], [1f, 1f, 1f, 1f]];
            Material(MaterialParameter.Specular, specular[index]);
            GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, 16.0f);
        }
        else
        {
            float[] shininess = [0.0f, 16.0f, 128.0f];
            Material(MaterialParameter.Specular, [1f, 1f, 1f, 1f]);
            GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, shininess[index]);
        }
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

    protected override void BeforeSphere(int index)
    {
        float[][] colours = [red, green, blue];
        GL.Color3(colours[index][0], colours[index][1], colours[index][2]);
    }
}
