using System.Text;

namespace GameApplication.Reports;

/// <summary>
/// The one CSV writer (the check report's summary.csv and the roster's roster.csv): RFC 4180 fields, and text that a
/// spreadsheet would run as a formula defused.
/// </summary>
public sealed class Csv
{
    readonly StringBuilder text = new();

    public Csv(params IEnumerable<string> header) => Row(header);

    /// <summary>One row; every value goes through <see cref="Field"/>.</summary>
    public Csv Row(params IEnumerable<string> values)
    {
        text.Append(string.Join(',', values.Select(Field))).Append("\r\n");
        return this;
    }

    /// <summary>
    /// A field as a spreadsheet reads it back unchanged and inert: a value starting with <c>=</c>, <c>+</c>, <c>-</c>,
    /// <c>@</c>, a tab or a carriage return (which Excel, LibreOffice and Sheets would evaluate: a student's class name
    /// or exception message is the student's text) gets a leading apostrophe; a value with a comma, a quote, a line
    /// break or a leading or trailing space is quoted, its quotes doubled (RFC 4180).
    /// </summary>
    public static string Field(string value)
    {
        if (value.Length > 0 && value[0] is '=' or '+' or '-' or '@' or '\t' or '\r') value = "'" + value;
        bool quote = value.AsSpan().IndexOfAny(",\"\r\n") >= 0 || (value.Length > 0 && (value[0] == ' ' || value[^1] == ' '));
        return quote ? $"\"{value.Replace("\"", "\"\"", StringComparison.Ordinal)}\"" : value;
    }

    public override string ToString() => text.ToString();
}
