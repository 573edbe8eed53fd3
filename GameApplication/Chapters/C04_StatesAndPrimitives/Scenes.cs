using GameFramework;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace GameApplication.Chapters.C04_StatesAndPrimitives;

public static class Scenes
{
    public static IEnumerable<SceneInfo> All =>
    [
        new("state-queries", "1.4.1", "State functions", "Printing the GL strings", () => new StateQueries(), [0],
            "Initialize prints the Vendor, Renderer and Version strings on separate lines, then point size, line width and a few IsEnabled states; Render reads the point size back before drawing one point."),
        new("errors-and-hints", "1.4.2", "Errors and Hints", "Errors and a line-smooth hint", () => new ErrorsAndHints(), [0],
            "Two deliberate mistakes (LineWidth(0), Enable inside Begin/End) set the sticky error flag; GetError is read until NoError. Then LineSmoothHint Nicest and a fan of smoothed lines."),
        new("vertex-clipped", "1.4.4", "Vertex", "A line outside the screen", () => new VertexClipped(), [0],
            "The book's line from (2,1,3) to (6,-1,8) lies wholly outside the -1..1 NDC box: clipped, the frame stays CadetBlue."),
        new("point", "1.4.5", "Points", "One point", () => new SinglePoint(), [0],
            "One Points primitive at (0,0,0): a single white pixel in the middle of the screen."),
        new("points-two", "1.4.5", "Points", "Two points, one draw call", () => new TwoPoints(), [0],
            "Two vertices in one Begin/End block (one draw call); the one at y = 1 lies on the top edge and does not show."),
        new("point-sizes", "1.4.5", "Points", "Point sizes", () => new PointSizes(), [0],
            "PointSize 0.5, 1.5, ... 7.5 along y = 0 from the left edge: eight squares rounding to 1..8 pixels."),
        new("line", "1.4.6", "Lines", "One line", () => new SingleLine(), [0],
            "A Lines primitive from (-2,-1) to (2,1), clipped to the screen: a diagonal through the centre."),
        new("lines-stipple", "1.4.6", "Lines", "Line widths and stipple", () => new LinesStipple(), [0],
            "Left: eight lines of width 0.5..7.5. Right: the same with LineStipple(2, 0xAAAA), dashed 2 off / 2 on; stipple is disabled again at the end."),
        new("lines-stipple-kept", "1.4.6", "Lines", "Stipple left enabled", () => new LinesStipple(disableStipple: false), [0],
            "The lines ramp with the closing Disable(LineStipple) taken out: state persists, so from the second frame in a window the left column is dashed too."),
        new("stipple-pattern", "1.4.6", "Lines", "Stipple 0xFAFA", () => new StipplePattern(), [0],
            "LineStipple(2, 0xFAFA): bits read low first, each twice: a 16-pixel dash-dot, 2 off, 2 on, 2 off, 10 on, twice in each 32-pixel pattern."),
        new("line-smooth", "1.4.6", "Lines", "Line and point anti-aliasing off and on", () => new LineSmooth(), [0],
            "Left: slanted 3-px lines and 12-px points unsmoothed (square points). Right: the same with LineSmooth and PointSmooth on (round points)."),
        new("polygon-modes", "1.4.7", "Polygons", "Five squares, five polygon modes", () => new PolygonModes(), [0],
            "Exercise: draw five squares with Begin(Polygon), giving each a different mode: Front Line, Back Point, FrontAndBack Fill, Back Line, FrontAndBack Line. See how the rendering changes. Reference: counter-clockwise squares show outline, outline, filled, filled, outline because modes accumulate per face.",
            IsExercise: true),
        new("polygon-modes-back", "1.4.7", "Polygons", "The five squares facing away", () => new PolygonModes(clockwise: true), [0],
            "The same five squares wound clockwise (back faces): filled, four corner points, filled, outline, outline; only the Back and FrontAndBack calls affect them."),
        new("culling", "1.4.7", "Polygons", "Culling and winding: try it", () => new Culling(), [0, 30],
            "Exercise: enable culling and draw a counter-clockwise triangle, it shows; add GL.FrontFace(Cw) and it disappears. Reference: frame 0 is CCW-front (visible); Space (scripted at update 10) switches to FrontFace(Cw) and frame 30 is empty.",
            Keys: "Space: toggle FrontFace between Ccw and Cw", IsExercise: true, Script: new InputScript().Hold(Key.Space, 10, 10)),
        new("polygon-smooth", "1.4.7", "Polygons", "Polygon anti-aliasing off and on", () => new PolygonSmooth(), [0],
            "Exercise: disable polygon smoothing and draw a triangle on the left, enable it and draw one on the right. Reference: both interiors are white; softened edges need blending (1.7).",
            IsExercise: true),
        new("triangle", "1.4.8", "Triangles", "A full-screen triangle", () => new Triangles(), [0],
            "Triangles from (-1,-1), (1,-1), (0,1): a white triangle with its base along the bottom edge and its tip at the top centre."),
        new("triangle-degenerate", "1.4.8", "Triangles", "A degenerate triangle", () => new Triangles(degenerate: true), [0],
            "(1,0,0), (1,0,0), (0,1,0) has no area and does not render, not even as a line."),
        new("strips-and-fans", "1.4.8", "Triangles", "Triangle strip and fan", () => new StripsAndFans(), [0],
            "In line mode: a 6-vertex strip making 4 triangles (left), and a fan of a centre and 9 rim vertices making 8 triangles (right)."),
        new("quads", "1.4.9", "Quadrilaterals and Polygons", "Quads", () => new QuadsAndPolygons(PrimitiveType.Quads), [0],
            "Two Quads of four vertices each (bottom-left, bottom-right, top-right, top-left), filled on the left, outlined on the right."),
        new("quad-strip", "1.4.9", "Quadrilaterals and Polygons", "Quad strip", () => new QuadsAndPolygons(PrimitiveType.QuadStrip), [0],
            "A QuadStrip of four left/right vertex pairs: the first four vertices make a quad, each further pair one more."),
        new("polygon", "1.4.9", "Quadrilaterals and Polygons", "Polygon", () => new QuadsAndPolygons(PrimitiveType.Polygon), [0],
            "One Polygon primitive of six vertices: a convex hexagon, closed automatically."),
        new("primitives-sample", "1.4.9", "Quadrilaterals and Polygons", "Sample", () => new Sample(), [0],
            "All primitive types at once: 16 points, 16 back-facing triangles, a quad grid, triangle strips and a fan (outlines)."),
        new("attributes", "1.4.10", "Attributes", "PushAttrib and PopAttrib", () => new Attributes(), [0],
            "RenderModel pushes PolygonBit|TextureBit, draws wireframe (left) or filled (right) and pops: the quad drawn after each is filled, the state restored."),
    ];
}
