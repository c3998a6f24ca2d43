"""inspect: the lab's numbers for the bent cylinder, worked out by hand."""
import json
import math
import os

from clitest import check, fails, read_obj, run, tmpdir


def inspect(*args):
    out, _ = run("inspect", "cylinder", *args, "--json")
    return json.loads(out)


def close(a, b, eps=1e-5):
    return len(a) == len(b) and all(abs(x - y) < eps for x, y in zip(a, b))


s60, c60 = math.sin(math.radians(60)), math.cos(math.radians(60))
j1 = inspect("--frame", "2", "--joint", "1")
# Joint 1 at frame 2: at (0, 0, 25), turned 60 degrees about +x: q = (sin 30, 0, 0, cos 30).
check(close(j1["global"]["translation"], [0, 0, 25]), f"joint 1 global t {j1['global']['translation']}")
check(close(j1["global"]["rotation"], [math.sin(math.radians(30)), 0, 0, math.cos(math.radians(30))]),
      f"joint 1 global q {j1['global']['rotation']}")
check(abs(j1["global"]["angle_degrees"] - 60) < 1e-3 and close(j1["global"]["axis"], [1, 0, 0]), "axis/angle")
check(close(j1["bind"]["translation"], [0, 0, 25]) and close(j1["inverse_bind"]["translation"], [0, 0, -25]),
      "bind / inverse bind")
# S_1 = T_1 B_1^-1 maps the bind position of joint 2, (0, 0, 50), onto its animated position.
m = j1["skinning"]["matrix"]  # column-major
p = [m[0] * 0 + m[4] * 0 + m[8] * 50 + m[12], m[1] * 0 + m[5] * 0 + m[9] * 50 + m[13],
     m[2] * 0 + m[6] * 0 + m[10] * 50 + m[14]]
check(close(p, [0, -25 * s60, 25 + 25 * c60], 1e-4), f"S_1 (0,0,50) = {p}")
# The global matrix is the frame as a 4x4: last column the translation, rotation block Rx(60).
g = j1["global"]["matrix"]
check(close(g[12:16], [0, 0, 25, 1]) and close([g[5], g[6], g[9], g[10]], [c60, s60, -s60, c60]), f"matrix {g}")
for key in ("local", "global", "bind", "inverse_bind", "skinning"):
    check(set(("rotation", "translation", "matrix")) <= set(j1[key]), f"{key} keys")
    check(len(j1[key]["rotation"]) == 4 and len(j1[key]["matrix"]) == 16, f"{key} sizes")

j2 = inspect("--frame", "2", "--joint", "joint2")
check(close(j2["global"]["translation"], [0, -25 * s60, 25 + 25 * c60], 1e-4), f"joint 2 {j2['global']}")
check(close(j2["local"]["translation"], [0, 0, 25]), "joint 2 local")

# The vertex inspector's position is the one export writes.
d = tmpdir()
obj = os.path.join(d, "x.obj")
run("export", "cylinder", "--frame", "2", "--out", obj)
exported = read_obj(obj)[0]
for v in (0, 700, 1639):
    info = inspect("--frame", "2", "--vertex", str(v))
    check(close(info["position"], exported[v], 1e-5), f"vertex {v}: {info['position']} vs {exported[v]}")
    total = sum(i["weight"] for i in info["influences"])
    check(abs(total - 1) < 1e-6, f"vertex {v} weights sum {total}")
    blend = [sum(i["weight"] * i["transformed"][k] for i in info["influences"]) for k in range(3)]
    check(close(blend, info["position"], 1e-4), f"vertex {v}: sum of w S p0 {blend}")

check("joint" in fails("inspect", "cylinder", "--frame", "2", "--joint", "7", "--json"), "bad joint index")
check("nose" in fails("inspect", "cylinder", "--frame", "2", "--joint", "nose", "--json"), "bad joint name")
check("--vertex" in fails("inspect", "cylinder", "--frame", "2", "--vertex", "99999", "--json"), "bad vertex")
print("ok")
