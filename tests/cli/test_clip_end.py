"""The end of a clip, one rule for --time and --frame: times in [0, duration] sample
the clip directly (--time D is the last key, as Blender shows its last frame and glTF
players the end of an animation); only later times wrap around, or are held at the last
key with --clip-end clamp. The test file's head turns from 0 to 90 degrees over 1 s
(30 fps), so the first and the last key differ. (The course's cat, a keyed clip, is
checked the same way in test_convert.py.)"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gpu"))
from clitest import check, fails, read_obj, run, tmpdir  # noqa: E402
from gltf_file import write_neck  # noqa: E402

OUT = tmpdir()


def export(model, *args):
    path = os.path.join(OUT, "pose.obj")
    run("export", model, *args, "--out", path)
    return read_obj(path)[0]


def distance(a, b):
    return max(math.dist(p, q) for p, q in zip(a, b))


neck = os.path.join(OUT, "neck.gltf")
write_neck(neck, "Neck", False)
first, last = export(neck, "--frame", "0"), export(neck, "--frame", "30")
# The top-right corner (0.5, 2) turned 90 degrees about (0, 1): (-1, 1.5), worked by hand.
check(math.dist(last[7], (-1.0, 1.5, 0.0)) <= 1e-5, f"--frame 30 is the last key: {last[7]}")
check(distance(export(neck, "--time", "1"), last) <= 1e-6, "--time D is the last key, not the first")
check(distance(export(neck, "--time", "0"), first) <= 1e-6, "--time 0 is the first key")
# Past the end: wrap by default (t = 1.25 shows t = 0.25), hold with --clip-end clamp.
check(distance(export(neck, "--time", "1.25"), export(neck, "--time", "0.25")) <= 1e-6, "--time past D wraps")
check(distance(export(neck, "--time", "1.25", "--clip-end", "loop"), export(neck, "--time", "0.25")) <= 1e-6,
      "--clip-end loop is the default")
check(distance(export(neck, "--time", "7", "--clip-end", "clamp"), last) <= 1e-6, "--clip-end clamp holds the last key")
check("--clip-end" in fails("export", neck, "--frame", "3", "--clip-end", "clamp", "--out", os.path.join(OUT, "x.obj")),
      "--clip-end without --time is refused")
check("expected loop or clamp" in fails("export", neck, "--time", "3", "--clip-end", "hold", "--out",
                                        os.path.join(OUT, "x.obj")), "--clip-end names what it takes")
print("ok")
