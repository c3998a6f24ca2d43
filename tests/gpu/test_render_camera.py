"""skinlab-cli render's camera and outputs: --view from the named directions, --focus
on one joint's vertices, --zoom, JPEG for .jpg/.jpeg and a refusal for any other
extension, the path printed (or not, with --quiet), and a script's progress shown
on a terminal only."""
import os
import pty
import subprocess

from clitest import CLI, check, fails, run, tmpdir
from png_image import png_rgba

d = tmpdir()
BACKGROUND = (43, 46, 54)  # the renderer's clear colour (0.17, 0.18, 0.21) in bytes


def silhouette(path):
    """Width and height in pixels of what is not background."""
    w, h, rows = png_rgba(path)
    xs, ys = [], []
    for y, row in enumerate(rows):
        for x in range(w):
            if max(abs(row[4 * x + c] - BACKGROUND[c]) for c in range(3)) > 12:
                xs.append(x)
                ys.append(y)
    check(xs, f"{path}: nothing drawn")
    return max(xs) - min(xs) + 1, max(ys) - min(ys) + 1


def render(name, *args):
    out = os.path.join(d, name)
    printed, _ = run("render", "cylinder", "--bind", "--show", "mesh", "--size", "240x240", *args, "--out", out)
    check(printed == out + "\n", f"render printed {printed!r}, expected the path it wrote")
    return out


# The cylinder lies along z (radius 4, z from 0 to 50); with rigid weights joint 1
# drives the half z > 25, the one nearer a camera in front. From the front (+z) that
# half is an open tube seen end on, a disc: as wide as high.
# From the side (+x) and from above it is 25 long and 8 across: about three times
# longer than wide, along the image's x from the side, its y from above.
rigid = ("--weights", "rigid", "--focus", "joint1")
fw, fh = silhouette(render("front.png", *rigid, "--view", "front"))
check(abs(fw - fh) <= 0.05 * fw, f"front view of joint1's half: {fw} x {fh}, expected a disc")
sw, sh = silhouette(render("side.png", *rigid, "--view", "side"))
check(sw > 2.5 * sh, f"side view of joint1's half: {sw} x {sh}, expected about 25 x 8")
tw, th = silhouette(render("top.png", *rigid, "--view", "top"))
check(th > 2.5 * tw, f"top view of joint1's half: {tw} x {th}, expected about 8 x 25")
# Framed on half the cylinder (25 long instead of 50, end to end across the picture),
# the tube is drawn twice as large: twice as thick as the whole cylinder framed
# (within 15 % for the perspective and the ends' rounding).
_, whole_h = silhouette(render("whole-side.png", "--weights", "rigid", "--view", "side"))
check(1.7 * whole_h < sh < 2.3 * whole_h, f"--focus joint1 does not frame its half: {sh} pixels thick, whole {whole_h}")
# --zoom 0.5: the eye twice as far from the target, so the disc (its near face
# 12.5 in front of the target) shrinks to less than half, but not below a quarter.
zw, _ = silhouette(render("far.png", *rigid, "--view", "front", "--zoom", "0.5"))
check(0.25 * fw < zw <= 0.5 * fw, f"--zoom 0.5 gives {zw} pixels across, against {fw}")

# Outputs: JPEG by extension (any case), other extensions refused before anything is drawn.
for name in ("a.jpg", "b.JPEG"):
    path = render(name, "--view", "three-quarter")
    with open(path, "rb") as f:
        check(f.read(3) == b"\xff\xd8\xff", f"{name} is not a JPEG")
line = fails("render", "cylinder", "--out", os.path.join(d, "c.bmp"))
check("c.bmp" in line and ".png, .jpg or .jpeg" in line, f"--out c.bmp: {line!r}")
check(not os.path.exists(os.path.join(d, "c.bmp")), "a refused --out was written")
quiet, _ = run("render", "cylinder", "--size", "32x32", "--quiet", "--out", os.path.join(d, "q.png"))
check(quiet == "", f"render --quiet printed {quiet!r}")
for args, named in ((("--view", "back"), "back"), (("--zoom", "0"), "--zoom"), (("--focus", "elbow"), "elbow")):
    line = fails("render", "cylinder", *args, "--out", os.path.join(d, "x.png"))
    check(named in line, f"{args}: {line!r}")

# A script's progress: "frame i of N" on stderr when it is a terminal, nothing otherwise.
script = os.path.join(d, "s.txt")
with open(script, "w") as f:
    f.write("play bend\nend 1\n")
args = [CLI, "render", "cylinder", "--script", script, "--fps", "3", "--size", "32x32", "--out", os.path.join(d, "f")]
_, err = run(*args[1:])
check(err == "", f"progress without a terminal: {err!r}")
master, slave = pty.openpty()
p = subprocess.run(args, stdout=subprocess.PIPE, stderr=slave, timeout=600)
os.close(slave)
shown = b""
while True:
    try:
        chunk = os.read(master, 4096)
    except OSError:  # the terminal's other end is closed: all read
        break
    if not chunk:
        break
    shown += chunk
os.close(master)
check(p.returncode == 0, f"render --script on a terminal: exit {p.returncode}")
text = shown.decode()
check("frame 1 of 4" in text and "frame 4 of 4" in text and "s left" in text, f"progress on a terminal: {text!r}")
print("ok")
