using GameFramework;

namespace GameApplication.Chapters.C05_Transformations;

/// <summary>
/// 1.5.3 OpenGL and Matrices: a grey grid on the X-Z plane and the three basis vectors of world space,
/// X red, Y green, Z blue, each one unit long. Every scene of the chapter draws it first as a baseline.
/// As in the book, each family has 40 lines at -10, -9.5, ... 9.5: there is no line at +10.
/// Leaves the current colour blue.
/// </summary>
public sealed class Grid
{
    // The chapter 1.6 grid grows a solid floor; both draw the same lines and axes.
    public void Render() => Primitives.DrawGrid();
}
