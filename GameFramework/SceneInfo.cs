namespace GameFramework;

/// <summary>One entry of the scene catalogue: a demo or exercise of a book section.</summary>
/// <param name="Id">Stable, lower-case id used on the command line and for golden folders.</param>
/// <param name="Section">Book section number, e.g. "1.4.9".</param>
/// <param name="SectionTitle">Book section title, e.g. "Quadrilaterals and Polygons".</param>
/// <param name="Title">What this scene is, e.g. "Sample".</param>
/// <param name="Create">Makes a fresh instance of the scene.</param>
/// <param name="GoldenFrames">Frame numbers (updates of 1/60 s before the render) that have goldens.</param>
/// <param name="Teaches">One sentence on what the scene shows.</param>
/// <param name="Keys">Keys the scene reacts to, for the help text; empty when none.</param>
/// <param name="IsExercise">Whether this is an exercise's reference solution.</param>
/// <param name="Script">Scripted input the offscreen host feeds, for scenes that teach input.</param>
public sealed record SceneInfo(
    string Id, string Section, string SectionTitle, string Title, Func<Game> Create, int[] GoldenFrames,
    string Teaches, string Keys = "", bool IsExercise = false, InputScript? Script = null)
{
    public string Chapter => string.Join('.', Section.Split('.').Take(2));
}
