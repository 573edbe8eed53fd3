using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>1.8.9 step S6: blending on in Initialize, SrcAlpha and OneMinusSrcAlpha: the houses' surroundings become transparent.</summary>
public class TexturedPlanesBlended : TexturedPlanesHouses
{
    public override void Initialize()
    {
        base.Initialize();
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
    }
}
