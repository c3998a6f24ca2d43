"""The twist clip's last key does not pop (issue 21): the 180-degree key is built exactly
(w = 0, not float cos 90 = -4.4e-8) and the hemisphere choice breaks a tie within rounding
of 0 one fixed way, so frame 2.999 and frame 3 differ by a 0.001-frame turn only (the
largest ring moves by about 4 * 0.06 degrees), not by twice the radius."""
import math
import os

from clitest import check, read_obj, run, tmpdir

d = tmpdir()
for method in ("dqs", "cor"):
    got = {}
    for frame in ("2.999", "3"):
        path = os.path.join(d, f"{method}_{frame}.obj")
        run("export", "cylinder", "--clip", "twist", "--weights", "linear", "--method", method, "--frame", frame,
            "--out", path)
        got[frame] = read_obj(path)[0]
    jump = max(math.dist(a, b) for a, b in zip(got["2.999"], got["3"]))
    check(jump < 0.02, f"{method}: frames 2.999 and 3 differ by {jump}")
