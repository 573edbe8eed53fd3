using System.Drawing;
using GameFramework.Imaging;
using OpenTK.Graphics.OpenGL;

namespace GameFramework;

/// <summary>
/// Reference-counted 2-D textures (book 1.8 and "Resource Management"). <see cref="LoadTexture"/> hands
/// out a handle, the index of the texture's slot; loading the same file again returns the same handle and
/// adds a reference, <see cref="UnloadTexture"/> drops one and deletes the GL texture at zero, freeing the
/// slot for the next load. PNGs are decoded by <see cref="Png"/> to RGBA with the top row first and
/// uploaded as <c>UnsignedByte</c>, so <c>GL.TexCoord2(0, 0)</c> is the image's top-left corner, as in the book.
/// </summary>
/// <remarks>
/// Fixes to the book's manager: a freed slot is really reused (the book matched the stale path of an
/// unloaded slot and returned a deleted texture), the upload type is <c>UnsignedByte</c> (not <c>Short</c>),
/// decoding uses StbImageSharp (System.Drawing's Bitmap does not work off Windows), misuse throws instead
/// of only printing. Relative paths are resolved against <see cref="AppContext.BaseDirectory"/>, where the
/// application's build copies <c>Assets/</c>.
/// </remarks>
public sealed class TextureManager
{
    // One per thread, as a GL context is current on one thread only and the handles it gives out belong to that
    // context: the grader renders a student's scene and the reference on threads of their own.
    [ThreadStatic] static TextureManager? instance;

    /// <summary>The shared manager the scenes use (the book's singleton), one for each thread's GL context.</summary>
    public static TextureManager Instance { get => instance ??= new(); private set => instance = value; }

    /// <summary>
    /// Makes <paramref name="manager"/> the one <see cref="Instance"/> returns and gives back the previous one: for a
    /// host that runs two scenes at once, each in its own GL context (a student's exercise beside the reference).
    /// </summary>
    public static TextureManager Use(TextureManager manager)
    {
        var previous = Instance;
        Instance = manager;
        return previous;
    }

    /// <summary>Images larger than this on a side get a warning: they cost a lot of memory and old cards refuse them.</summary>
    public const int LargeSize = 2048;

    sealed class TextureInstance
    {
        public int GLHandle = -1;
        public string Path = string.Empty;
        public int RefCount;
        public int Width;
        public int Height;
    }

    readonly List<TextureInstance?> managedTextures = [];
    bool isInitialized;

    /// <summary>Where warnings go (non-power-of-two sizes, references still held at shutdown).</summary>
    public TextWriter Warnings { get; set; }

    /// <param name="warnings">Where warnings go; <see cref="Console.Error"/> when null.</param>
    public TextureManager(TextWriter? warnings = null)
    {
        Warnings = warnings ?? Console.Error;
    }

    public bool IsInitialized => isInitialized;

    /// <summary>How many distinct textures are loaded now.</summary>
    public int LoadedCount => managedTextures.Count(t => t != null);

    /// <summary>Starts the manager; needs a current GL context for the loads that follow.</summary>
    public void Initialize()
    {
        if (isInitialized)
        {
            // A previous scene did not shut down (e.g. it threw in Initialize); its context is gone, so its
            // textures can only be forgotten.
            Warning($"texture manager initialized twice; forgetting {LoadedCount} texture(s) of the previous session");
            managedTextures.Clear();
        }
        isInitialized = true;
    }

    /// <summary>Deletes every GL texture, warning about each one still referenced, and stops the manager.</summary>
    public void Shutdown()
    {
        InitCheck(nameof(Shutdown));
        foreach (var texture in managedTextures)
        {
            if (texture == null) continue;
            Warning($"texture still referenced {texture.RefCount} time(s) at shutdown: {texture.Path}");
            GL.DeleteTexture(texture.GLHandle);
        }
        managedTextures.Clear();
        isInitialized = false;
    }

    /// <summary>
    /// Loads a PNG (or returns the handle it already has, adding a reference).
    /// </summary>
    /// <param name="texturePath">Relative to the application folder (e.g. <c>Assets/houses.png</c>) or absolute.</param>
    /// <param name="useNearestFiltering">Nearest min and mag filters (sharp texels) instead of Linear.</param>
    /// <param name="generateMipmaps">Build the mip chain with <c>GL.GenerateMipmap</c> and filter with it
    /// (<c>LinearMipmapLinear</c>, or <c>NearestMipmapNearest</c> with nearest filtering).</param>
    /// <returns>The texture's handle for the other methods (not the GL name: see <see cref="GetGLHandle"/>).</returns>
    /// <exception cref="FileNotFoundException">The file is missing.</exception>
    /// <exception cref="InvalidDataException">The file is not a valid image, or too large for this GL; the message names it.</exception>
    public int LoadTexture(string texturePath, bool useNearestFiltering = false, bool generateMipmaps = false)
    {
        InitCheck(nameof(LoadTexture));
        if (string.IsNullOrEmpty(texturePath)) throw new ArgumentException("texture path is null or empty", nameof(texturePath));
        string fullPath = ResolvePath(texturePath);

        for (int i = 0; i < managedTextures.Count; i++)
        {
            if (managedTextures[i] is { } loaded && loaded.Path == fullPath)
            {
                loaded.RefCount += 1;
                return i;
            }
        }

        var texture = Upload(fullPath, useNearestFiltering, generateMipmaps);
        int free = managedTextures.IndexOf(null);
        if (free >= 0)
        {
            managedTextures[free] = texture;
            return free;
        }
        managedTextures.Add(texture);
        return managedTextures.Count - 1;
    }

    /// <summary>Drops one reference; at zero the GL texture is deleted and the handle becomes invalid.</summary>
    public void UnloadTexture(int textureId)
    {
        var texture = Get(textureId, nameof(UnloadTexture));
        texture.RefCount -= 1;
        if (texture.RefCount > 0) return;
        GL.DeleteTexture(texture.GLHandle);
        managedTextures[textureId] = null;
    }

    public int GetTextureWidth(int textureId) => Get(textureId, nameof(GetTextureWidth)).Width;
    public int GetTextureHeight(int textureId) => Get(textureId, nameof(GetTextureHeight)).Height;
    public Size GetTextureSize(int textureId)
    {
        var texture = Get(textureId, nameof(GetTextureSize));
        return new Size(texture.Width, texture.Height);
    }

    /// <summary>The GL texture name, for <c>GL.BindTexture(TextureTarget.Texture2D, …)</c>.</summary>
    public int GetGLHandle(int textureId) => Get(textureId, nameof(GetGLHandle)).GLHandle;

    /// <summary>How many references the handle holds now.</summary>
    public int GetReferenceCount(int textureId) => Get(textureId, nameof(GetReferenceCount)).RefCount;

    /// <summary>A relative path is taken from the application's folder, where the build copies <c>Assets/</c>.</summary>
    public static string ResolvePath(string path) =>
        Path.GetFullPath(Path.IsPathRooted(path) ? path : Path.Combine(AppContext.BaseDirectory, path));

    public static bool IsPowerOfTwo(int x) => x > 0 && (x & (x - 1)) == 0;

    TextureInstance Upload(string fullPath, bool nearest, bool mipmaps)
    {
        var image = Png.Read(fullPath);
        GL.GetInteger(GetPName.MaxTextureSize, out int maxSize);
        if (image.Width > maxSize || image.Height > maxSize)
            throw new InvalidDataException($"{fullPath}: {image.Width}x{image.Height} is larger than this OpenGL's maximum texture size {maxSize}");
        if (!IsPowerOfTwo(image.Width) || !IsPowerOfTwo(image.Height))
            Warning($"{fullPath}: size {image.Width}x{image.Height} is not a power of two (OpenGL 1.x needs power-of-two textures)");
        if (image.Width > LargeSize || image.Height > LargeSize)
            Warning($"{fullPath}: size {image.Width}x{image.Height} is larger than {LargeSize} on a side");

        int id = GL.GenTexture();
        GL.BindTexture(TextureTarget.Texture2D, id);
        // Filters before the upload; without a min filter that needs no mipmaps the texture is incomplete.
        var min = mipmaps
            ? (nearest ? TextureMinFilter.NearestMipmapNearest : TextureMinFilter.LinearMipmapLinear)
            : (nearest ? TextureMinFilter.Nearest : TextureMinFilter.Linear);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)min);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter,
            (int)(nearest ? TextureMagFilter.Nearest : TextureMagFilter.Linear));
        // Rows go up top row first: row 0 of the file lands at t = 0, so TexCoord2(0, 0) is the top-left texel.
        GL.PixelStore(PixelStoreParameter.UnpackAlignment, 4);
        GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba, image.Width, image.Height, 0,
            OpenTK.Graphics.OpenGL.PixelFormat.Rgba, PixelType.UnsignedByte, image.Pixels);
        if (mipmaps) GL.GenerateMipmap(GenerateMipmapTarget.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, 0);
        return new TextureInstance { GLHandle = id, Path = fullPath, RefCount = 1, Width = image.Width, Height = image.Height };
    }

    TextureInstance Get(int textureId, string function)
    {
        InitCheck(function);
        if (textureId < 0 || textureId >= managedTextures.Count)
            throw new ArgumentOutOfRangeException(nameof(textureId), textureId,
                $"{function}: no texture handle {textureId} (handles 0..{managedTextures.Count - 1} exist)");
        return managedTextures[textureId]
            ?? throw new ArgumentException($"{function}: texture handle {textureId} was unloaded", nameof(textureId));
    }

    void InitCheck(string function)
    {
        if (!isInitialized) throw new InvalidOperationException($"TextureManager.{function} called before Initialize");
    }

    void Warning(string message) => Warnings.WriteLine($"warning: {message}");
}
