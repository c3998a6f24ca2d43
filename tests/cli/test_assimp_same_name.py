"""A bone and a mesh with the same name (Blender allows it: a mesh "Head" and a bone
"Head"): the bone is bound to its own node, not to the first node of its name, so the
file deforms exactly as the same file with the mesh renamed; the collision is reported
as an import warning naming the bone and both candidates."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gpu"))
from clitest import check, read_obj, run, tmpdir  # noqa: E402
from gltf_file import write_neck  # noqa: E402

OUT = tmpdir()


for binary in (False, True):
    ext = "glb" if binary else "gltf"
    same, renamed = os.path.join(OUT, f"same.{ext}"), os.path.join(OUT, f"renamed.{ext}")
    write_neck(same, "Head", binary)
    write_neck(renamed, "HeadMesh", binary)

    info = json.loads(run("info", same, "--json")[0])
    warnings = [w for w in info["warnings"] if "shares its name" in w]
    check(len(warnings) == 1, f"{ext}: one warning about the name collision, got {info['warnings']}")
    check("'Head'" in warnings[0] and "Root/Head" in warnings[0] and "(a mesh)" in warnings[0],
          f"{ext}: the warning names the bone and both candidates: {warnings[0]}")
    check(info["joint_names"] == ["Root", "Head"] and info["parents"] == [-1, 0],
          f"{ext}: the skeleton is the two bones, Head under Root: {info['joint_names']} {info['parents']}")
    renamed_info = json.loads(run("info", renamed, "--json")[0])
    check(not any("shares its name" in w for w in renamed_info["warnings"]),
          f"{ext}: no collision, no warning: {renamed_info['warnings']}")

    for t in ("0", "0.5", "1"):
        a, b = os.path.join(OUT, f"same_{t}.obj"), os.path.join(OUT, f"renamed_{t}.obj")
        run("export", same, "--clip", "nod", "--time", t, "--out", a)
        run("export", renamed, "--clip", "nod", "--time", t, "--out", b)
        va, vb = read_obj(a)[0], read_obj(b)[0]
        check(len(va) == len(vb) == 8, f"{ext}: eight vertices each")
        worst = max(math.dist(p, q) for p, q in zip(va, vb))
        check(worst <= 1e-5, f"{ext} at t={t}: the same-named file deforms like the renamed one (off by {worst})")
    # Worked by hand: at t = 1 the head turned 90 degrees about z around (0, 1, 0), so
    # the top-right corner (0.5, 2) goes to (0 - 1, 1 + 0.5) = (-1, 1.5).
    top = read_obj(os.path.join(OUT, "same_1.obj"))[0][7]
    check(math.dist(top, (-1.0, 1.5, 0.0)) <= 1e-5, f"{ext}: the head's corner at t=1 is (-1, 1.5, 0), got {top}")
print("ok")
