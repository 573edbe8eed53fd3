using System.Drawing;
using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 step S4: appended after the taxi, two house planes — unit squares scaled to the houses' aspect
/// ratios and 3 units tall, turned -130° about Y — drawn white with texturing off. House 1 (further) first.
/// </summary>
public class TexturedPlanesWhiteHouses : TexturedPlanesTaxi
{
    /// <summary>The centres of the house planes (their translations).</summary>
    public static readonly Vector3 House1Position = new(-1f, 0.5f, -1f);
    public static readonly Vector3 House2Position = new(-2f, 0.5f, -3f);

    protected override void RenderWorld()
    {
        base.RenderWorld();
        RenderHouses();
    }

    protected virtual void RenderHouses()
    {
        GL.Disable(EnableCap.Texture2D); // TODO: remove when texturing
        HousePlane(House1Position, 0.57f); // 186 / 326 ≈ 0.57 keeps the art's aspect
        HousePlane(House2Position, 0.53f); // 180 / 336 ≈ 0.53
        GL.Enable(EnableCap.Texture2D); // TODO: remove when texturing
    }

    /// <summary>One house plane; with <paramref name="source"/> (S5) each corner gets the normalised UV of that
    /// rectangle of the 512x512 atlas, v = 0 at the picture's top.</summary>
    protected static void HousePlane(Vector3 position, float aspect, Rectangle? source = null)
    {
        var r = source ?? Rectangle.Empty;
        float uL = r.Left / 512f, uR = r.Right / 512f, vT = r.Top / 512f, vB = r.Bottom / 512f;
        bool uvs = source != null;
        GL.Color3(1f, 1f, 1f);
        GL.PushMatrix();
        GL.Translate(position.X, position.Y, position.Z);
        GL.Rotate(-130f, 0f, 1f, 0f);
        GL.Scale(aspect, 1f, 1f);
        GL.Scale(3f, 3f, 3f);
        void Corner(float x, float y, float u, float v)
        {
            if (uvs) GL.TexCoord2(u, v);
            GL.Vertex3(x, y, 0f);
        }
        GL.Begin(PrimitiveType.Triangles);
        Corner(0.5f, 0.5f, uR, vT);   // Top Right
        Corner(-0.5f, 0.5f, uL, vT);  // Top Left
        Corner(-0.5f, -0.5f, uL, vB); // Bottom Left
        Corner(0.5f, 0.5f, uR, vT);   // Top Right
        Corner(-0.5f, -0.5f, uL, vB); // Bottom Left
        Corner(0.5f, -0.5f, uR, vB);  // Bottom Right
        GL.End();
        GL.PopMatrix();
    }
}
