using GameFramework;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C07_BlendingAndFog;

/// <summary>The three versions of the blend practice challenge.</summary>
public enum BlendPracticeVersion
{
    /// <summary>1.7.1.1 the lit scene: three opaque spheres (GL.Color3).</summary>
    Opaque,
    /// <summary>1.7.1.2 the solution: blending on, green alpha 1, blue 0.25, red 0.5, drawn far to near.</summary>
    Blended,
    /// <summary>"Mess it up!": the same spheres drawn red, blue, green (near to far).</summary>
    MessedUp,
}

/// <summary>
/// 1.7.1.1–1.7.1.2 Challenge "Blend Practice": a static camera at (0,2,-7) looking at the origin over a
/// solid grid; a green sphere at (0,1,3), a blue one at (1,1,2) and a red one at (0,2,1), lit by one
/// directional light. The light's position is set in Initialize while the modelview is identity, so its
/// direction (0,1,1) is in eye space: from above and from the viewer's side.
/// </summary>
public sealed class BlendPractice(BlendPracticeVersion version) : Game
{
    public static readonly Vector3 Eye = new(0f, 2f, -7f);
    public static readonly Vector3 GreenCenter = new(0f, 1f, 3f), BlueCenter = new(1f, 1f, 2f), RedCenter = new(0f, 2f, 1f);

    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.DepthTest);
        GL.Enable(EnableCap.CullFace); // without it the translucent spheres would show their inner halves

        GL.Enable(EnableCap.Lighting);
        GL.Enable(EnableCap.Light0);
        GL.Light(LightName.Light0, LightParameter.Position, new float[] { 0f, 1f, 1f, 0f });
        GL.Light(LightName.Light0, LightParameter.Ambient, new float[] { .2f, .2f, .2f, 1f });
        GL.Light(LightName.Light0, LightParameter.Diffuse, new float[] { .8f, .8f, .8f, 1f });
        GL.Light(LightName.Light0, LightParameter.Specular, new float[] { 1f, 1f, 1f, 1f });
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Specular, new float[] { 1f, 1f, 1f, 1f });
        GL.Material(MaterialFace.FrontAndBack, MaterialParameter.Shininess, 20f);
        GL.Enable(EnableCap.ColorMaterial);
        GL.ColorMaterial(MaterialFace.FrontAndBack, ColorMaterialParameter.AmbientAndDiffuse);
        GL.LightModel(LightModelParameter.LightModelAmbient, new float[] { 0f, 0f, 0f, 1f });

        if (version != BlendPracticeVersion.Opaque)
        {
            // NEW: the transparency function. With lighting on, the diffuse alpha (here from GL.Color4
            // through ColorMaterial) is the polygon's alpha.
            GL.Enable(EnableCap.Blend);
            GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        }
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        GL.MatrixMode(MatrixMode.Projection);
        Matrix4 perspective = Matrix4.Perspective(60.0f, width / (float)height, 0.01f, 1000.0f);
        GL.LoadMatrix(Matrix4.Transpose(perspective).Matrix);
        GL.MatrixMode(MatrixMode.Modelview);
    }

    public override void Render()
    {
        Matrix4 lookAt = Matrix4.LookAt(Eye, new Vector3(0f, 0f, 0f), new Vector3(0f, 1f, 0f));
        GL.LoadMatrix(Matrix4.Transpose(lookAt).Matrix);

        GL.Disable(EnableCap.Lighting);
        new Grid(true).Render(); // unlit
        GL.Enable(EnableCap.Lighting);

        switch (version)
        {
            case BlendPracticeVersion.Opaque:
                GL.Color3(0f, 1f, 0f);
                Sphere(GreenCenter);
                GL.Color3(0f, 0f, 1f);
                Sphere(BlueCenter);
                GL.Color3(1f, 0f, 0f);
                Sphere(RedCenter);
                break;
            case BlendPracticeVersion.Blended:
                GL.Color4(0f, 1f, 0f, 1f); // furthest first
                Sphere(GreenCenter);
                GL.Color4(0f, 0f, 1f, .25f);
                Sphere(BlueCenter);
                GL.Color4(1f, 0f, 0f, .5f); // nearest last
                Sphere(RedCenter);
                break;
            case BlendPracticeVersion.MessedUp:
                GL.Color4(1f, 0f, 0f, .5f); // WAS LAST, NOW FIRST
                Sphere(RedCenter);
                GL.Color4(0f, 0f, 1f, .25f); // STAYED IN CENTER
                Sphere(BlueCenter);
                GL.Color4(0f, 1f, 0f, 1f); // WAS FIRST, NOW LAST
                Sphere(GreenCenter);
                break;
        }
    }

    static void Sphere(Vector3 center)
    {
        GL.PushMatrix();
        GL.Translate(center.X, center.Y, center.Z);
        Primitives.DrawSphere(3);
        GL.PopMatrix();
    }
}
