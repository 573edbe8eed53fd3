using System.CommandLine;
using System.CommandLine.Parsing;
using System.Globalization;
using GameHosting;

namespace GameApplication.Cli;

/// <summary>
/// Numeric options with a documented range, parsed the same way in every command: culture-invariant, and a bad
/// value is one line naming the option and the value ("--frame 99999999 is outside 0..100000"), never a CLR type
/// name such as System.Nullable`1[System.Int32].
/// </summary>
public static class OptionValues
{
    /// <summary>The last frame a command renders: 100000 updates of 1/60 s, about 28 minutes of scene time.</summary>
    public const int MaxFrame = 100_000;

    /// <summary>The book's window, and every command's default image size.</summary>
    public const string DefaultSize = "800x600";

    /// <summary>A <c>--size WxH</c> value.</summary>
    /// <exception cref="UserError">Not of the form WxH with sides in 1..<see cref="OffscreenContext.MaxSize"/>.</exception>
    public static (int Width, int Height) Size(string text)
    {
        var parts = text.ToLowerInvariant().Split('x');
        if (parts.Length == 2 && int.TryParse(parts[0], NumberStyles.None, CultureInfo.InvariantCulture, out int w)
            && int.TryParse(parts[1], NumberStyles.None, CultureInfo.InvariantCulture, out int h))
        {
            if (w < 1 || h < 1 || w > OffscreenContext.MaxSize || h > OffscreenContext.MaxSize)
                throw new UserError($"--size {text}: width and height must be 1..{OffscreenContext.MaxSize}");
            return (w, h);
        }
        throw new UserError($"--size '{ExitCodes.OneLine(text)}' is not WxH (for example {DefaultSize})");
    }

    public static Option<int> Int(string name, string description, int min, int max, int defaultValue) =>
        new(name) { Description = $"{description} ({Range(min, max)})", CustomParser = r => ParseInt(r, name, min, max), DefaultValueFactory = _ => defaultValue };

    public static Option<int?> OptionalInt(string name, string description, int min, int max) =>
        new(name) { Description = $"{description} ({Range(min, max)})", CustomParser = r => r.Tokens.Count == 0 ? null : ParseInt(r, name, min, max) };

    /// <summary>A repeatable whole-number option (<c>--frame 0 --frame 30</c>).</summary>
    public static Option<int[]> Ints(string name, string description, int min, int max) =>
        new(name)
        {
            Description = $"{description} ({Range(min, max)})",
            AllowMultipleArgumentsPerToken = false,
            CustomParser = r => [.. r.Tokens.Select(t => ParseInt(r, name, min, max, t.Value))],
        };

    /// <summary>Seconds in (<paramref name="min"/>, <paramref name="max"/>]: NaN, infinities and 1e300 are refused, not overflowed.</summary>
    public static Option<double> Seconds(string name, string description, double min, double max, double defaultValue) =>
        new(name)
        {
            Description = $"{description} (seconds, {Format(min)} to {Format(max)})",
            DefaultValueFactory = _ => defaultValue,
            CustomParser = r =>
            {
                string text = r.Tokens.Count > 0 ? r.Tokens[^1].Value : "";
                if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || !double.IsFinite(value))
                    r.AddError($"{name} '{Shown(text)}' is not a number of seconds");
                else if (value < min || value > max)
                    r.AddError($"{name} {Shown(text)} is outside {Format(min)}..{Format(max)} seconds");
                return value;
            },
        };

    static int ParseInt(ArgumentResult r, string name, int min, int max, string? token = null)
    {
        string text = token ?? (r.Tokens.Count > 0 ? r.Tokens[^1].Value : "");
        if (!long.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out long value))
        {
            r.AddError($"{name} '{Shown(text)}' is not a whole number");
            return min;
        }
        if (value < min || value > max)
        {
            r.AddError($"{name} {value.ToString(CultureInfo.InvariantCulture)} is outside {Range(min, max)}");
            return min;
        }
        return (int)value;
    }

    static string Range(int min, int max) => $"{min.ToString(CultureInfo.InvariantCulture)}..{max.ToString(CultureInfo.InvariantCulture)}";

    static string Format(double value) => value.ToString("0.###", CultureInfo.InvariantCulture);

    /// <summary>The user's text as typed, made printable and kept short.</summary>
    static string Shown(string text)
    {
        string line = ExitCodes.OneLine(text);
        return line.Length <= 40 ? line : line[..40] + "…";
    }

    /// <summary>
    /// An output path given by the user, checked before anything is rendered: not empty, and its folder creatable
    /// and writable. <paramref name="isFolder"/>: the path is a folder to fill, not a file.
    /// </summary>
    /// <exception cref="UserError">The path is empty, names the wrong kind of thing, or cannot be written; the option is named.</exception>
    public static string CheckOutput(string option, string? path, bool isFolder)
    {
        if (string.IsNullOrWhiteSpace(path)) throw new UserError($"{option} is empty: give a {(isFolder ? "folder" : "file")} name");
        string full;
        try { full = Path.GetFullPath(path); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException)
        {
            throw new UserError($"{option} '{Shown(path)}' is not a usable path");
        }
        if (isFolder && File.Exists(full)) throw new UserError($"{option} {path}: is a file, not a folder");
        if (!isFolder && Directory.Exists(full)) throw new UserError($"{option} {path}: is a folder, not a file");
        string folder = isFolder ? full : Path.GetDirectoryName(full)!;
        string probe = Path.Combine(folder, $".write-test-{Environment.ProcessId}");
        try
        {
            Directory.CreateDirectory(folder);
            File.WriteAllBytes(probe, []);
            File.Delete(probe);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UserError($"{option} {path}: cannot write there ({ExitCodes.OneLine(e.Message)})");
        }
        return path;
    }
}
