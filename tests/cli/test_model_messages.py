"""Messages about the model that help: a missing file says it does not exist and lists
every accepted form, the imported formats too; an OBJ without a skeleton says what is
missing beside it, where, and how to name it; a path is never said twice."""
import os
import shutil

from clitest import SOURCE_DIR, check, fails, tmpdir

d = tmpdir()
missing = os.path.join(d, "nothere.fbx")
line = fails("info", missing)
check(f"{missing}: no such file or directory" in line, f"missing file: {line!r}")
for form in ("cylinder", "cat", "course's formats", ".skeleton", "glTF (.gltf, .glb)", "FBX", ".dae"):
    check(form in line, f"missing file: {form!r} is not among the accepted forms: {line!r}")

# An OBJ alone, as a file and as its directory.
alone = os.path.join(d, "alone")
os.mkdir(alone)
obj = os.path.join(alone, "cat.obj")
shutil.copy(os.path.join(SOURCE_DIR, "assets", "cat", "cat.obj"), obj)
line = fails("info", obj)
check(line.startswith(f"skinlab-cli: {obj}: no *.skeleton file beside this OBJ in {alone}/"), f"OBJ alone: {line!r}")
check("*.animations" in line and "--skeleton FILE" in line, f"OBJ alone: {line!r}")
line = fails("info", alone)
check(f"{alone}: no *.skeleton file beside cat.obj in {alone}/" in line, f"directory with an OBJ alone: {line!r}")

# A file assimp cannot read: its path once.
garbage = os.path.join(d, "garbage.fbx")
with open(garbage, "wb") as f:
    f.write(b"not an FBX at all" * 50)
line = fails("info", garbage)
check(line.count(garbage) == 1, f"the path is repeated: {line!r}")
print("ok")
