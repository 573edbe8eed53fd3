using OpenTK.Graphics.OpenGL;

namespace GameHosting;

/// <summary>Turns the GL error flags into an exception: every GL error is a failure.</summary>
public static class GLCheck
{
    public static void ThrowIfError(string where)
    {
        var errors = Drain();
        if (errors.Count > 0)
            throw new GLErrorException($"OpenGL error after {where}: {string.Join(", ", errors)}");
    }

    /// <summary>Reads the error flags until GL says NoError, leaving them clear; the errors in the order GL gave them.</summary>
    public static List<ErrorCode> Drain()
    {
        var errors = new List<ErrorCode>();
        // GetError returns one flag at a time; a bounded loop in case a broken driver never clears it.
        for (var error = GL.GetError(); error != ErrorCode.NoError && errors.Count < 16; error = GL.GetError())
            errors.Add(error);
        return errors;
    }
}
