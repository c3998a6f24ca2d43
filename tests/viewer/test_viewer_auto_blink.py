"""The viewer's automatic blink under Xvfb, on the project's cat: --auto-blink
SECONDS with a fixed time step (--fps) shuts the lids 80 ms after each interval,
as far as a held --blink 1, and opens them again, back to the very pixels of
open lids; nothing allocates in the steady frames, with the panel's animation
controls (clip, fade, easing, blink every) too."""
import os

from viewertest import Xvfb, check, count_differing, read_png, run, steady_allocations, tmpdir

W, H = 320, 240
out_dir = tmpdir()


def viewer(env, name, *args, size=(W, H)):
    path = os.path.join(out_dir, name + ".png")
    out, _ = run(["cat", "--size", f"{size[0]}x{size[1]}", "--screenshot", path, *args], env)
    check(steady_allocations(out) == 0, f"{name}: allocations in the steady frames: {out}")
    return read_png(path)


with Xvfb() as x:
    env = x.env()
    # A still pose (--frame 0 pauses the clip; blinks run on the wall clock all the same).
    still = viewer(env, "still", "--frame", "0", "--frames", "2", "--show", "mesh,texture")
    held = viewer(env, "held", "--frame", "0", "--frames", "2", "--show", "mesh,texture", "--blink", "1")
    check(count_differing(held, still) > 100, "the held blink changes nothing")
    # Blinks due at 0.48 and 0.96 s: shut 80 ms in, over 200 ms in. At 25 fps frame i shows i / 25 s.
    auto_shut = viewer(env, "auto_shut", "--frame", "0", "--auto-blink", "0.48", "--fps", "25", "--frames", "15",
                       "--show", "mesh,texture")  # t = 14 / 25 = 0.56
    n = count_differing(auto_shut, held)
    check(n <= 10, f"at 0.56 s the automatic blink should shut the lids: {n} pixels differ from --blink 1")
    print(f"0.56 s: {n} pixels differ from the held blink")
    auto_open = viewer(env, "auto_open", "--frame", "0", "--auto-blink", "0.48", "--fps", "25", "--frames", "19",
                       "--show", "mesh,texture")  # t = 0.72
    n = count_differing(auto_open, still)
    check(n == 0, f"at 0.72 s the blink is over: {n} pixels differ from the open lids")
    before = viewer(env, "before", "--frame", "0", "--auto-blink", "0.48", "--fps", "25", "--frames", "12",
                    "--show", "mesh,texture")  # t = 0.44: not yet
    check(count_differing(before, still) == 0, "a blink before its time")

    # The panel with its animation controls, walking, blinking at 0.25, 0.5 and 0.75 s: no allocation either.
    viewer(env, "panel", "--auto-blink", "0.25", "--fps", "30", "--frames", "24", "--show", "mesh,texture,panel",
           size=(720, 560))
    print(f"screenshots in {out_dir}")

print("ok")
