"""Input at a low frame rate (--min-frame-ms 300: about 3 frames a second, as
software rendering gives), under Xvfb with synthetic X input:
- ten 10 ms taps of PageDown, all inside a frame or two, give exactly ten lesson steps;
- a click without motion on joint 1, and a quick move-and-click onto it (the move,
  press and release inside one frame), each select joint 1 and leave the view matrix
  unchanged (the viewer prints it, `skinlab: view`, whenever it changes);
- Esc with a popup open closes the popup and leaves the viewer running; Ctrl+Q quits;
- in the lesson's local-global step, with joint 1 clicked and the help open, each 0 ms tap of Esc closes
  one thing, innermost first: the help, then the inspector (the selection), and only
  then, with nothing open, leaves the lesson; PageDown returns to that step, not the first.
Joint 1's place on screen is computed here from the printed view matrix (the
cylinder's joint 1 sits at (0, 0, 25) in every pose; the camera's field of view is 35
degrees), not taken from the viewer."""
import math

from viewertest import (PREFIX, SELECTION_EVENTS, Viewer, Xvfb, check, event_of, parse_lesson_step, parse_selected,
                        parse_view, tmpdir)
from xinput import Display

W, H = 640, 480
work = tmpdir()


def on_screen(m, point, fov_y=35.0, size=(W, H)):
    w, h = size
    x, y, z = (sum(m[r][c] * (list(point) + [1.0])[c] for c in range(4)) for r in range(3))
    f = 1.0 / math.tan(math.radians(fov_y) / 2)
    ndc = (f / (w / h) * x / -z, f * y / -z)
    return round((ndc[0] + 1) / 2 * w), round((1 - ndc[1]) / 2 * h)


def lines_until(viewer, *events):
    """Every script output line up to and including the next one reporting one of `events`."""
    seen = []
    while True:
        line = viewer.next_line(PREFIX, f"a {' or '.join(events)!r} line")
        seen.append(line)
        if event_of(line) in events:
            return seen


def selected(line):
    """A selection line as (kind, index, name)."""
    return tuple(parse_selected(line)[:3])


slow = ["--min-frame-ms", "300", "--size", f"{W}x{H}"]
# One X connection for the whole test: with it open, Xvfb does not reset between the
# viewers (a reset refuses connections for a moment).
with Xvfb() as x:
    display = Display(x.display, None)
    # 1. Ten quick PageDown taps from step 1: steps 2 to 11, each once. Esc then leaves
    # the lesson, which marks the end of what the taps did.
    with Viewer(["cylinder", "--lesson", "1", *slow], env=x.env(), cwd=work) as viewer:
        display.settle = viewer.settle
        try:
            display.find_window("Skinlab")
            check(viewer.next_lesson_step().step == 1, "--lesson 1 did not start at step 1")
            display.move(W // 2, H // 3)
            viewer.settle("the window's first frames")
            display.taps("Next", 10)
            display.key("Escape")
            seen = lines_until(viewer, "left the lesson")
            numbers = [parse_lesson_step(l).step for l in seen if event_of(l) == "lesson step"]
            check(numbers == list(range(2, 12)), f"ten PageDown taps gave steps {numbers}")
            print(f"ten 10 ms taps at 300 ms a frame: steps {numbers}")
            check(viewer.proc.poll() is None, "Esc quit the viewer")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: non-zero exit")
        finally:
            display.settle = None

    # 2. Clicks on joint 1 move no camera. The bent cylinder, skeleton drawn, no panel.
    with Viewer(["cylinder", "--frame", "2", "--show", "mesh,skeleton", *slow], env=x.env(), cwd=work) as viewer:
        display.settle = viewer.settle
        try:
            display.find_window("Skinlab")
            view = viewer.next_event("view", "the first view matrix")
            joint1 = on_screen(parse_view(view), (0.0, 0.0, 25.0))
            print(f"joint 1 on screen at {joint1}")
            display.move(40, 40)
            display.click(*joint1)
            seen = lines_until(viewer, "selected joint", "selected vertex", "selected nothing")
            check(selected(seen[-1]) == ("joint", 1, "joint1"), f"click on joint 1 at {joint1}: {seen[-1]!r}")
            display.move(40, 40)
            display.quick_click(*joint1)
            seen += lines_until(viewer, "selected joint", "selected vertex", "selected nothing")
            check(selected(seen[-1]) == ("joint", 1, "joint1"), f"quick click on joint 1: {seen[-1]!r}")
            display.key("Escape")  # clears the selection: the end of what the clicks did
            seen += lines_until(viewer, "selected nothing")
            moved = [l for l in seen if event_of(l) == "view"]
            check(not moved, f"a click moved the camera: {moved}")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: non-zero exit")
        finally:
            display.settle = None

    # 3. Esc with the model list's popup open: it closes, the viewer runs on.
    with Viewer(["cylinder", *slow], env=x.env(), cwd=work) as viewer:
        display.settle = viewer.settle
        try:
            display.find_window("Skinlab")
            viewer.settle("the window's first frames")
            display.click(100, 55)  # the model combo, the panel's first row (below the menu bar)
            display.key("Escape", may_quit=True)
            viewer.next_event("closed the popup", "Esc closing the model list")
            check(viewer.proc.poll() is None, "Esc with a popup open quit the viewer")
            display.key("Escape", may_quit=True)  # nothing open, no lesson, no selection: nothing
            viewer.settle("a second Esc", frames=3)
            check(viewer.proc.poll() is None, "a second Esc quit the viewer")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: non-zero exit")
        finally:
            display.settle = None

    # 4. Esc in the lesson, innermost first. Local and global frames ("click joint 1 or 2"), in a window
    # where the docked panel and lesson window leave joint 1 in view.
    LW, LH = 1000, 700
    with Viewer(["cylinder", "--lesson", "local-global", "--min-frame-ms", "300", "--size", f"{LW}x{LH}"],
                env=x.env(), cwd=work) as viewer:
        display.settle = viewer.settle
        try:
            display.find_window("Skinlab")
            check(viewer.next_lesson_step().name == "local-global", "--lesson local-global did not start there")
            display.move(LW - 20, 20)
            viewer.settle("the window's first frames", frames=3)
            views = [l for l in viewer.lines_so_far() if event_of(l) == "view"]
            check(views, "no view matrix printed")
            joint1 = on_screen(parse_view(views[-1]), (0.0, 0.0, 25.0), size=(LW, LH))
            print(f"lesson step local-global: joint 1 on screen at {joint1}")
            display.click(*joint1)
            check(selected(viewer.next_event(SELECTION_EVENTS, "the click on joint 1")) == ("joint", 1, "joint1"),
                  "the click in step local-global did not select joint 1")
            display.tap("F1")
            viewer.next_event("showed the help", "F1 opening the help")
            viewer.lines_so_far()

            def esc_does(expected, what):
                display.tap("Escape", may_quit=True)
                done = viewer.events_within(what)
                check(done == expected, f"{what}: Esc printed {done}, expected {expected}")
                check(viewer.proc.poll() is None, f"{what}: Esc quit the viewer")

            esc_does(["closed the help"], "Esc with the help over the inspector")
            esc_does(["selected nothing"], "Esc with the inspector open")
            esc_does(["left the lesson"], "Esc with nothing open")
            esc_does([], "Esc outside the lesson, nothing open")
            display.tap("Next")
            back = viewer.next_lesson_step("PageDown after leaving the lesson")
            check(back.name == "local-global", f"PageDown after leaving local-global went to {back.name}")
            print("Esc closed the help, then the inspector, then left the lesson; PageDown: back to local-global")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: non-zero exit")
        finally:
            display.settle = None
    display.close()
print("ok")
