"""The course's cat through skinlab-cli: info on its directory and on its files named
one by one, export keeping the input's v order, --blink, and bad copies refused."""
import json
import math
import os
import re
import shutil
import sys

from clitest import TP_CAT, check, fails, read_obj, require_course_cat, run, tmpdir

require_course_cat()


def tp(name):
    return os.path.join(TP_CAT, name)


# info, as text and as JSON.
out, _ = run("info", TP_CAT)
for expected in ("vertices   5489", "triangles  8898", "joints     39", "eyelid_upper_R", "299 keys at 30 fps"):
    check(expected in out, f"info does not say {expected!r}:\n{out}")
info = json.loads(run("info", TP_CAT, "--json")[0])
check(info["vertices"] == 5489 and info["triangles"] == 8898 and info["joints"] == 39, f"counts: {info}")
check(info["frames"] == 299 and info["clips"][0]["name"] == "cat", f"clip: {info['clips']}")
check(info["joint_names"][0] == "spine_root" and info["parents"][18] == 17, "names and parents")
check(abs(info["weight_sum_max"] - 1.0216) < 1e-4, f"weight_sum_max {info['weight_sum_max']}")
check(os.path.basename(info["texture"]) == "cat.png", f"texture {info['texture']}")

# The same files named one by one.
explicit = json.loads(run("info", "--mesh", tp("cat.obj"), "--skeleton", tp("cat_bind_pose.skeleton"),
                          "--animation", tp("cat.animations"), "--names", tp("cat_bind_pose.names"),
                          "--texture", tp("cat.png"), "--json")[0])
for key in ("vertices", "triangles", "joints", "frames", "joint_names"):
    check(explicit[key] == info[key], f"explicit files: {key} {explicit[key]} != {info[key]}")

# export --bind writes the input's v lines, in their order, and its faces.
src_v, src_vn, src_f = read_obj(tp("cat.obj"))
d = tmpdir()
bind = os.path.join(d, "bind.obj")
run("export", TP_CAT, "--bind", "--out", bind)
v, vn, f = read_obj(bind)
check(len(v) == len(src_v) == 5489, f"{len(v)} v lines for {len(src_v)}")
for i, (a, b) in enumerate(zip(v, src_v)):
    check(all(abs(x - y) <= 1e-5 * max(1.0, abs(y)) for x, y in zip(a, b)), f"v {i + 1}: {a} != {b}")
check(f == src_f, "the faces differ from the input's")

# A posed frame keeps the count and the order (same faces); it moves the cat.
posed = os.path.join(d, "posed.obj")
run("export", TP_CAT, "--frame", "150", "--out", posed)
pv, _, pf = read_obj(posed)
check(len(pv) == 5489 and pf == src_f, "frame 150: count or faces changed")
check(max(math.dist(a, b) for a, b in zip(pv, src_v)) > 1.0, "frame 150 does not move the cat")


# The eyes of the bind pose, from the skeleton file: B x = q (x + t), so the
# joint sits at q t (see core/io/course_format.hpp).
def rotate(q, p):
    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    # p + 2 w (u x p) + 2 u x (u x p), u = (x, y, z)
    ux = (y * p[2] - z * p[1], z * p[0] - x * p[2], x * p[1] - y * p[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return tuple(p[i] + 2 * w * ux[i] + 2 * uux[i] for i in range(3))


joints = [list(map(float, line.split())) for line in open(tp("cat_bind_pose.skeleton")) if not line.startswith("#")]
eyes = [rotate(joints[j][4:8], joints[j][1:4]) for j in (info["joint_names"].index("eye_R"),
                                                         info["joint_names"].index("eye_L"))]

# --blink 1 on the bind pose: the lids move, nothing 5 units from the eyes does.
for pose_args in (("--bind",), ("--frame", "150")):
    plain = os.path.join(d, "plain.obj")
    shut = os.path.join(d, "shut.obj")
    run("export", TP_CAT, *pose_args, "--out", plain)
    run("export", TP_CAT, *pose_args, "--blink", "1", "--out", shut)
    a, _, _ = read_obj(plain)
    b, _, _ = read_obj(shut)
    moved_near = 0
    for i, (p, q) in enumerate(zip(a, b)):
        from_eyes = min(math.dist(src_v[i], e) for e in eyes)
        if from_eyes > 5.0:
            check(math.dist(p, q) < 1e-4, f"{pose_args}: v {i + 1}, {from_eyes:.1f} from the eyes, moved")
        elif math.dist(p, q) > 0.3:
            moved_near += 1
    check(moved_near > 20, f"{pose_args}: only {moved_near} vertices near the eyes moved with --blink 1")
    zero = os.path.join(d, "zero.obj")
    run("export", TP_CAT, *pose_args, "--blink", "0", "--out", zero)
    check(open(zero).read().split("\n", 1)[1] == open(plain).read().split("\n", 1)[1], "--blink 0 changed the pose")

check("outside" in fails("export", TP_CAT, "--bind", "--blink", "1.5", "--out", os.path.join(d, "x.obj")), "--blink 1.5")
check("cannot blink" in fails("export", "cylinder", "--frame", "1", "--blink", "1", "--out", os.path.join(d, "x.obj")),
      "--blink on the cylinder")

# Bad copies: exit 2, one line naming the file and the line, no output left.
broken = os.path.join(d, "broken")
os.mkdir(broken)
for name in os.listdir(TP_CAT):
    if name != "README.md":
        shutil.copyfile(tp(name), os.path.join(broken, name))
obj_text = open(tp("cat.obj")).read()
anim_text = open(tp("cat.animations")).read()
cases = [
    ("cat.obj", obj_text[: len(obj_text) // 2], r"cat\.obj:\d+: .*(sk lines for 5489 v lines|truncated)"),
    ("cat.obj", obj_text[:-3], r"cat\.obj:30855: the file ends inside this line"),
    ("cat.obj", obj_text.replace("sk 18 1 0 0", "sk 39 1 0 0", 1), r"cat\.obj:\d+: sk joint 39 is beyond"),
    ("cat.obj", obj_text.replace("f 4/4/4 2/2/2 3/3/3", "f 4/4/4 2/2/2 5490/3/3", 1), r"cat\.obj:21958: corner 3 refers to v 5490"),
    ("cat.animations", "\n".join(anim_text.split("\n")[:100]) + "\n", r"cat\.animations:\d+: this frame has"),
    ("cat_bind_pose.skeleton", open(tp("cat_bind_pose.skeleton")).read().replace("\n0 1.13401", "\n40 1.13401"),
     r"cat_bind_pose\.skeleton:\d+: joint 15 has parent 40"),
    ("cat_bind_pose.names", "spine_root\n", r"cat_bind_pose\.names:1: 1 names for the skeleton's 39 joints"),
]
for name, text, pattern in cases:
    with open(os.path.join(broken, name), "w") as out_file:
        out_file.write(text)
    target = os.path.join(d, "out.obj")
    line = fails("export", broken, "--bind", "--out", target)
    check(re.search(pattern, line), f"{name}: {line!r} does not match {pattern!r}")
    check(not os.path.exists(target), f"{name}: left an output file")
    shutil.copyfile(tp(name), os.path.join(broken, name))
run("info", broken)  # the copy restored loads again
shutil.rmtree(d)
print("ok")
