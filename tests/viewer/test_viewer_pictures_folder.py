"""S saves into the user's pictures folder, the one `xdg-user-dir PICTURES` reports
from user-dirs.dirs (a folder whose name holds a space here), and prints the file's
full path; with no such folder named (or one that does not exist) it saves in the
working directory, again by its full path. The panel's legend says what the red
root-joint dot is: the skeleton's colours appear in the panel only with the skeleton."""
import os
import subprocess

from viewertest import Viewer, Xvfb, check, read_png, run, tmpdir
from xinput import Display

W, H = 800, 600
work = tmpdir()
config = os.path.join(work, "config")
os.makedirs(config)
pictures = os.path.join(work, "My Pictures")
os.makedirs(pictures)
with open(os.path.join(config, "user-dirs.dirs"), "w") as f:
    f.write('# as xdg-user-dirs-update writes it\nXDG_DESKTOP_DIR="$HOME/Desktop"\n'
            'XDG_PICTURES_DIR="$HOME/My Pictures"\n')


def saved_by_s(env, cwd):
    """Starts the viewer, presses S, returns the path it printed (after checking the file is there)."""
    with Viewer(["cylinder", "--size", f"{W}x{H}", "--show", "mesh"], env=env, cwd=cwd) as viewer:
        display = Display(env["DISPLAY"], viewer.settle)
        try:
            display.find_window("Skinlab")
            display.move(W - 60, H - 60)  # the pointer over the window: keys go to it
            viewer.settle("the window's first frames")
            display.key("s")
            path = viewer.next_path("saved", "the screenshot's path printed after S")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "the viewer's exit status after Ctrl+Q")
        finally:
            display.close()
    check(os.path.isabs(path), f"S printed {path!r}, not a full path")
    check(os.path.isfile(path), f"S printed {path!r}, which does not exist")
    check(read_png(path)[:2] == (W, H), f"{path}: not the window's size")
    return path


with Xvfb() as x:
    env = dict(x.env(), HOME=work, XDG_CONFIG_HOME=config)
    want = subprocess.run(["xdg-user-dir", "PICTURES"], env=env, capture_output=True, text=True,
                          check=True).stdout.strip()
    check(os.path.realpath(want) == os.path.realpath(pictures), f"xdg-user-dir says {want!r}")
    path = saved_by_s(env, work)
    check(os.path.dirname(path) == want, f"S saved {path!r}, not in the pictures folder {want!r}")
    check(os.path.basename(path).startswith("skinlab-") and path.endswith(".png"), f"S's file name {path!r}")

    # No user-dirs.dirs: the working directory (another one than $HOME).
    elsewhere = tmpdir()
    path = saved_by_s(dict(env, XDG_CONFIG_HOME=os.path.join(work, "none")), elsewhere)
    check(os.path.dirname(path) == os.path.realpath(elsewhere), f"S saved {path!r}, not in {elsewhere!r}")
    # A pictures folder named that does not exist: the working directory too.
    os.rename(pictures, pictures + " (gone)")
    path = saved_by_s(env, elsewhere)
    check(os.path.dirname(path) == os.path.realpath(elsewhere), f"S saved {path!r}, not in {elsewhere!r}")

    # The legend: the root joint's colour (gpu/palette.hpp's kRootJointColour, 255 115 77)
    # in the panel's part of the window (its left quarter: the model is framed beside it)
    # with the skeleton shown, and none without.
    def root_coloured(name, show):
        shot = os.path.join(work, name + ".png")
        run(["cylinder", "--size", f"{W}x{H}", "--frames", "3", "--show", show, "--screenshot", shot], env)
        _, _, rows = read_png(shot)
        return sum(1 for row in rows for p in row[:W // 4] if max(abs(p[0] - 255), abs(p[1] - 115), abs(p[2] - 77)) <= 3)

    with_skeleton = root_coloured("legend", "mesh,skeleton,panel")
    without = root_coloured("no_legend", "mesh,panel")
    print(f"root-joint colour in the panel: {with_skeleton} pixels with the skeleton, {without} without")
    check(with_skeleton >= 60, f"no root-joint swatch in the panel's legend ({with_skeleton} pixels)")
    check(without == 0, f"{without} root-coloured pixels in the panel without the skeleton")
print("ok")
