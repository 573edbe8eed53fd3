using GameApplication;
using GameApplication.WindowExtras;
using GameFramework;
using OpenTK.Input;

namespace Tests.Window;

/// <summary>
/// Key presses are events, each delivered once however many arrive between two frames: bursts fed into the
/// window's queue inside one tick, to the game's buffered input (no window) and to the companion's own keys
/// (a real window under Xvfb).
/// </summary>
// The window runs its scene in this process, with the process's one texture and mesh manager, which the
// offscreen fixtures on the other thread use too: it runs alone.
[NonParallelizable]
public class KeyBurstTests
{
    static void Tap(WindowInput input, Key key)
    {
        input.Press(key);
        input.Release(key);
    }

    /// <summary>How many steps of the game saw <paramref name="key"/> pressed (an edge) over <paramref name="steps"/> steps.</summary>
    static int PressesSeen(WindowInput input, Key key, int steps)
    {
        var manager = new InputManager();
        int seen = 0;
        for (int i = 0; i < steps; i++)
        {
            manager.Update(input.ForGame(hostHasKeys: false));
            if (manager.KeyPressed(key)) seen++;
        }
        return seen;
    }

    [Test]
    public void FourTapsBeforeOneStepAreFourPressesOfTheGame()
    {
        var input = new WindowInput();
        for (int i = 0; i < 4; i++) Tap(input, Key.Space);
        Assert.That(PressesSeen(input, Key.Space, 20), Is.EqualTo(4));
    }

    [Test]
    public void AHeldKeyIsOnePressAndStaysDown()
    {
        var input = new WindowInput();
        input.Press(Key.Up);
        var manager = new InputManager();
        int presses = 0;
        for (int i = 0; i < 10; i++)
        {
            manager.Update(input.ForGame(hostHasKeys: false));
            if (manager.KeyPressed(Key.Up)) presses++;
            Assert.That(manager.KeyDown(Key.Up), Is.True, $"step {i}: held");
        }
        Assert.That(presses, Is.EqualTo(1));
    }

    [Test]
    public void InterleavedBurstsKeepEveryKeysPresses()
    {
        var input = new WindowInput();
        foreach (var key in new[] { Key.A, Key.B, Key.A, Key.A, Key.B })
            Tap(input, key);
        var manager = new InputManager();
        int a = 0, b = 0;
        for (int i = 0; i < 20; i++)
        {
            manager.Update(input.ForGame(hostHasKeys: false));
            if (manager.KeyPressed(Key.A)) a++;
            if (manager.KeyPressed(Key.B)) b++;
        }
        Assert.That((a, b), Is.EqualTo((3, 2)));
    }

    [Test]
    public void TheHostsKeysArePressesOnlyOfTheHost()
    {
        var input = new WindowInput();
        Tap(input, Key.Period);
        Tap(input, Key.F12);
        Assert.That(input.ForGame(hostHasKeys: false).Keys, Is.Empty);
        Assert.That(input.TakeHostEvents().Select(e => e.Key), Is.EqualTo(new[] { Key.Period, Key.F12 }));
        Assert.That(input.TakeHostEvents(), Is.Empty, "each event is handed out once");
    }

    [Test]
    public void BurstsInsideOneFrameReachTheBrowserAndTheLoopEachOnce()
    {
        using var window = TestWindow.Open("primitives-sample");
        try
        {
            // 5 x `.` in one frame: paused, five steps.
            for (int i = 0; i < 5; i++) Tap(window.Input, Key.Period);
            window.Tick(0);
            Assert.That(window.Loop!.Frame, Is.EqualTo(5), "five `.` step five frames");

            Tap(window.Input, Key.F2);
            window.Tick(0);
            Assert.That(window.Navigator.Browsing, Is.True);
            var browser = window.Navigator.Browser;
            int start = browser.Cursor;
            for (int i = 0; i < 4; i++) Tap(window.Input, Key.Down);
            window.Tick(0);
            Assert.That(browser.Cursor, Is.EqualTo(start + 4), "4 x Down move 4 rows");

            foreach (char c in "snow") window.Input.Type(c);
            for (int i = 0; i < 3; i++) Tap(window.Input, Key.BackSpace);
            window.Tick(0);
            Assert.That(browser.Filter, Is.EqualTo("s"), "typed 'snow', then 3 x BackSpace delete 3");

            Tap(window.Input, Key.Escape);
            Tap(window.Input, Key.Escape);
            window.Tick(0);
            // The close the second Escape asked for comes back from the X server as an event: process events until it
            // arrives (at most five seconds; one pass is not always enough on a loaded machine).
            window.ProcessEvents();
            for (int i = 0; i < 250 && !window.IsExiting; i++) { Thread.Sleep(20); window.ProcessEvents(); }
            Assert.That((window.Navigator.Browsing, window.IsExiting), Is.EqualTo((false, true)), "Escape Escape closes the browser and quits");
        }
        finally
        {
            window.StopScene();
        }
    }
}
