using GameFramework;

namespace GameApplication.Chapters.C03_Window;

/// <summary>
/// 1.3.2 Using callbacks: the window's Render clears to CadetBlue and swaps buffers; the game draws
/// nothing yet ("TODO: Render your game here"). The host does the clear, so this scene is empty.
/// </summary>
public sealed class ClearWindow : Game
{
}
