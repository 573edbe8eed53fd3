using System.Diagnostics;
using System.Globalization;
using System.Reflection;
using GameFramework;
using GameHosting;

namespace GradingWorker;

/// <summary>Why a scene failed, in one line the student can act on.</summary>
public static class Failures
{
    /// <summary>
    /// "threw InvalidOperationException: message (in MyScene.Update, MyScene.cs:12)": the exception a scene threw,
    /// located at the first frame of <paramref name="code"/> (the student's assembly) rather than at the runtime
    /// helper that raised it; without <paramref name="code"/>, at the first frame outside the runtime and the framework.
    /// </summary>
    public static string Explain(Exception e, Assembly? code)
    {
        while (e is TargetInvocationException or TypeInitializationException && e.InnerException != null) e = e.InnerException;
        if (e is GLErrorException) return MessageText.OneLine(e.Message);
        string located = Locate(e, code) is { } where ? $" (in {where})" : "";
        if (e is OutOfMemoryException)
            return $"ran out of memory: threw OutOfMemoryException{located} (allocating without end?)";
        return $"threw {e.GetType().Name}: {MessageText.OneLine(e.Message)}{located}";
    }

    /// <summary>An OpenGL error the scene left: it ran, wrongly (a FAIL, not a crash).</summary>
    public static bool IsGLError(Exception e)
    {
        while (e is TargetInvocationException or TypeInitializationException && e.InnerException != null) e = e.InnerException;
        return e is GLErrorException;
    }

    static string? Locate(Exception e, Assembly? code)
    {
        foreach (var frame in new StackTrace(e, fNeedFileInfo: true).GetFrames())
        {
            if (frame.GetMethod() is not { DeclaringType: { } type } method) continue;
            bool ours = code != null ? type.Assembly == code : !IsFramework(type.Assembly);
            if (!ours) continue;
            // A lambda or local function lives in a compiler-made nested class: name the class it was written in.
            var declared = type;
            while (declared.DeclaringType != null && declared.Name.StartsWith('<')) declared = declared.DeclaringType;
            string file = frame.GetFileName() is { Length: > 0 } name ? $", {Path.GetFileName(name)}:{frame.GetFileLineNumber().ToString(CultureInfo.InvariantCulture)}" : "";
            return $"{declared.Name}.{method.Name}{file}";
        }
        return e.TargetSite is { } site ? $"{site.DeclaringType?.Name}.{site.Name}" : null;
    }

    static bool IsFramework(Assembly assembly) =>
        assembly.GetName().Name is { } name && (name.StartsWith("System", StringComparison.Ordinal) || name.StartsWith("Microsoft", StringComparison.Ordinal)
            || name is "mscorlib" or "netstandard" or "OpenTK" || assembly == typeof(Game).Assembly);
}
