using GameFramework;

namespace GameHosting;

/// <summary>
/// The one timestep of both hosts: a scene only ever sees <c>Update(1/60 s)</c>, so frame N (the render after
/// N updates) is the same picture offscreen and in the window. The offscreen host calls <see cref="Step"/>
/// once per frame; the window hands over the real time that passed (<see cref="Advance"/>) and gets as many
/// whole steps as fit, or none while paused, where <see cref="RequestStep"/> advances exactly one.
/// </summary>
public sealed class FixedStepLoop(SceneDriver driver)
{
    public const float Timestep = SceneDriver.FixedTimestep;

    /// <summary>Slow motion runs the scene at this fraction of real time (still in whole 1/60 s steps).</summary>
    public const double SlowMotionSpeed = 0.25;

    /// <summary>
    /// At most this many steps per <see cref="Advance"/>: after a stall (a breakpoint, a dragged window) the
    /// scene resumes instead of racing through the missed time.
    /// </summary>
    public const int MaxCatchUpSteps = 5;

    double pendingSeconds;
    int requestedSteps;

    public SceneDriver Driver { get; } = driver;

    /// <summary>The number of the frame the next render shows: how many steps have run.</summary>
    public int Frame => Driver.Updates;

    public bool Paused { get; set; }
    public bool SlowMotion { get; set; }

    /// <summary>After every step, with its input: a host keeping a second scene in step (the reference beside a student's).</summary>
    public event Action<InputFrame>? Stepped;

    /// <summary>One update of exactly <see cref="Timestep"/> with the given input.</summary>
    public void Step(InputFrame input)
    {
        Driver.Update(Timestep, input);
        Stepped?.Invoke(input);
    }

    /// <summary>Asks for exactly one step at the next <see cref="Advance"/>, also while paused.</summary>
    public void RequestStep() => requestedSteps++;

    /// <summary>
    /// Lets <paramref name="realSeconds"/> of real time pass and runs the whole steps that fit (a quarter as
    /// many in slow motion; none while paused) plus any requested ones. <paramref name="nextInput"/> is asked
    /// once per step, so a key tapped between two updates is seen by exactly one step.
    /// </summary>
    /// <returns>How many steps ran.</returns>
    public int Advance(double realSeconds, Func<InputFrame> nextInput)
    {
        int steps = 0;
        if (Paused) pendingSeconds = 0; // time spent paused is not owed to the scene afterwards
        else
        {
            pendingSeconds += realSeconds * (SlowMotion ? SlowMotionSpeed : 1.0);
            // A whole step is due once the time reaches it; the small slack absorbs the frame-to-frame jitter of
            // a 60 Hz timer whose ticks are a hair under 1/60 s.
            while (pendingSeconds >= Timestep * 0.999 && steps < MaxCatchUpSteps)
            {
                Step(nextInput());
                pendingSeconds -= Timestep;
                steps++;
            }
            if (steps == MaxCatchUpSteps) pendingSeconds = 0;
        }
        for (; requestedSteps > 0; requestedSteps--, steps++) Step(nextInput());
        return steps;
    }
}
