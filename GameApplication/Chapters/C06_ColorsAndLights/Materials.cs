using Math_Implementation;
using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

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
    /// <summary>Example 2 in the book's order: ColorMaterial enabled while its mode is still AmbientAndDiffuse, so the
    /// current colour (white) replaces the 0.2 ambient before the mode changes to Diffuse.</summary>
    DiffuseEnabledFirst,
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
                // Choose the tracked term before enabling: enabling copies the current colour into the tracked terms
                // at once, so the book's order turns this ambient white (color-tracking-diffuse-enabled-first).
                GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.Diffuse);
                GL.Enable(EnableCap.ColorMaterial);
                break;
            case ColorTrackingExample.DiffuseEnabledFirst:
                Material(MaterialParameter.Ambient, [.2f, .2f, .2f, 1f]);
                // The colour the Enable below copies: the current colour, still the initial white. (Asking for it
                // also makes Mesa apply the glMaterial call above now; Mesa defers a glMaterial made outside
                // Begin/End to its next flush and would otherwise apply the 0.2 after the Enable's copy.)
                float[] current = new float[4];
                GL.GetFloat(GetPName.CurrentColor, current);
                // The book's order. Enabling copies the current colour into the terms the mode still names (the
                // default AmbientAndDiffuse): the ambient set above is now white, and stays white once the mode
                // moves to Diffuse. Under the light's red ambient every sphere turns salmon (the book's screenshot).
                GL.Enable(EnableCap.ColorMaterial);
                GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.Diffuse);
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
