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
        figure img{max-width:400px;border:1px solid #999;display:block;image-rendering:pixelated;cursor:zoom-in}
        figure.zoom img{max-width:none;width:auto;height:auto;cursor:zoom-out}
        figure.compare .stack{position:relative;display:inline-block}
        figure.compare img.over{position:absolute;top:0;left:0;clip-path:inset(0 calc(100% - var(--cut)) 0 0)}
        figure.compare.flicker img.over{clip-path:none;animation:flicker 1s steps(1) infinite}
        @keyframes flicker{50%{opacity:0}}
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

    /// <summary>
    /// One frame as a figure (the one figure builder: the gallery, the check report and the golden failures use it):
    /// the image at <paramref name="src"/> (relative to the page) with its caption, or a dashed box saying it is missing
    /// when <paramref name="src"/> is null. A click on the image zooms it (to its own size, or what the page's style
    /// says) and back. With <paramref name="under"/>, a second image lies beneath the first, the same size: a slider
    /// uncovers it from the right and "flicker" alternates the two, so a one-pixel difference shows.
    /// </summary>
    public static string Figure(string? src, string caption, string alt, (string Src, string Alt)? under = null)
    {
        const string Zoom = " onclick=\"this.closest('figure').classList.toggle('zoom')\"";
        if (src == null) return $"<figure><div class=missing>no {Encode(alt)}</div><figcaption>{Encode(caption)}</figcaption></figure>";
        if (under is not { } below)
            return $"<figure><img src=\"{Encode(src)}\" alt=\"{Encode(alt)}\" loading=lazy{Zoom}><figcaption>{Encode(caption)}</figcaption></figure>";
        return $"<figure class=compare><div class=stack style=\"--cut:100%\"><img src=\"{Encode(below.Src)}\" alt=\"{Encode(below.Alt)}\" loading=lazy{Zoom}>"
            + $"<img class=over src=\"{Encode(src)}\" alt=\"{Encode(alt)}\" loading=lazy{Zoom}></div>"
            + $"<figcaption>{Encode(caption)} <input type=range min=0 max=100 value=100 aria-label=\"{Encode(alt)} / {Encode(below.Alt)}\" "
            + "oninput=\"this.closest('figure').querySelector('.stack').style.setProperty('--cut',this.value+'%')\"> "
            + "<label><input type=checkbox onchange=\"this.closest('figure').classList.toggle('flicker',this.checked)\"> flicker</label></figcaption></figure>";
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
