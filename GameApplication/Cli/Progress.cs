using System.Globalization;
namespace GameApplication.Cli;

/// <summary>
/// Progress of a batch (<c>render --all</c>, <c>gallery</c>, <c>check --all</c>). On a terminal the result lines
/// scroll above a bar that is redrawn in place; when output is redirected (a log, a pipe, CI) only the result
/// lines are written, one per line, with no control characters.
/// </summary>
public sealed class Progress : IDisposable
{
    const int BarWidth = 30;

    readonly TextWriter output;
    readonly bool interactive;
    readonly string task;
    readonly int total;
    int done;
    string current = "";
    int drawnLength;

    /// <param name="task">What is being done, e.g. "render".</param>
    /// <param name="total">How many steps make up the batch.</param>
    /// <param name="output">Defaults to the console's standard output.</param>
    /// <param name="interactive">Draw the bar; defaults to whether standard output is a terminal.</param>
    public Progress(string task, int total, TextWriter? output = null, bool? interactive = null)
    {
        this.task = task;
        this.total = Math.Max(total, 0);
        this.output = output ?? Console.Out;
        // A bar only on the terminal itself: a writer handed in (a test, a log) gets the plain lines.
        this.interactive = interactive ?? (ReferenceEquals(this.output, Console.Out) && !Console.IsOutputRedirected);
        Draw();
    }

    public int Done => done;

    /// <summary>Shows what is being worked on now (on a terminal; nothing is written otherwise).</summary>
    public void Working(string item)
    {
        current = item;
        Draw();
    }

    /// <summary>One step finished; <paramref name="line"/>, when given, is its result line.</summary>
    public void Step(string? line = null)
    {
        done = Math.Min(done + 1, total);
        current = "";
        if (line != null) WriteLine(line);
        else Draw();
    }

    /// <summary>Writes a line above the bar without finishing a step (a warning, a summary).</summary>
    public void WriteLine(string line)
    {
        Erase();
        output.WriteLine(line);
        Draw();
    }

    /// <summary>The bar's text: "render [#########.....................]  3/10 clear-window".</summary>
    public string BarText()
    {
        int filled = total == 0 ? BarWidth : done * BarWidth / total;
        string bar = new string('#', filled) + new string('.', BarWidth - filled);
        string width = total.ToString(CultureInfo.InvariantCulture);
        return $"{task} [{bar}] {done.ToString(CultureInfo.InvariantCulture).PadLeft(width.Length)}/{width}" + (current.Length > 0 ? $" {current}" : "");
    }

    void Draw()
    {
        if (!interactive) return;
        string text = BarText();
        int columns = TerminalWidth();
        if (text.Length > columns - 1) text = text[..Math.Max(columns - 1, 0)];
        output.Write("\r" + text + (text.Length < drawnLength ? new string(' ', drawnLength - text.Length) + "\r" + text : ""));
        output.Flush();
        drawnLength = text.Length;
    }

    void Erase()
    {
        if (!interactive || drawnLength == 0) return;
        output.Write("\r" + new string(' ', drawnLength) + "\r");
        drawnLength = 0;
    }

    static int TerminalWidth()
    {
        // A terminal that reports no size (a bare pty) gets the classic 80 columns.
        try { return !Console.IsOutputRedirected && Console.WindowWidth > 0 ? Console.WindowWidth : 80; }
        catch (IOException) { return 80; }
    }

    /// <summary>Removes the bar, leaving only the result lines.</summary>
    public void Dispose()
    {
        Erase();
        output.Flush();
    }
}
