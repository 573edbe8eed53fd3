namespace GameFramework;

/// <summary>OpenGL reported errors while a scene ran (<see cref="Hosting.GLCheck"/>).</summary>
public sealed class GLErrorException(string message) : InvalidOperationException(message);
