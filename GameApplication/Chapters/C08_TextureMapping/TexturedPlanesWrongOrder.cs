using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S7 (On your own #2): the house 2 code moved above house 1. The nearer house is drawn first; its
/// transparent texels still write depth, so the part of the far house behind them fails the depth test.
/// </summary>
public class TexturedPlanesWrongOrder : TexturedPlanesBlended
{
    protected override void RenderHouses()
    {
        GL.BindTexture(TextureTarget.Texture2D, housesTexture);
        HousePlane(House2Position, 0.53f, House2); // the nearer house first: the artefact
        HousePlane(House1Position, 0.57f, House1);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }
}
