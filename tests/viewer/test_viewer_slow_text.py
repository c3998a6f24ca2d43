"""Text fields at a low frame rate (--min-frame-ms 300: about 3 frames a second, as
software rendering gives), under Xvfb with synthetic X input, every key tapped in 0 ms
(its press and release inside one frame):
- Ctrl+click on the cylinder's radius slider makes it a text field (`skinlab: text
  field active`); "7" and a tapped Return end the edit (`text field inactive`) with the
  value kept: the tube is drawn wider than at radius 4 (its area on screen grows with
  the radius, about 7 / 4 as much where the camera stays);
- File → Open: a click in its path field (the folder, selected whole), End, a tapped
  Ctrl+A, an absolute path typed and a tapped Return open the model at that path
  (`skinlab: opened PATH`), not the folder with the path appended;
- "~/n" typed there opens the home folder's n;
- Esc in the path field ends only the edit; the next Esc closes the Open window."""
import os

from viewertest import Viewer, Xvfb, check, event_of, path_of, read_png, tmpdir
from xinput import Display

W, H = 640, 480
ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets", "cat")
work = tmpdir()
# Two folders of the project's cat's files in the course's formats: models the Open
# window opens, one by its absolute path, one from the home folder ($HOME is `work`).
for name in ("m", "n"):
    os.mkdir(os.path.join(work, name))
    for f in os.listdir(ASSETS):
        os.symlink(os.path.join(ASSETS, f), os.path.join(work, name, f))
absolute = os.path.join(os.path.realpath(work), "m")


def tube_pixels(viewer, display):
    """The tube's pixels right of the panel in a screenshot (S): the shaded tube is warm
    (red well over blue), the ground and the background are grey-blue."""
    display.tap("s")
    path = os.path.join(work, viewer.next_path("saved", "the screenshot's path printed after S"))
    _, _, rows = read_png(path)
    return sum(1 for row in rows for p in row[260:] if p[0] > p[2] + 20)


with Xvfb() as x:
    env = dict(x.env(), HOME=work, XDG_CONFIG_HOME=os.path.join(work, "config"))
    with Viewer(["cylinder", "--frame", "2", "--size", f"{W}x{H}", "--min-frame-ms", "300"], env=env,
                cwd=work) as viewer:
        display = Display(x.display, viewer.settle)
        try:
            display.find_window("Skinlab")
            display.move(W - 60, H - 60)  # the pointer over the window: keys go to it
            viewer.settle("the window's first frames")

            # 1. The radius slider as a text field: the panel docked at (0, 0), its second
            # row below the menu bar (the model combo is the first).
            before = tube_pixels(viewer, display)
            display.click(130, 78, ctrl=True)
            viewer.next_event("text field active", "Ctrl+click on the radius slider")
            viewer.lines_so_far()
            display.type_text("7")  # the slider's text selected whole: replaced
            display.tap("Return")
            done = viewer.events_within("a tapped Return in the slider's field")
            check(done == ["text field inactive"], f"a tapped Return in the slider's field printed {done}")
            display.move(W - 60, H - 60)
            after = tube_pixels(viewer, display)
            print(f"radius 4: {before} tube pixels, radius 7: {after}")
            check(after > 1.3 * before, f"radius 7 not kept: {after} tube pixels, {before} at radius 4")

            # 2. File → Open (the panel's menu bar, its first item; the window at ImGui's
            # first place, (60, 60)); its path field, right of "up", on its first row.
            def open_window():
                display.click(25, 28)
                display.click(50, 48)
                viewer.settle("the Open window appearing")

            open_window()
            display.click(300, 96)
            viewer.next_event("text field active", "a click in the Open window's path field")
            display.tap("End")  # the folder no longer selected: the cursor after it
            display.tap("a", ctrl=True)
            display.type_text(absolute)
            display.tap("Return")
            seen = viewer.lines_until("text field inactive", "the typed path's Return")
            opened = [path_of(l, "opened") for l in seen if event_of(l) == "opened"]
            check(opened == [absolute], f"Ctrl+A and {absolute!r} typed opened {opened}; printed {seen}; "
                                        f"stderr {viewer.stderr_text()}")

            # 3. From the home folder: the click selects the folder shown, "~/n" replaces it.
            open_window()
            display.click(300, 96)
            viewer.next_event("text field active", "a click in the path field")
            display.type_text("~/n")
            display.tap("Return")
            seen = viewer.lines_until("text field inactive", "the typed path's Return")
            opened = [path_of(l, "opened") for l in seen if event_of(l) == "opened"]
            check([os.path.realpath(p) for p in opened] == [os.path.realpath(os.path.join(work, "n"))],
                  f"~/n typed opened {opened}; printed {seen}; stderr {viewer.stderr_text()}")

            # 4. Esc: the edit first, then the window.
            open_window()
            display.click(300, 96)
            viewer.next_event("text field active", "a click in the path field")
            viewer.lines_so_far()
            display.tap("Escape", may_quit=True)
            done = viewer.events_within("Esc in the path field")
            check(done == ["text field inactive"], f"Esc in the path field printed {done}")
            display.tap("Escape", may_quit=True)
            done = viewer.events_within("Esc with the Open window shown")
            check(done == ["closed the Open window"], f"Esc with the Open window shown printed {done}")
            check(viewer.proc.poll() is None, "Esc quit the viewer")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: non-zero exit")
        finally:
            display.close()
print("ok")
