using GameFramework;

namespace GameApplication.Chapters.C08_TextureMapping;

/// <summary>
/// 1.8.9 "Putting it all together" and the sections after it: the book's <c>TexturedPlanes</c> scene, one
/// instance per stage (grid, white quad, taxi, white houses, textured houses, blending, wrong order, sorted,
/// mipmaps, repeat, UI). No lighting. The drawing lives in <see cref="TexturedPlanesWorld"/>.
/// </summary>
public sealed class TexturedPlanes(TexturedPlanesStage stage) : Game
{
    readonly TexturedPlanesWorld world = new(stage);

    public override void Initialize()
    {
        base.Initialize();
        TextureManager.Instance.Initialize();
        world.Initialize();
    }

    public override void Resize(int width, int height)
    {
        base.Resize(width, height);
        TexturedPlanesWorld.SetProjection(width, height);
    }

    public override void Render()
    {
        TexturedPlanesWorld.LoadView();
        world.RenderWorld();
        world.RenderUI(Width, Height);
    }

    public override void Shutdown()
    {
        world.Shutdown();
        TextureManager.Instance.Shutdown();
        base.Shutdown();
    }
}
