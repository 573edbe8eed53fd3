namespace GameFramework;

/// <summary>
/// One demo of the book (section 1.3.4, "static reference" style): the host calls these five methods
/// and clears the screen to CadetBlue before every <see cref="Render"/>. A scene takes time only from
/// <see cref="Update"/>, input only from <see cref="Input"/>, and must not change its state in Render.
/// </summary>
public abstract class Game
{
    /// <summary>Buffered input, given by the host before <see cref="Initialize"/>.</summary>
    public InputManager Input { get; set; } = new();

    /// <summary>The drawable size last passed to <see cref="Resize"/>.</summary>
    public int Width { get; private set; } = 1;
    public int Height { get; private set; } = 1;

    public virtual void Initialize() { }
    public virtual void Update(float dTime) { }
    public virtual void Render() { }

    /// <summary>Called after the host has set the viewport to the whole drawable area.</summary>
    public virtual void Resize(int width, int height)
    {
        Width = width;
        Height = height;
    }

    public virtual void Shutdown() { }
}
