using System.Text;
using System.Text.Json;
using GameFramework;
using GameHosting;
using OpenTK.Input;

namespace GradingWorker;

/// <summary>
/// What the grader asks of a worker: the student's exercises to render, each at its golden frames with the
/// reference's input script. Sent as one JSON line on the worker's standard input (the worker knows nothing of the
/// catalogue: the catalogue lives with the reference scenes).
/// </summary>
public sealed record WorkerJob(int Width, int Height, IReadOnlyList<JobExercise> Exercises);

/// <param name="Input">The input from update 1 on, where it changes: each entry holds until the next (null: no input).</param>
public sealed record JobExercise(string Id, int[] Frames, IReadOnlyList<ScriptedInput>? Input)
{
    /// <summary>The exercise as the worker needs it: <paramref name="script"/> sampled at every update up to the last frame.</summary>
    public static JobExercise Of(string id, int[] frames, InputScript? script)
    {
        if (script == null) return new(id, frames, null);
        var input = new List<ScriptedInput>();
        var previous = new ScriptedInput(0, [], [], 0, 0);
        for (int update = 1; update <= frames.Max(); update++)
        {
            var frame = script.FrameAt(update);
            var now = new ScriptedInput(update, [.. frame.Keys.Select(k => (int)k).Order()], [.. frame.Buttons.Select(b => (int)b).Order()], frame.MouseX, frame.MouseY);
            if (now.Keys.SequenceEqual(previous.Keys) && now.Buttons.SequenceEqual(previous.Buttons) && (now.MouseX, now.MouseY) == (previous.MouseX, previous.MouseY)) continue;
            input.Add(previous = now);
        }
        return new(id, frames, input);
    }

    /// <summary>The script again: each entry's keys and buttons held until the next entry, the mouse moved there.</summary>
    public InputScript? Script()
    {
        if (Input == null) return null;
        var script = new InputScript();
        for (int i = 0; i < Input.Count; i++)
        {
            var at = Input[i];
            int until = i + 1 < Input.Count ? Input[i + 1].Update - 1 : int.MaxValue;
            foreach (var key in at.Keys) script.Hold((Key)key, at.Update, until);
            foreach (var button in at.Buttons) script.HoldButton((MouseButton)button, at.Update, until);
            script.MoveMouse(at.Update, at.Update, at.MouseX, at.MouseY, at.MouseX, at.MouseY);
        }
        return script;
    }
}

public sealed record ScriptedInput(int Update, int[] Keys, int[] Buttons, int MouseX, int MouseY);

/// <summary>
/// One message of the worker's channel: a header line of JSON; a <see cref="Events.Frame"/> is followed by exactly
/// width × height × 4 bytes of RGBA, top row first.
/// </summary>
/// <param name="Event">One of <see cref="Events"/>.</param>
/// <param name="Kind">With a result's <see cref="Failure"/>: one of <see cref="FailureKinds"/> (none: the scene crashed).</param>
public sealed record WorkerMessage(string Event, string? Id = null, string? Student = null, string? Failure = null, int Frame = -1, string[]? Ids = null,
    string? Kind = null);

/// <summary>What a failed result counts as, for the grader's outcomes.</summary>
public static class FailureKinds
{
    /// <summary>not-submitted: no class is marked with the exercise's id; fail: the class cannot be used, or left an OpenGL error.</summary>
    public const string NotSubmitted = "not-submitted", Fail = "fail";
}

/// <summary>The events, in the order a worker sends them.</summary>
public static class Events
{
    /// <summary>ready: this machine renders offscreen (sent before any of the student's code is loaded); environment: it cannot.</summary>
    public const string Ready = "ready", Environment = "environment";

    /// <summary>marked: the ids the student's assembly marks; refused: the assembly cannot be loaded (why).</summary>
    public const string Marked = "marked", Refused = "refused";

    /// <summary>start: an exercise begins; frame: one of its frames; result: it is done (or why it failed).</summary>
    public const string Start = "start", Frame = "frame", Result = "result";

    public static readonly string[] All = [Ready, Environment, Marked, Refused, Start, Frame, Result];
}

/// <summary>The worker's side of the channel: whole messages, one writer at a time.</summary>
public sealed class ChannelWriter(Stream stream)
{
    public void Send(WorkerMessage message, byte[]? pixels = null)
    {
        var header = Encoding.UTF8.GetBytes(JsonSerializer.Serialize(message) + "\n");
        lock (stream)
        {
            stream.Write(header);
            if (pixels != null) stream.Write(pixels);
            stream.Flush();
        }
    }
}

/// <summary>What a worker sent that the protocol does not allow: the exercise it was on fails with it.</summary>
public sealed class ProtocolViolation(string message) : Exception(message);

/// <summary>
/// The grader's side of the channel. Nothing the worker sends can make it hold more than one header line of
/// <see cref="MaxLine"/> bytes and one frame of the job's size: a longer line, bytes that are not JSON, an event it
/// does not know or a frame cut short is a <see cref="ProtocolViolation"/>.
/// </summary>
public sealed class ChannelReader(Stream stream, int frameBytes)
{
    public const int MaxLine = 64 * 1024;
    readonly byte[] line = new byte[MaxLine];

    /// <returns>The next message and, for a frame, its pixels; null when the worker closed the channel between messages.</returns>
    /// <exception cref="ProtocolViolation">The bytes are not a message.</exception>
    public (WorkerMessage Message, byte[]? Pixels)? Read()
    {
        int length = 0;
        while (true)
        {
            int b = stream.ReadByte();
            if (b < 0)
            {
                if (length == 0) return null;
                throw new ProtocolViolation("the channel ended inside a message");
            }
            if (b == '\n') break;
            if (length == MaxLine) throw new ProtocolViolation($"a message longer than {MaxLine} bytes");
            line[length++] = (byte)b;
        }
        WorkerMessage? message;
        try { message = JsonSerializer.Deserialize<WorkerMessage>(line.AsSpan(0, length)); }
        catch (JsonException) { message = null; }
        if (message == null || !Events.All.Contains(message.Event))
            throw new ProtocolViolation($"not a message: {Quote(Encoding.UTF8.GetString(line, 0, Math.Min(length, 80)))}");
        if (message.Event != Events.Frame) return (message, null);
        var pixels = new byte[frameBytes];
        try { stream.ReadExactly(pixels); }
        catch (EndOfStreamException) { throw new ProtocolViolation($"frame {message.Frame} of {message.Id} is cut short"); }
        return (message, pixels);
    }

    static string Quote(string text) => "'" + MessageText.OneLine(text) + "'";
}
