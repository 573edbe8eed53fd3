using System.Globalization;
using System.Text;

namespace GameFramework;

/// <summary>Error messages are one printable line, even when they quote a file's bytes or another library's words.</summary>
public static class MessageText
{
    /// <summary>
    /// <paramref name="text"/> as one line: a newline or tab becomes a space, any other control character (NUL, an
    /// escape sequence) its \xNN escape, and it is cut to <paramref name="maxLength"/> characters with an ellipsis.
    /// </summary>
    public static string OneLine(string text, int maxLength = 2000)
    {
        var line = new StringBuilder(Math.Min(text.Length, maxLength + 8));
        foreach (char c in text.Trim())
        {
            if (line.Length >= maxLength) { line.Append('…'); break; }
            if (c is '\n' or '\r' or '\t') { if (line.Length > 0 && line[^1] != ' ') line.Append(' '); }
            else if (char.IsControl(c) || c is '\u2028' or '\u2029') line.Append(CultureInfo.InvariantCulture, $"\\x{(int)c:x2}");
            else line.Append(c);
        }
        return line.ToString();
    }
}
