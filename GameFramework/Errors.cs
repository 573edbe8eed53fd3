namespace GameFramework;

/// <summary>A mistake in what the user asked for (an unknown scene, a bad size, a broken file): exit code 2.</summary>
public sealed class UserError(string message) : Exception(message);

/// <summary>Something missing from the machine (libOSMesa, an X display): exit code 1.</summary>
public sealed class EnvironmentError(string message) : Exception(message);

/// <summary>OpenGL reported errors while a scene ran.</summary>
public sealed class GLErrorException(string message) : Exception(message);
