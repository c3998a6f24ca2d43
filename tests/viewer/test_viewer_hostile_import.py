"""A model the isolated importer cannot read (its child crashes: SKINLAB_TEST_IMPORTER=segv,
test only, on an FBX file) gives the viewer one line on stderr and the error in its
panel, and the viewer keeps drawing frames (the cylinder beside it) until it is told
to stop. Waits on the line and on frames drawn after it, never a fixed time."""
import os
import time

from viewertest import WAIT, Viewer, Xvfb, check, read_png, run, tmpdir

MODELS = os.environ.get("SKINLAB_ASSIMP_MODELS", "/usr/share/assimp/models")
FBX = os.path.join(MODELS, "FBX/huesitos.fbx")
WANT = f"skinlab: {FBX}: the importer crashed (signal 11); the file is probably malformed"
out_dir = tmpdir()

with Xvfb() as x:
    env = dict(x.env(), SKINLAB_TEST_IMPORTER="segv")
    with Viewer([FBX, "--size", "800x600", "--show", "mesh,panel"], env, out_dir) as v:
        # The error line, whenever the load fails (at start, or later in the background).
        end = time.monotonic() + WAIT
        while WANT not in v.stderr_text():
            check(v.proc.poll() is None, f"the viewer exited ({v.proc.returncode}) before the error line: "
                                         f"{v.stderr_text()!r}")
            check(time.monotonic() < end, f"no line {WANT!r} within {WAIT} s: {v.stderr_text()!r}")
            v.settle("the failed import", frames=1)
        v.settle("the error line", frames=3)
        check(v.proc.poll() is None, "the viewer stopped after the failed import")
        errors = [line for line in v.stderr_text().splitlines() if line.strip()]
        check(errors == [WANT], f"stderr should be that one line: {errors!r}")
        print(f"error shown, viewer still drawing ({len(v.frame_times)} frames): {errors[0]}")

    # The same start drawn and saved: the panel (left 390 pixels) shows the error in red
    # text (255, 115, 102) under the model list, which a good load of the file does not.
    def red_text_pixels(run_env, name):
        path = os.path.join(out_dir, name)
        run([FBX, "--size", "800x600", "--show", "mesh,panel", "--frames", "3", "--screenshot", path], run_env)
        width, height, rows = read_png(path)
        return sum(1 for y in range(height) for x in range(min(390, width))
                   if rows[y][x][0] > 180 and rows[y][x][1] < 140 and rows[y][x][2] < 140)

    failed = red_text_pixels(env, "failed.png")
    loaded = red_text_pixels(x.env(), "loaded.png")
    check(failed > 500 and loaded == 0, f"red text pixels: {failed} with the failed import, {loaded} without")
    print(f"red error text in the panel: {failed} pixels (none when the file loads)")
print("ok")
