using GameFramework;

namespace GameApplication.Chapters.C06_ColorsAndLights;

/// <summary>
/// The book's <c>Grid</c> as it stands in 1.6.5: the 1.5.3 line grid and axes, with an optional solid floor
/// (<see cref="RenderSolid"/>) that <see cref="Render"/> splits into 4^subdiv quads so per-vertex lighting
/// can show a light pool (the Point Light section's <c>SubdivideQuad</c>). The drawing is in
/// <see cref="Primitives.DrawGrid"/>.
/// </summary>
public sealed class Grid
{
    public bool RenderSolid = false;

    public Grid() { RenderSolid = false; }

    public Grid(bool solid) { RenderSolid = solid; }

    public void Render(int subdiv = 0) => Primitives.DrawGrid(RenderSolid, subdiv);
}
