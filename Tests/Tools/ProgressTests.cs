using GameApplication.Cli;

namespace Tests.Tools;

public class ProgressTests
{
    [Test]
    public void RedirectedOutputGetsOnlyTheResultLines()
    {
        var output = new StringWriter();
        using (var progress = new Progress("render", 2, output, interactive: false))
        {
            progress.Working("clear-window");
            progress.Step("renders/clear-window/frame-0.png");
            progress.Working("primitives-sample");
            progress.Step("renders/primitives-sample/frame-0.png");
        }
        Assert.That(output.ToString(), Is.EqualTo($"renders/clear-window/frame-0.png{Environment.NewLine}renders/primitives-sample/frame-0.png{Environment.NewLine}"));
    }

    [Test]
    public void ATerminalGetsABarRedrawnInPlaceAndErasedAtTheEnd()
    {
        var output = new StringWriter();
        var progress = new Progress("check", 4, output, interactive: true);
        progress.Working("culling");
        Assert.That(progress.BarText(), Is.EqualTo("check [..............................] 0/4 culling"));
        progress.Step("PASS  culling");
        Assert.That(progress.BarText(), Is.EqualTo("check [#######.......................] 1/4"));
        progress.Step();
        progress.Step();
        progress.Step();
        Assert.That(progress.BarText(), Is.EqualTo("check [##############################] 4/4"));
        progress.Dispose();

        string text = output.ToString();
        Assert.That(text, Does.Contain("\rcheck [..............................] 0/4 culling"), "the bar was drawn");
        Assert.That(Screen(text), Is.EqualTo(new[] { "PASS  culling", "" }),
            "what a terminal shows at the end: the result line, and the bar gone");
    }

    /// <summary>What a terminal shows after <paramref name="text"/>: \r returns to the line start, characters overwrite.</summary>
    static List<string> Screen(string text)
    {
        var lines = new List<System.Text.StringBuilder> { new() };
        int column = 0;
        foreach (char c in text.Replace(Environment.NewLine, "\n"))
        {
            if (c == '\r') column = 0;
            else if (c == '\n') { lines.Add(new()); column = 0; }
            else
            {
                var line = lines[^1];
                if (column < line.Length) line[column] = c; else line.Append(c);
                column++;
            }
        }
        return lines.Select(l => l.ToString().TrimEnd()).ToList();
    }

    [Test]
    public void StepsBeyondTheTotalDoNotOverfill()
    {
        var progress = new Progress("x", 1, new StringWriter(), interactive: true);
        progress.Step();
        progress.Step();
        Assert.That(progress.Done, Is.EqualTo(1));
    }
}
