"""Without any display the viewer exits 2 and points at the headless way; bad
usage exits 2 with one line; --help exits 0."""
import os

from viewertest import check, run

env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}

_, err = run(["cylinder", "--frames", "1"], env, expect=2)
check("skinlab-cli render" in err, f"no-display message should name skinlab-cli render: {err!r}")

_, err = run(["--frames", "0"], env, expect=2)
check(len(err.strip().splitlines()) == 1 and "--frames" in err, f"usage error: {err!r}")

_, err = run(["--show", "mesh,bones"], env, expect=2)
check("bones" in err, f"unknown --show item: {err!r}")

out, _ = run(["--help"], env, expect=0)
check("usage: skinlab" in out and "skinlab-cli render" in out, f"help: {out!r}")
print("ok")
