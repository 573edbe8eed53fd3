using GameFramework;
using OpenTK.Input;
using GameHosting;

namespace Tests.Framework;

public class InputManagerTests
{
    static InputFrame With(params Key[] keys)
    {
        var frame = new InputFrame();
        frame.Keys.UnionWith(keys);
        return frame;
    }

    [Test]
    public void PressedAndReleasedAreEdges_BookSequence()
    {
        var input = new InputManager();
        input.Update(With(Key.Enter)); // frame 1: down
        Assert.Multiple(() => { Assert.That(input.KeyPressed(Key.Enter), Is.True); Assert.That(input.KeyDown(Key.Enter), Is.True); });
        input.Update(With(Key.Enter)); // frame 2: still down
        Assert.Multiple(() => { Assert.That(input.KeyPressed(Key.Enter), Is.False); Assert.That(input.KeyDown(Key.Enter), Is.True); });
        input.Update(With()); // frame 3: up
        Assert.Multiple(() => { Assert.That(input.KeyReleased(Key.Enter), Is.True); Assert.That(input.KeyUp(Key.Enter), Is.True); });
        input.Update(With()); // frame 4: still up
        Assert.That(input.KeyReleased(Key.Enter), Is.False);
    }

    [Test]
    public void AltEnterEdgeFiresOnceWhileHeld()
    {
        var input = new InputManager();
        int toggles = 0;
        for (int i = 0; i < 10; i++)
        {
            input.Update(With(Key.AltLeft, Key.Enter));
            if ((input.KeyDown(Key.AltLeft) || input.KeyDown(Key.AltRight)) && input.KeyPressed(Key.Enter)) toggles++;
        }
        Assert.That(toggles, Is.EqualTo(1));
    }

    [Test]
    public void MouseButtonsAndDelta()
    {
        var input = new InputManager();
        var script = new InputScript().Drag(2, 4, 100, 100, 130, 90);
        input.Update(script.FrameAt(1));
        Assert.That(input.MouseDown(MouseButton.Left), Is.False);
        input.Update(script.FrameAt(2));
        Assert.Multiple(() =>
        {
            Assert.That(input.MousePressed(MouseButton.Left), Is.True);
            Assert.That((input.MouseX, input.MouseY), Is.EqualTo((100, 100)));
        });
        input.Update(script.FrameAt(3));
        Assert.Multiple(() =>
        {
            Assert.That((input.MouseDeltaX, input.MouseDeltaY), Is.EqualTo((15, -5)));
            Assert.That(input.MouseDown(MouseButton.Left), Is.True);
        });
        input.Update(script.FrameAt(4));
        input.Update(script.FrameAt(5));
        Assert.Multiple(() =>
        {
            Assert.That(input.MouseReleased(MouseButton.Left), Is.True);
            Assert.That((input.MouseX, input.MouseY), Is.EqualTo((130, 90)), "the mouse stays where the drag ended");
            Assert.That(input.MouseDeltaX, Is.Zero);
        });
    }

    [Test]
    public void ScriptHoldsKeysOverInclusiveRange()
    {
        var script = new InputScript().Hold(Key.W, 1, 60);
        Assert.Multiple(() =>
        {
            Assert.That(script.FrameAt(1).Keys, Does.Contain(Key.W));
            Assert.That(script.FrameAt(60).Keys, Does.Contain(Key.W));
            Assert.That(script.FrameAt(61).Keys, Is.Empty);
        });
    }
}
