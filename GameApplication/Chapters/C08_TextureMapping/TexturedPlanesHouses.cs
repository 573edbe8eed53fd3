using System.Drawing;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S5 (On your own #2): both houses from one atlas, houses.png, each plane given the normalised UVs
/// of its rectangle. Blending is still off, so the transparent texels around each house show black.
/// </summary>
public class TexturedPlanesHouses : TexturedPlanesWhiteHouses
{
    // The houses' rectangles in houses.png (X, Y, W, H), as printed on the atlas.
    protected static readonly Rectangle House1 = new(0, 0, 186, 326);
    protected static readonly Rectangle House2 = new(332, 0, 180, 336);

    protected int housesTexture = -1;

    public override void Initialize()
    {
        base.Initialize();
        housesTexture = LoadTexture("Assets/houses.png");
    }

    protected override void RenderHouses()
    {
        GL.BindTexture(TextureTarget.Texture2D, housesTexture);
        HousePlane(House1Position, 0.57f, House1);
        HousePlane(House2Position, 0.53f, House2);
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }

    public override void Shutdown()
    {
        GL.BindTexture(TextureTarget.Texture2D, 0);
        GL.DeleteTexture(housesTexture);
        housesTexture = -1;
        base.Shutdown();
    }
}
