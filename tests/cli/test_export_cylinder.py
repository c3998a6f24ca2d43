"""export writes the bent cylinder: every vertex where the lab's formula puts it."""
import math
import os

from clitest import check, read_obj, run, tmpdir

d = tmpdir()
rest_path, bent_path = os.path.join(d, "rest.obj"), os.path.join(d, "bent.obj")
run("export", "cylinder", "--bind", "--out", rest_path)
run("export", "cylinder", "--frame", "1.25", "--weights", "linear", "--out", bent_path)
rest, _, rest_faces = read_obj(rest_path)
bent, normals, faces = read_obj(bent_path)
check(len(rest) == len(bent) == 1640, f"{len(rest)} and {len(bent)} positions, expected 1640")
check(len(normals) == 1640 and faces == rest_faces and len(faces) == 3120, "normals or faces differ")

# Linear weights w1 = z / 50; joint 1 at (0, 0, 25) turned 37.5 degrees about x:
# p = (1 - w1) p0 + w1 ((0, 0, 25) + Rx(37.5) (p0 - (0, 0, 25))).
a = math.radians(37.5)
worst = 0.0
for (x, y, z), got in zip(rest, bent):
    w1 = z / 50.0
    yz = (y * math.cos(a) - (z - 25) * math.sin(a), 25 + y * math.sin(a) + (z - 25) * math.cos(a))
    want = (x, (1 - w1) * y + w1 * yz[0], (1 - w1) * z + w1 * yz[1])
    worst = max(worst, max(abs(g - w) for g, w in zip(got, want)))
check(worst < 1e-4, f"largest deviation from the hand formula {worst}")

# The top ring turned by the full 37.5 degrees: its centre direction (0, -sin a, cos a).
top = [p for p, r in zip(bent, rest) if abs(r[2] - 50) < 1e-6]
cy = sum(p[1] for p in top) / len(top)
cz = sum(p[2] for p in top) / len(top)
check(abs(cy + 25 * math.sin(a)) < 1e-3 and abs(cz - 25 - 25 * math.cos(a)) < 1e-3, f"top centre {cy} {cz}")

# Deterministic: the same command writes the same bytes.
again = os.path.join(d, "again.obj")
run("export", "cylinder", "--frame", "1.25", "--weights", "linear", "--out", again)
check(open(again, "rb").read() == open(bent_path, "rb").read(), "two exports differ")

# Rigid weights: the lower half does not move.
rigid = os.path.join(d, "rigid.obj")
run("export", "cylinder", "--frame", "2", "--weights", "rigid", "--out", rigid)
moved = [i for i, (p, r) in enumerate(zip(read_obj(rigid)[0], rest)) if r[2] < 25 and p != r]
check(not moved, f"rigid: {len(moved)} lower vertices moved")
print("ok")
