"""skinlab-cli render on files read through assimp: a character at a time of its
clip, and a model with more joints than the GPU's skinning array holds, refused
with one line naming the limit (the CPU export of the same file still works)."""
import json
import os

from clitest import check, fails, read_obj, run, tmpdir
from gltf_file import FLOAT, IDENTITY, GltfFile, one_triangle
from png_image import png_size

MODELS = os.environ.get("SKINLAB_ASSIMP_MODELS", "/usr/share/assimp/models")
BCN = os.path.join(MODELS, "X/BCN_Epileptic.X")
SIMPLE = os.path.join(MODELS, "glTF2/simple_skin/simple_skin.gltf")
check(os.path.isfile(BCN) and os.path.isfile(SIMPLE), f"assimp-testmodels missing under {MODELS}")
OUT = tmpdir()


# A character at a time of its clip, and the glTF tutorial's strip by clip name.
png = os.path.join(OUT, "bcn.png")
run("render", BCN, "--clip", "Epileptisch", "--time", "1.5", "--size", "320x240", "--out", png)
check(png_size(png) == (320, 240), "BCN render size")
png = os.path.join(OUT, "simple.png")
run("render", SIMPLE, "--clip", "animation 0", "--time", "1", "--size", "160x120", "--out", png)
check(png_size(png) == (160, 120), "simple_skin render size")


def write_wide_skeleton(path, joints):
    """A glTF with `joints` joints, all children of one root, and one triangle on the first."""
    g = GltfFile()
    attributes, indices = one_triangle(g, 0)
    ibm = g.accessor(f"{16 * joints}f", IDENTITY * joints, FLOAT, joints, "MAT4")
    g.write(path, scenes=[{"nodes": [0, 1]}],
            nodes=[{"mesh": 0, "skin": 0}, {"name": "rig", "children": list(range(2, joints + 2))}] +
                  [{"name": f"j{j}"} for j in range(joints)],
            meshes=[{"primitives": [{"attributes": attributes, "indices": indices}]}],
            skins=[{"inverseBindMatrices": ibm, "joints": list(range(2, joints + 2))}])


# 5000 joints: more than any GL's vertex uniforms hold as mat4s (4096 components
# on common desktop drivers, 16384 on llvmpipe: at most about 1000 matrices).
wide = os.path.join(OUT, "wide.gltf")
write_wide_skeleton(wide, 5000)
info = json.loads(run("info", wide, "--json")[0])
check(info["joints"] == 5001, f"the wide skeleton has {info['joints']} joints (5000 and their root)")
line = fails("render", wide, "--out", os.path.join(OUT, "wide.png"))
check("5001 joints are too many for GPU skinning" in line and "at most" in line, line)
check(not os.path.exists(os.path.join(OUT, "wide.png")), "a refused render left a file")
# The CPU has no such limit.
run("export", wide, "--bind", "--out", os.path.join(OUT, "wide.obj"))
vs, _, fs = read_obj(os.path.join(OUT, "wide.obj"))
check(len(vs) == 3 and len(fs) == 1, "the wide model's export")
print("ok")
