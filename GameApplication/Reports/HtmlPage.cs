using System.Globalization;
using System.Net;
using System.Text;

namespace GameApplication.Reports;

/// <summary>
/// The one way the companion writes its HTML pages (the gallery, the check report, the roster and the golden
/// failures): a UTF-8 document with the shared style, text that is always encoded, and frames shown as
/// figures side by side. Pages add markup only through <see cref="Raw"/>, built from <see cref="Encode"/>d text.
/// </summary>
public sealed class HtmlPage
{
    /// <summary>The style every page shares; a page adds its own rules with the constructor's <c>css</c>.</summary>
    public const string BaseCss = """
        body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;background:#fafafa}
        h2{border-bottom:2px solid #5f9ea0;padding-bottom:.2em;margin-top:1.6em}
        figure{display:inline-block;margin:0 8px 8px 0;vertical-align:top;text-align:center;font-size:.85em;color:#555}
        figure img{max-width:400px;border:1px solid #999;display:block;image-rendering:pixelated}
        .missing{width:400px;height:300px;border:1px dashed #999;display:flex;align-items:center;justify-content:center}
        .PASS{color:#080;font-weight:bold}.FAIL{color:#c00;font-weight:bold}.failed{color:#c00}
        table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}
        """;

    readonly StringBuilder html = new();

    public HtmlPage(string title, string css = "")
    {
        html.Append("<!doctype html><html lang=en><meta charset=utf-8>")
            .Append("<title>").Append(Encode(title)).Append("</title>")
            .Append("<style>").Append(BaseCss).Append(css).Append("</style>");
    }

    public static string Encode(string text) => WebUtility.HtmlEncode(text);

    /// <summary>Markup the page builds itself; every piece of text in it must have gone through <see cref="Encode"/>.</summary>
    public HtmlPage Raw(string markup)
    {
        html.Append(markup);
        return this;
    }

    public HtmlPage Heading(int level, string text, string? id = null)
    {
        html.Append(CultureInfo.InvariantCulture, $"<h{level}{(id == null ? "" : $" id=\"{Encode(id)}\"")}>{Encode(text)}</h{level}>");
        return this;
    }

    public HtmlPage Paragraph(string text)
    {
        html.Append("<p>").Append(Encode(text)).Append("</p>");
        return this;
    }

    /// <summary>One frame as a figure: the image at <paramref name="src"/> (relative to the page) with its caption,
    /// or a dashed box saying it is missing when <paramref name="src"/> is null.</summary>
    public static string Figure(string? src, string caption, string alt)
    {
        if (src == null) return $"<figure><div class=missing>no {Encode(alt)}</div><figcaption>{Encode(caption)}</figcaption></figure>";
        return $"<figure><a href=\"{Encode(src)}\"><img src=\"{Encode(src)}\" alt=\"{Encode(alt)}\"></a><figcaption>{Encode(caption)}</figcaption></figure>";
    }

    /// <summary>A path from <paramref name="fromFolder"/> to <paramref name="file"/>, with forward slashes, for a link.</summary>
    public static string Link(string fromFolder, string file) =>
        Path.GetRelativePath(Path.GetFullPath(fromFolder), Path.GetFullPath(file)).Replace('\\', '/');

    public override string ToString() => html + "</html>\n";

    /// <summary>Writes the page, creating its folder.</summary>
    /// <returns>The path written.</returns>
    /// <exception cref="IOException">The folder or file cannot be written.</exception>
    /// <exception cref="UnauthorizedAccessException">The folder or file cannot be written.</exception>
    public string Write(string path)
    {
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(path))!);
        File.WriteAllText(path, ToString(), new UTF8Encoding(false));
        return path;
    }
}
