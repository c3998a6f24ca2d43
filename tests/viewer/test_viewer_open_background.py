"""File → Open… of a slow import under Xvfb: the file's importer never answers
(SKINLAB_TEST_IMPORTER=spin), so the load runs in the background; the window keeps
drawing frames meanwhile, with the panel's "Cancel  loading NAME... N%" row; a click on
Cancel stops the load and kills the importer, and nothing is opened. Then a second
viewer opens the same file without the spin: `skinlab: loading`, `skinlab: loaded`,
and only then `skinlab: opened PATH`."""
import os
import subprocess

from viewertest import (BIN, Viewer, Xvfb, check, child_processes, differing_pixels, event_of,
                        open_from_file_menu, path_of, read_png, tmpdir)
from xinput import Display

W, H = 900, 600
work = tmpdir()
slow = os.path.join(work, "slow.glb")  # the Open window lists the working directory: this file alone
subprocess.run([os.path.join(BIN, "skinlab-cli"), "convert", "cylinder", "--out", slow], check=True)
config = os.path.join(work, "config")


with Xvfb() as x:
    env = dict(x.env(), XDG_CONFIG_HOME=config, SKINLAB_TEST_IMPORTER="spin", SKINLAB_IMPORT_CPU_SECONDS="600")
    with Viewer(["cylinder", "--size", f"{W}x{H}"], env=env, cwd=work) as viewer:
        display = Display(x.display, viewer.settle)
        display.find_window("Skinlab")
        viewer.settle("the window's first frames")
        open_from_file_menu(viewer, display)
        loading = viewer.next_path("loading", "the background load of the file chosen")
        check(os.path.realpath(loading) == os.path.realpath(slow), f"loading {loading}")
        while not child_processes(viewer.proc.pid):
            viewer.settle("the importer's start", frames=1)
        viewer.settle("frames while the importer spins", frames=10)  # fails unless they come
        importers = child_processes(viewer.proc.pid)
        check(len(importers) == 1, f"the importer is not running: {importers}")
        # The Open window has closed; the loading row is the panel's second, under the model combo.
        display.move(W - 60, H - 60)
        display.key("s")
        shot = read_png(os.path.join(work, viewer.next_path("saved", "the screenshot's path printed after S")))
        background = shot[2][H - 5][W - 5]
        row = differing_pixels(shot, 14, 69, 300, 88, background)
        check(row > 200, f"no loading row in the panel's second row ({row} pixels)")
        display.click(40, 78)
        cancelled = viewer.next_path("cancelled loading", "the cancel after a click on Cancel")
        check(os.path.realpath(cancelled) == os.path.realpath(slow), f"cancelled loading {cancelled}")
        while child_processes(viewer.proc.pid):  # killed within a tenth of a second, then reaped
            viewer.settle("the importer's end", frames=1)
        viewer.settle("frames after the cancel", frames=3)
        display.key("q", ctrl=True, may_quit=True)
        check(viewer.wait() == 0, "the viewer did not quit with status 0")
    check(not os.path.exists(os.path.join(config, "skinlab", "recent")), "a cancelled open went to the recent files")

    env = dict(x.env(), XDG_CONFIG_HOME=config)
    with Viewer(["cylinder", "--size", f"{W}x{H}"], env=env, cwd=work) as viewer:
        display = Display(x.display, viewer.settle)
        display.find_window("Skinlab")
        viewer.settle("the window's first frames")
        open_from_file_menu(viewer, display)
        lines = viewer.lines_until("opened", "the file opened")
        check([event_of(l) for l in lines] == ["loading", "loaded", "opened"], f"status lines: {lines}")
        check(os.path.realpath(path_of(lines[-1], "opened")) == os.path.realpath(slow), lines[-1])
        display.key("q", ctrl=True, may_quit=True)
        check(viewer.wait() == 0, "the viewer did not quit with status 0")
with open(os.path.join(config, "skinlab", "recent")) as f:
    entries = f.read().splitlines()
check(len(entries) == 1 and os.path.realpath(entries[0]) == os.path.realpath(slow), f"recent files: {entries}")
print("ok")
