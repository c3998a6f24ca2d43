"""The panel's joint list (weight colours, the one-joint heat map's choice) under Xvfb on
the project's cat (37 joints): it shows 12 rows at once, each with its joint's colour
swatch, and its filter box keeps the joints whose names hold what is typed (counted here
from the cat's own .names file)."""
import os

from viewertest import Viewer, Xvfb, check, read_png, tmpdir
from xinput import Display

W, H = 1280, 800
NAMES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets", "cat", "cat.names")
work = tmpdir()


def swatches(image):
    """The joint list's colour swatches, top to bottom, as (top, bottom, colour): runs of
    rows 12 to 16 pixels high where the swatch column (x 15 to 23, the panel's left edge)
    is one saturated colour (not ImGui's blue of the radio buttons and checkmarks)."""
    _, h, rows = image
    found, run = [], None
    for y in range(h):
        ps = rows[y][15:24]
        c = ps[0] if max(ps[0]) - min(ps[0]) > 100 and all(p == ps[0] for p in ps) else None
        if c and run and run[2] == c:
            run[1] = y
            continue
        if run and 12 <= run[1] - run[0] + 1 <= 16 and run[2] != (66, 150, 250):
            found.append(tuple(run))
        run = [y, y, c] if c else None
    return found


with open(NAMES) as f:
    names = [l.strip() for l in f if l.strip() and not l.startswith("#")]
check(len(names) == 37, f"the cat's names: {len(names)}")
typed = "eye"
want = sum(typed in n.lower() for n in names)
with Xvfb() as x, Viewer(["cat", "--size", f"{W}x{H}", "--show", "mesh,weights,panel"], env=x.env(),
                         cwd=work) as viewer:
    display = Display(x.display, viewer.settle)
    try:
        display.find_window("Skinlab")
        display.move(W - 60, H - 60)
        viewer.settle("the window's first frames")

        def shot():
            display.key("s")
            return read_png(viewer.next_path("saved", "the screenshot's path printed after S"))

        rows = swatches(shot())
        print("swatches:", [(a, b) for a, b, _ in rows])
        check(len(rows) >= 12, f"the joint list shows {len(rows)} rows at once, not 12")
        # The filter box: just above the list (its frame, the list's padding and the item spacing).
        display.click(150, rows[0][0] - 19)
        display.type_text(typed)
        display.move(W - 60, H - 60)  # off the panel again: S is the view's
        display.key("Return")
        left = swatches(shot())
        print(f"filtered by {typed!r}:", [(a, b) for a, b, _ in left])
        check(len(left) == want, f"filter {typed!r}: {len(left)} rows, the cat has {want} such joints")
    finally:
        display.close()
print("ok")
