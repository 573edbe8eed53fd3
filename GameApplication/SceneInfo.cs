using GameFramework;
using GameHosting;

namespace GameApplication;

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
/// <param name="MustDiffer">Lessons that are a difference (off vs on, broken vs fixed, sorted vs unsorted):
/// each names one of this scene's golden frames and the frame of a scene (this one or another) its picture must
/// differ from. A test fails when the two pictures are equal or differ in only a few pixels.</param>
/// <param name="SameAs">An intended byte-identical twin: the golden frames of this scene equal those of another
/// scene on purpose (a GL/custom twin, a demo whose lesson is that nothing changes), and why. A test lists every
/// byte-identical pair of goldens of two scenes that no entry explains.</param>
/// <param name="EveryFrame">The picture depends on state an earlier Render left behind (the lesson of a state
/// left enabled): hosts render every frame up to a wanted one, as the window does, not only the wanted ones.</param>
/// <param name="NeedsStencil">The scene draws with the stencil buffer. The offscreen context always has one; a window
/// whose visual has none draws this scene into a framebuffer object that has one, then shows it.</param>
public sealed record SceneInfo(
    string Id, string Section, string SectionTitle, string Title, Func<Game> Create, int[] GoldenFrames,
    string Teaches, string Keys = "", bool IsExercise = false, InputScript? Script = null,
    LessonDifference[]? MustDiffer = null, Twin? SameAs = null, bool EveryFrame = false, bool NeedsStencil = false)
{
    public string Chapter => string.Join('.', Section.Split('.').Take(2));
}

/// <summary>One frame of a scene that must look different from a frame of another (or the same) scene.</summary>
/// <param name="Frame">This scene's golden frame.</param>
/// <param name="OtherId">The scene it is held against (may be this scene's own id).</param>
/// <param name="OtherFrame">That scene's frame.</param>
/// <param name="Why">What the difference shows, for the failure message.</param>
/// <param name="MinFraction">The least share of the drawn pixels (those not the background in either picture) that must
/// differ visibly, by 16 levels or more: about half of what the lesson shows, so the check fails when the lesson's code
/// is gone; never below 0.5%, so two pictures that pass as one golden cannot pass as a difference.</param>
public sealed record LessonDifference(int Frame, string OtherId, int OtherFrame, string Why, double MinFraction = LessonDifference.DefaultMinFraction)
{
    public const double DefaultMinFraction = 0.01;
}

/// <summary>An intended byte-identical twin of a scene's goldens.</summary>
/// <param name="OtherId">The scene whose goldens are equal on purpose.</param>
/// <param name="Why">Why they are equal (what the pair teaches).</param>
public sealed record Twin(string OtherId, string Why);
