using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// The fix for S7 that does not depend on the order the code is written in (1.8.13 in small): the houses are
/// listed as S7 lists them, nearest first, and sorted every frame by the distance from the camera to each
/// house's centre, the furthest drawn first. The picture is S6's; without the sort it would be S7's.
/// </summary>
public class TexturedPlanesSorted : TexturedPlanesBlended
{
    protected override void RenderHouses()
    {
        var houses = new List<(Vector3 Position, Action Draw)>
        {
            (House2Position, () => HousePlane(House2Position, 0.53f, House2)),
            (House1Position, () => HousePlane(House1Position, 0.57f, House1)),
        };
        GL.BindTexture(TextureTarget.Texture2D, housesTexture);
        foreach (var house in houses.OrderByDescending(h => Vector3.Distance(CameraPosition, h.Position)))
            house.Draw();
        GL.BindTexture(TextureTarget.Texture2D, 0);
    }
}
