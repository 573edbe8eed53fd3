namespace GameHosting;

/// <summary>OpenGL reported errors while a scene ran (<see cref="GLCheck"/>).</summary>
public sealed class GLErrorException(string message) : InvalidOperationException(message);
