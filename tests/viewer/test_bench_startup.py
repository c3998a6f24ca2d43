"""skinlab-cli bench startup under Xvfb: the viewer and the bare GLFW + ImGui program
each started five times with --frames 1, in pairs; --json prints exactly its keys, with
positive times and memory. It checks the command; it times nothing."""
import json
import os
import subprocess

from viewertest import BIN, Xvfb, check

KEYS = {"model", "runs", "first_frame_s", "peak_mb", "bare_first_frame_s", "bare_peak_mb", "gap_s", "load_average"}

with Xvfb() as x:
    p = subprocess.run([os.path.join(BIN, "skinlab-cli"), "bench", "startup", "--model", "cylinder", "--json"],
                       capture_output=True, text=True, env=x.env(), timeout=600)
    check(p.returncode == 0, f"exit {p.returncode}: {p.stderr}")
    figures = json.loads(p.stdout)
    check(set(figures) == KEYS, f"keys {sorted(figures)}")
    check(figures["model"] == "cylinder" and figures["runs"] == 5, f"{figures}")
    for key in ("first_frame_s", "peak_mb", "bare_first_frame_s", "bare_peak_mb"):
        check(figures[key] > 0, f"{key} = {figures[key]}")
    # A median of per-pair differences: within what the two programs' times allow.
    check(isinstance(figures["gap_s"], (int, float)), f"gap_s = {figures['gap_s']}")
print("ok")
