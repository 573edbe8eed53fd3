using System.Drawing;
using GameFramework;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Overlay;

/// <summary>One line of overlay text and its colour.</summary>
public sealed record OverlayLine(string Text, Color Color)
{
    /// <summary>A PNG drawn small over the line's blank columns <see cref="OverlayText.PreviewColumn"/> on (the browser's previews), or null.</summary>
    public string? Preview { get; init; }

    /// <summary>What a click on the line chooses (the browser: a catalogue index), or null.</summary>
    public int? Choice { get; init; }

    public static OverlayLine Plain(string text) => new(text, Color.White);
}

/// <summary>
/// Draws lines of text over the scene with the project's bitmap font (<c>Assets/font.png</c>), in an
/// orthographic pass like the book's 1.8.12 UI: a pixel-exact projection with y down, a translucent panel,
/// then one textured quad per character, alpha-tested so only the font's texels are written. Everything it
/// changes is pushed first and popped after, so the scene's next frame sees exactly the state it left.
/// The window creates it; offscreen renders and goldens never draw it.
/// </summary>
public sealed class OverlayText : IDisposable
{
    /// <summary>The font texture's characters in cell order; <c>Tools/AssetGen</c> lays the texture out from the same string.</summary>
    public const string Characters =
        " !\"#$%&'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_`abcdefghijklmnopqrstuvwxyz{|}~°±·×é—→⊗";

    /// <summary>
    /// Texels per character: the 5x7 glyph and a column of spacing across; down, the 7 rows to the baseline and 2 of
    /// descenders (g j p q y), and a line is one row more, so a descender never touches the capitals of the next line.
    /// </summary>
    public const int CharWidth = 6, CharHeight = 9, LineHeight = 10;
    const int SheetColumns = 16, CellWidth = 8, CellHeight = 10, SheetWidth = 128, SheetHeight = 128;

    /// <summary>The top-left texel of cell <paramref name="cell"/> in the font texture.</summary>
    public static (int X, int Y) CellCorner(int cell) => (cell % SheetColumns * CellWidth, cell / SheetColumns * CellHeight);

    /// <summary>Screen pixels per font texel (2; the window's help drops to 1 where it would not fit the window's height).</summary>
    public int Scale { get; set; } = 2;
    public int Margin => 4 * Scale;

    // Its own manager: a scene's TextureManager.Instance shuts down with the scene, the overlay's font stays.
    readonly TextureManager textures = new();
    int font = -1;

    /// <summary>How many characters fit across <paramref name="width"/> pixels inside the panel.</summary>
    public int Columns(int width) => Math.Max(1, (width - 4 * Margin) / (CharWidth * Scale));

    /// <summary>How many lines fit down <paramref name="height"/> pixels inside the panel.</summary>
    public int Rows(int height) => Math.Max(1, (height - 4 * Margin) / (LineHeight * Scale));

    /// <summary>The cell of <paramref name="c"/> in the font texture; characters it lacks show as '?'.</summary>
    public static int CellOf(char c)
    {
        int i = Characters.IndexOf(c);
        return i >= 0 ? i : Characters.IndexOf(c is '–' or '−' ? '-' : '?');
    }

    /// <summary>
    /// Draws <paramref name="lines"/> in a panel at the top-left of a <paramref name="width"/> x
    /// <paramref name="height"/> drawable, or at its bottom-left with <paramref name="atBottom"/>.
    /// </summary>
    public void Draw(IReadOnlyList<OverlayLine> lines, int width, int height, bool atBottom = false)
    {
        if (lines.Count == 0) return;
        BeginPass(width, height);
        var (left, top, panelWidth, panelHeight) = Panel(lines, height, atBottom);

        // The panel: black at 70 % so the scene stays visible behind the text.
        GL.Enable(EnableCap.Blend);
        GL.BlendEquation(BlendEquationMode.FuncAdd);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        GL.Color4(0f, 0f, 0f, 0.7f);
        GL.Begin(PrimitiveType.Quads);
        GL.Vertex2(left, top);
        GL.Vertex2(left, top + panelHeight);
        GL.Vertex2(left + panelWidth, top + panelHeight);
        GL.Vertex2(left + panelWidth, top);
        GL.End();

        // The text: nearest-filtered texels at a whole scale, so each texel is exactly Scale x Scale pixels.
        GL.Disable(EnableCap.Blend);
        GL.Enable(EnableCap.AlphaTest);
        GL.AlphaFunc(AlphaFunction.Greater, 0.5f);
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, textures.GetGLHandle(font));
        GL.TexEnv(TextureEnvTarget.TextureEnv, TextureEnvParameter.TextureEnvMode, (int)TextureEnvMode.Modulate);
        GL.Begin(PrimitiveType.Quads);
        for (int row = 0; row < lines.Count; row++)
        {
            GL.Color4(lines[row].Color);
            int y = top + Margin + row * LineHeight * Scale;
            for (int i = 0; i < lines[row].Text.Length; i++)
            {
                char c = lines[row].Text[i];
                if (c == ' ') continue;
                var (cx, cy) = CellCorner(CellOf(c));
                float u0 = cx / (float)SheetWidth, v0 = cy / (float)SheetHeight;
                float u1 = u0 + CharWidth / (float)SheetWidth, v1 = v0 + CharHeight / (float)SheetHeight;
                int x = left + Margin + i * CharWidth * Scale;
                // v = 0 is the image's top row (TextureManager uploads top row first).
                GL.TexCoord2(u0, v0); GL.Vertex2(x, y);
                GL.TexCoord2(u0, v1); GL.Vertex2(x, y + CharHeight * Scale);
                GL.TexCoord2(u1, v1); GL.Vertex2(x + CharWidth * Scale, y + CharHeight * Scale);
                GL.TexCoord2(u1, v0); GL.Vertex2(x + CharWidth * Scale, y);
            }
        }
        GL.End();
        DrawPreviews(lines, left, top, height);
        EndPass();
    }

    /// <summary>The panel of <paramref name="lines"/>: its left and top edges, width and height in pixels.</summary>
    (int Left, int Top, int Width, int Height) Panel(IReadOnlyList<OverlayLine> lines, int height, bool atBottom)
    {
        int columns = lines.Max(l => l.Text.Length);
        int panelWidth = columns * CharWidth * Scale + 2 * Margin;
        int panelHeight = lines.Count * LineHeight * Scale + 2 * Margin - Scale;
        return (Margin, atBottom ? height - Margin - panelHeight : Margin, panelWidth, panelHeight);
    }

    /// <summary>The index of the line of <paramref name="lines"/>, drawn as <see cref="Draw"/> draws them, at pixel (x, y) from the top-left; null outside the panel.</summary>
    public int? LineAt(IReadOnlyList<OverlayLine> lines, int height, bool atBottom, int x, int y)
    {
        if (lines.Count == 0) return null;
        var (left, top, panelWidth, _) = Panel(lines, height, atBottom);
        if (x < left || x >= left + panelWidth || y < top + Margin) return null;
        int row = (y - top - Margin) / (LineHeight * Scale);
        return row < lines.Count ? row : null;
    }

    /// <summary>The column a line's preview starts at, and its size in columns: the blank columns of a browser row before the id.</summary>
    public const int PreviewColumn = 2, PreviewColumns = 2;

    // The previews are read and shrunk on a thread of their own, one at a time (a golden takes some 0.2 s to decode):
    // the browser opens at once and each row's picture appears when it is ready.
    readonly Dictionary<string, Task<RgbaImage?>> previews = [];
    Task reading = Task.CompletedTask;

    /// <summary>How many of the previews asked for are still being read.</summary>
    public int PreviewsPending => previews.Values.Count(t => !t.IsCompleted);

    /// <summary>Each line's preview picture, a line high and 4:3, over its blank columns (drawn as pixels, untextured).</summary>
    void DrawPreviews(IReadOnlyList<OverlayLine> lines, int left, int top, int height)
    {
        int h = (LineHeight - 1) * Scale, w = h * 4 / 3;
        GL.Disable(EnableCap.Texture2D);
        GL.Disable(EnableCap.AlphaTest);
        GL.PixelStore(PixelStoreParameter.UnpackAlignment, 1);
        GL.PixelStore(PixelStoreParameter.UnpackRowLength, 0);
        GL.PixelZoom(1, -1);
        for (int row = 0; row < lines.Count; row++)
        {
            if (lines[row].Preview is not { } path) continue;
            if (!previews.TryGetValue(path, out var preview))
            {
                var next = reading.ContinueWith(_ => GoldenPreviews.Thumbnail(path, w, h), CancellationToken.None,
                    TaskContinuationOptions.None, TaskScheduler.Default);
                previews[path] = preview = next;
                reading = next;
            }
            if (!preview.IsCompletedSuccessfully || preview.Result is not { } image || image.Height != h) continue;
            int x = left + Margin + PreviewColumn * CharWidth * Scale, y = top + Margin + row * LineHeight * Scale;
            GL.WindowPos2(x, height - y); // rows are stored top first: start at the top edge and go down
            GL.DrawPixels(image.Width, image.Height, PixelFormat.Rgba, PixelType.UnsignedByte, image.Pixels);
        }
    }

    /// <summary>
    /// Clears the drawable to dark grey and draws each image with its top-left corner at (X, Y) pixels from the
    /// drawable's top-left, scaled by Scale (nearest pixels): the student's and the reference's frames side by
    /// side, or their diff.
    /// </summary>
    public void DrawImages(IReadOnlyList<(RgbaImage Image, int X, int Y, float Scale)> images, int width, int height)
    {
        BeginPass(width, height);
        GL.ClearColor(0.15f, 0.15f, 0.15f, 1f);
        GL.Clear(ClearBufferMask.ColorBufferBit);
        GL.PixelStore(PixelStoreParameter.UnpackAlignment, 1);
        GL.PixelStore(PixelStoreParameter.UnpackRowLength, 0);
        foreach (var (image, x, y, scale) in images)
        {
            // Rows are stored top first: start at the top edge and zoom downwards.
            GL.WindowPos2(x, height - y);
            GL.PixelZoom(scale, -scale);
            GL.DrawPixels(image.Width, image.Height, PixelFormat.Rgba, PixelType.UnsignedByte, image.Pixels);
        }
        EndPass();
    }

    /// <summary>Opaque rectangles (the scrub bar), each over the ones before it; y down from the drawable's top.</summary>
    public void DrawRectangles(IReadOnlyList<(Rectangle Area, Color Color)> rectangles, int width, int height)
    {
        BeginPass(width, height);
        GL.Begin(PrimitiveType.Quads);
        foreach (var (area, color) in rectangles)
        {
            GL.Color4(color);
            GL.Vertex2(area.Left, area.Top);
            GL.Vertex2(area.Left, area.Bottom);
            GL.Vertex2(area.Right, area.Bottom);
            GL.Vertex2(area.Right, area.Top);
        }
        GL.End();
        EndPass();
    }

    /// <summary>Pushes all state and sets what the overlay needs: pixel-exact ortho, no lighting, depth, fog or textures.</summary>
    void BeginPass(int width, int height)
    {
        GL.PushAttrib(AttribMask.AllAttribBits);
        GL.PushClientAttrib(ClientAttribMask.ClientAllAttribBits);
        // Texture unit 0 carries the font; the others are switched off (1.11 scenes leave combiners on them).
        int units = GL.GetInteger(GetPName.MaxTextureUnits);
        for (int unit = units - 1; unit >= 0; unit--)
        {
            GL.ActiveTexture(TextureUnit.Texture0 + unit);
            DisableTexturing();
        }
        if (font < 0) LoadFont();

        GL.MatrixMode(MatrixMode.Texture);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.MatrixMode(MatrixMode.Projection);
        GL.PushMatrix();
        GL.LoadIdentity();
        GL.Ortho(0, width, height, 0, -1, 1); // one unit per pixel, y down, as in the 1.8.12 UI
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PushMatrix();
        GL.LoadIdentity();

        GL.Viewport(0, 0, width, height);
        foreach (var cap in new[] { EnableCap.Lighting, EnableCap.DepthTest, EnableCap.CullFace, EnableCap.Fog,
                     EnableCap.StencilTest, EnableCap.ScissorTest, EnableCap.PolygonStipple, EnableCap.ColorLogicOp,
                     EnableCap.PolygonOffsetFill, EnableCap.ColorMaterial, EnableCap.Blend, EnableCap.AlphaTest })
            GL.Disable(cap);
        for (int plane = 0; plane < 6; plane++) GL.Disable(EnableCap.ClipPlane0 + plane);
        GL.PolygonMode(MaterialFace.FrontAndBack, OpenTK.Graphics.OpenGL.PolygonMode.Fill);
        GL.ColorMask(true, true, true, true);
        GL.ShadeModel(ShadingModel.Flat);
    }

    static void EndPass()
    {
        GL.MatrixMode(MatrixMode.Modelview);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Projection);
        GL.PopMatrix();
        GL.MatrixMode(MatrixMode.Texture);
        GL.PopMatrix();
        GL.PopClientAttrib();
        GL.PopAttrib(); // matrix mode, active unit, enables, binding, colour, viewport: all as the scene left them
    }

    static void DisableTexturing()
    {
        foreach (var cap in new[] { EnableCap.Texture1D, EnableCap.Texture2D, EnableCap.Texture3DExt, EnableCap.TextureCubeMap,
                     EnableCap.TextureGenS, EnableCap.TextureGenT, EnableCap.TextureGenR, EnableCap.TextureGenQ })
            GL.Disable(cap);
    }

    void LoadFont()
    {
        // A buffer bound for pixel unpacking would turn the upload's pointer into an offset.
        int unpack = GL.GetInteger(GetPName.PixelUnpackBufferBinding);
        GL.BindBuffer(BufferTarget.PixelUnpackBuffer, 0);
        textures.Initialize();
        font = textures.LoadTexture("Assets/font.png", useNearestFiltering: true);
        GL.BindBuffer(BufferTarget.PixelUnpackBuffer, unpack);
    }

    /// <summary>Deletes the font texture; needs the context it was drawn in to be current.</summary>
    public void Dispose()
    {
        if (font < 0) return;
        textures.UnloadTexture(font);
        textures.Shutdown();
        font = -1;
    }
}
