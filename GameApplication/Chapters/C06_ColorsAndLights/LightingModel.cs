using GameFramework;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>The lighting-model settings of 1.6.9, one practice scene each.</summary>
public enum LightModelOption
{
    /// <summary>Global ambient (0, 0.2, 0.3), "under water", beside the default 0.2 grey and the author's usual black.</summary>
    UnderWaterAmbient,
    /// <summary>Local viewer: highlights computed from the real eye position, not from straight ahead.</summary>
    LocalViewer,
    /// <summary>The local viewer's twin: the same spheres with the default infinite viewer on all three, so the
    /// highlights it moves can be compared with where they were.</summary>
    InfiniteViewer,
    /// <summary>Two-sided lighting: the inside of a cut-open sphere is lit with the back material.</summary>
    TwoSide,
    /// <summary>Separate specular colour: the highlight is added after texturing, not modulated by it.</summary>
    SeparateSpecular,
}

/// <summary>
/// 1.6.9 The Lighting Model, practice scenes on the material test scene (three spheres seen from (0, 5, -7))
/// under a white directional light from (0, 1, 1), with a white specular and shininess 16. In each, the
/// right-hand sphere on screen (sphere 1) keeps the default lighting model and the other two use the option;
/// the global ambient scene gives the left sphere the black the author often uses instead.
/// </summary>
public sealed class LightingModelDemo(LightModelOption option) : MaterialTestScene(lit: true)
{
    int checker;

    public override void Initialize()
    {
        base.Initialize();
        GL.Light(LightName.Light0, LightParameter.Ambient, black);
        GL.Light(LightName.Light0, LightParameter.Diffuse, white);
        Material(MaterialParameter.AmbientAndDiffuse, [0.3f, 0.5f, 1f, 1f]);
        Material(MaterialParameter.Specular, white);
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, 16.0f);
        if (option == LightModelOption.UnderWaterAmbient)
        {
            // The light from the screen's right leaves the left half of each sphere to the ambient alone, and a
            // white material ambient shows the global ambient there in its own colour.
            GL.Light(LightName.Light0, LightParameter.Position, new float[] { 1f, 0.5f, 0.5f, 0f });
            Material(MaterialParameter.Ambient, white);
        }
        if (option == LightModelOption.TwoSide)
        {
            // Only the back faces get orange, so the inside shows which side GL lit.
            GL.Material(MaterialFace.Back, MaterialParameter.AmbientAndDiffuse, new float[] { 1f, 0.5f, 0f, 1f });
        }
        if (option == LightModelOption.SeparateSpecular) checker = MakeChecker();
    }

    public override void Shutdown()
    {
        if (checker != 0) GL.DeleteTexture(checker);
    }

    public override void Render()
    {
        base.Render();
        // Back to the defaults, so the next frame's grid is drawn as before.
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0.2f, 0.2f, 0.2f, 1f });
        GL.LightModel(LightModelParameter.LightModelLocalViewer, 0);
        GL.LightModel(LightModelParameter.LightModelTwoSide, 0);
        GL.LightModel(LightModelParameter.LightModelColorControl, (int)LightModelColorControl.SingleColor);
        GL.Disable(EnableCap.ClipPlane0);
        GL.Disable(EnableCap.Texture2D);
        GL.Enable(EnableCap.CullFace);
    }

    protected override void BeforeSphere(int index)
    {
        bool use = index > 0;
        switch (option)
        {
            case LightModelOption.UnderWaterAmbient:
                float[][] ambient = [[0.2f, 0.2f, 0.2f, 1f], [0f, 0.2f, 0.3f, 1f], [0f, 0f, 0f, 1f]];
                GL.LightModel(LightModelParameter.LightModelAmbient, ambient[index]);
                break;
            case LightModelOption.LocalViewer:
                GL.LightModel(LightModelParameter.LightModelLocalViewer, use ? 1 : 0);
                break;
            case LightModelOption.InfiniteViewer:
                // The default, written out: the eye taken as infinitely far along +Z, the same on every sphere.
                GL.LightModel(LightModelParameter.LightModelLocalViewer, 0);
                break;
            case LightModelOption.TwoSide:
                GL.LightModel(LightModelParameter.LightModelTwoSide, use ? 1 : 0);
                // Cut the spheres open above y = 1.3 (a plane given after the view is in world space); the
                // open spheres need their back faces drawn.
                GL.ClipPlane(ClipPlaneName.ClipPlane0, new double[] { 0, -1, 0, 1.3 });
                GL.Enable(EnableCap.ClipPlane0);
                GL.Disable(EnableCap.CullFace);
                break;
            case LightModelOption.SeparateSpecular:
                GL.LightModel(LightModelParameter.LightModelColorControl,
                    (int)(use ? LightModelColorControl.SeparateSpecularColor : LightModelColorControl.SingleColor));
                GL.Enable(EnableCap.Texture2D);
                GL.BindTexture(TextureTarget.Texture2D, checker);
                break;
        }
    }

    /// <summary>An 8×8 black-and-white checker, generated here, for the separate-specular spheres.</summary>
    static int MakeChecker()
    {
        const int size = 64;
        var pixels = new byte[size * size * 4];
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
            {
                byte c = ((x / 8 + y / 8) % 2 == 0) ? (byte)255 : (byte)40;
                int i = (y * size + x) * 4;
                pixels[i] = pixels[i + 1] = pixels[i + 2] = c;
                pixels[i + 3] = 255;
            }
        int id = GL.GenTexture();
        GL.BindTexture(TextureTarget.Texture2D, id);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Nearest);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Nearest);
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, size, size, 0, PixelFormat.Rgba, PixelType.UnsignedByte, pixels);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        return id;
    }
}

/// <summary>
/// 1.6.10 Lighting Review, the "good settings" starting point on the orbiting test scene: Light0 a white
/// directional light from (1, 1, 0) with black ambient, global ambient 0.2, <c>ColorMaterial</c> tracking
/// ambient and diffuse, white material specular. Now <c>GL.Color</c> colours lit objects: the torus is green,
/// the sphere red, the cube blue, each with a white highlight.
/// </summary>
public sealed class LightingReview : LightingScene
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { 0f, 0f, 0f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { 1f, 1f, 1f, 1f });
        GL.Light(LightName.Light0, LightParameter.Specular, new float[] { 1f, 1f, 1f, 1f });
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0.2f, 0.2f, 0.2f, 1f });
        GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.AmbientAndDiffuse);
        GL.Enable(EnableCap.ColorMaterial);
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Specular, new float[] { 1f, 1f, 1f, 1f });
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Emission, new float[] { 0f, 0f, 0f, 1f });
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, 32f);
    }

    public override void Render()
    {
        LoadCamera();
        // 45° to the vertical; set after the view, so it is fixed in the world while the camera orbits.
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 1f, 1f, 0f, 0f });
        grid.Render();
        RenderTorus();
        RenderSphere();
        RenderCube();
    }
}
