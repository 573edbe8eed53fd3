using GameFramework;
using GameHosting;

namespace GameApplication;

/// <summary>A mistake in what the user asked for (an unknown scene, a bad option value, a broken file): exit code 2.</summary>
public sealed class UserError(string message) : Exception(message);

/// <summary>Something missing from the machine (libOSMesa, an X display): exit code 1.</summary>
public sealed class EnvironmentError(string message) : Exception(message);

/// <summary>
/// How the command line reports what went wrong: the library throws standard exceptions (an argument out of
/// range, a file that is not valid OBJ or PNG, a missing file, a missing native library) with a message that
/// names the file, line or argument; here they become one clean line on stderr and an exit code.
/// </summary>
public static class ExitCodes
{
    public const int Success = 0, Failure = 1, Usage = 2, Interrupted = 130;

    /// <summary>The exit code for <paramref name="e"/>, or null for an exception that is a bug of ours (it keeps its trace).</summary>
    public static int? Of(Exception e) => e switch
    {
        UserError or GradingWorker.SubmissionError => Usage,
        EnvironmentError => Failure,
        OperationCanceledException => Interrupted,
        // What the user gave: a file that is missing, unreadable or not what it claims, an argument out of range.
        ArgumentException or InvalidDataException or IOException or UnauthorizedAccessException => Usage,
        // What the machine lacks or does wrong: a native library, an OpenGL that reports errors.
        DllNotFoundException or EntryPointNotFoundException or GLErrorException => Failure,
        GameHosting.OffscreenUnavailableException => Failure,
        _ => null,
    };

    /// <summary>"error: …" on one line, whatever the message holds (text from files may carry NULs or newlines).</summary>
    public static string Line(Exception e) => "error: " + OneLine(e.Message);

    /// <summary>One printable line (see <see cref="MessageText.OneLine"/>).</summary>
    public static string OneLine(string text) => MessageText.OneLine(text);
}
