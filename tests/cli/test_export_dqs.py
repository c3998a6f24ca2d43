"""export --method dqs: every vertex where dual quaternion skinning puts it by hand.

With linear weights w = z / 50, a vertex blends the identity and joint 1's skinning
transform S, a rotation by a about a line L through the joint (0, 0, 25). Both are
rotations about L, and so is their blend: by phi with
tan(phi / 2) = w sin(a / 2) / (1 - w + w cos(a / 2)), radius about L unchanged."""
import math
import os

from clitest import check, fails, read_obj, run, tmpdir


def phi(w, a):
    h = a / 2
    return 2 * math.atan2(w * math.sin(h), 1 - w + w * math.cos(h))


d = tmpdir()
rest_path = os.path.join(d, "rest.obj")
run("export", "cylinder", "--bind", "--out", rest_path)
rest, rest_normals, rest_faces = read_obj(rest_path)

# Twist, 90 degrees at frame 1.5: L is the z axis.
path = os.path.join(d, "twist90.obj")
run("export", "cylinder", "--clip", "twist", "--frame", "1.5", "--method", "dqs", "--out", path)
got, normals, faces = read_obj(path)
check(len(got) == len(rest) == 1640 and faces == rest_faces, "vertex count or faces differ")
worst = worst_n = 0.0
for (x, y, z), (nx, ny, nz), p, n in zip(rest, rest_normals, got, normals):
    f = phi(z / 50, math.radians(90))
    c, s = math.cos(f), math.sin(f)
    want = (c * x - s * y, s * x + c * y, z)
    want_n = (c * nx - s * ny, s * nx + c * ny, nz)
    worst = max(worst, max(abs(g - w) for g, w in zip(p, want)))
    worst_n = max(worst_n, max(abs(g - w) for g, w in zip(n, want_n)))
check(worst < 1e-4 and worst_n < 1e-5, f"twist 90: deviation {worst}, normals {worst_n}")

# Twist, 180 degrees at frame 3: the two ways round are equally short at the joint;
# every ring keeps its radius and turns by |phi|, all of them the same way (one tube).
run("export", "cylinder", "--clip", "twist", "--frame", "3", "--method", "dqs", "--out", path)
got, _, _ = read_obj(path)
signs = set()
worst = 0.0
for (x, y, z), p in zip(rest, got):
    f = phi(z / 50, math.pi)
    turned = math.atan2(x * p[1] - y * p[0], x * p[0] + y * p[1])
    worst = max(worst, abs(math.hypot(p[0], p[1]) - 4), abs(abs(turned) - f), abs(p[2] - z))
    if 1e-3 < f < math.pi - 1e-3:  # at 0 and 180 degrees the sign means nothing
        signs.add(turned > 0)
check(worst < 1e-4, f"twist 180: deviation {worst}")
check(len(signs) == 1, "twist 180: rings turn both ways (the tube tears)")

# The same pose under LBS pinches: ring radius |1 - 2w| * 4, zero at the joint.
lbs_path = os.path.join(d, "twist180_lbs.obj")
run("export", "cylinder", "--clip", "twist", "--frame", "3", "--method", "lbs", "--out", lbs_path)
got, _, _ = read_obj(lbs_path)
worst = max(abs(math.hypot(p[0], p[1]) - 4 * abs(1 - 2 * r[2] / 50)) for r, p in zip(rest, got))
check(worst < 1e-4, f"twist 180 LBS: radius deviation {worst}")

# Bend, 60 degrees at frame 2: L through (0, 0, 25) along x.
run("export", "cylinder", "--frame", "2", "--method", "dqs", "--out", path)
got, normals, _ = read_obj(path)
worst = worst_n = 0.0
for (x, y, z), (nx, ny, nz), p, n in zip(rest, rest_normals, got, normals):
    f = phi(z / 50, math.radians(60))
    c, s = math.cos(f), math.sin(f)
    want = (x, c * y - s * (z - 25), 25 + s * y + c * (z - 25))
    want_n = (nx, c * ny - s * nz, s * ny + c * nz)
    worst = max(worst, max(abs(g - w) for g, w in zip(p, want)))
    worst_n = max(worst_n, max(abs(g - w) for g, w in zip(n, want_n)))
check(worst < 1e-4 and worst_n < 1e-5, f"bend 60: deviation {worst}, normals {worst_n}")

# lbs is the default: the same bytes with and without --method lbs, and unlike dqs.
a, b = os.path.join(d, "a.obj"), os.path.join(d, "b.obj")
run("export", "cylinder", "--frame", "2", "--out", a)
run("export", "cylinder", "--frame", "2", "--method", "lbs", "--out", b)
check(open(a, "rb").read() == open(b, "rb").read(), "--method lbs differs from the default")
check(open(a, "rb").read() != open(path, "rb").read(), "dqs wrote the same mesh as lbs")

# Rigid weights: one joint per vertex, so both methods agree exactly.
run("export", "cylinder", "--frame", "2", "--weights", "rigid", "--method", "lbs", "--out", a)
run("export", "cylinder", "--frame", "2", "--weights", "rigid", "--method", "dqs", "--out", b)
pa, pb = read_obj(a)[0], read_obj(b)[0]
check(max(abs(u - v) for p, q in zip(pa, pb) for u, v in zip(p, q)) < 1e-4, "rigid weights: lbs and dqs differ")

# An unknown method: one line, status 2, no file.
bad = os.path.join(d, "bad.obj")
line = fails("export", "cylinder", "--frame", "1", "--method", "quaternion", "--out", bad)
check("--method" in line and "dqs" in line, f"message: {line}")
check(not os.path.exists(bad), "a file was written for a bad --method")
print("ok")
