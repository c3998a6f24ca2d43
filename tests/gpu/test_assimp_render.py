"""skinlab-cli render on files read through assimp: a character at a time of its
clip, and a model with more joints than the GPU's skinning array holds, refused
with one line naming the limit (the CPU export of the same file still works)."""
import base64
import json
import os
import struct

from clitest import check, fails, read_obj, run, tmpdir

MODELS = os.environ.get("SKINLAB_ASSIMP_MODELS", "/usr/share/assimp/models")
BCN = os.path.join(MODELS, "X/BCN_Epileptic.X")
SIMPLE = os.path.join(MODELS, "glTF2/simple_skin/simple_skin.gltf")
check(os.path.isfile(BCN) and os.path.isfile(SIMPLE), f"assimp-testmodels missing under {MODELS}")
OUT = tmpdir()


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    check(head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG")
    return struct.unpack(">II", head[16:24])


# A character at a time of its clip, and the glTF tutorial's strip by clip name.
png = os.path.join(OUT, "bcn.png")
run("render", BCN, "--clip", "Epileptisch", "--time", "1.5", "--size", "320x240", "--out", png)
check(png_size(png) == (320, 240), "BCN render size")
png = os.path.join(OUT, "simple.png")
run("render", SIMPLE, "--clip", "animation 0", "--time", "1", "--size", "160x120", "--out", png)
check(png_size(png) == (160, 120), "simple_skin render size")


def write_wide_skeleton(path, joints):
    """A glTF with `joints` joints, all children of one root, and one triangle on the first."""
    buf = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    pos_at = len(buf)
    buf += struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    joints_at = len(buf)
    buf += struct.pack("<12H", *([0, 0, 0, 0] * 3))
    weights_at = len(buf)
    buf += struct.pack("<12f", *([1, 0, 0, 0] * 3))
    ibm_at = len(buf)
    buf += struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1) * joints
    views = [(0, 6), (pos_at, 36), (joints_at, 24), (weights_at, 48), (ibm_at, 64 * joints)]
    g = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "skin": 0}, {"name": "rig", "children": list(range(2, joints + 2))}] +
                 [{"name": f"j{j}"} for j in range(joints)],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 1, "JOINTS_0": 2, "WEIGHTS_0": 3}, "indices": 0}]}],
        "skins": [{"inverseBindMatrices": 4, "joints": list(range(2, joints + 2))}],
        "buffers": [{"byteLength": len(buf),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n} for o, n in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 4, "componentType": 5126, "count": joints, "type": "MAT4"},
        ],
    }
    with open(path, "w") as f:
        json.dump(g, f)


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
