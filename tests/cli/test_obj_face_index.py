"""OBJ face indices past the vertices or past INT_MAX (tinyobjloader keeps 32 bits:
4294967298 would read as 2, a garbage triangle): one line naming the file and the
f line, exit 2, no output file. On a copy of the project's cat (assets/cat)."""
import os
import shutil

from clitest import SOURCE_DIR, check, fails, tmpdir

ASSETS = os.path.join(SOURCE_DIR, "assets", "cat")
d = tmpdir()
out = os.path.join(d, "x.obj")
with open(os.path.join(ASSETS, "cat.obj")) as f:
    lines = f.read().split("\n")
first_face = next(i for i, line in enumerate(lines) if line.startswith("f "))
vertices = sum(1 for line in lines if line.startswith("v "))

cases = [
    ("4294967298/1/1", "v index 4294967298 is beyond the largest index an OBJ reader keeps (2147483647)"),
    ("2147483648/1/1", "v index 2147483648 is beyond"),
    (f"{vertices + 1}/1/1", f"corner 1 refers to v {vertices + 1} but the file has {vertices} v lines"),
]
for corner, says in cases:
    model = os.path.join(d, "cat")
    shutil.copytree(ASSETS, model)
    bad = list(lines)
    bad[first_face] = "f " + corner + " " + " ".join(bad[first_face].split()[2:])
    obj = os.path.join(model, "cat.obj")
    with open(obj, "w") as f:
        f.write("\n".join(bad))
    line = fails("export", model, "--frame", "0", "--out", out)
    where = f"{obj}:{first_face + 1}: "
    check(where in line and says in line, f"{corner}: {line!r} does not say {where}... {says}")
    check(not os.path.exists(out), f"{corner}: left an output file")
    shutil.rmtree(model)
print("ok")
