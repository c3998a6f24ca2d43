"""skinlab-cli on files read through assimp (Debian's assimp-testmodels):
info, export --time/--clip/--bind, and the refusals. Expected positions are
worked out by hand from the glTF tutorial file's own data."""
import base64
import json
import math
import os
import struct
import time

from clitest import check, fails, read_obj, run, tmpdir

MODELS = os.environ.get("SKINLAB_ASSIMP_MODELS", "/usr/share/assimp/models")
SIMPLE = os.path.join(MODELS, "glTF2/simple_skin/simple_skin.gltf")
BCN = os.path.join(MODELS, "X/BCN_Epileptic.X")
check(os.path.isfile(SIMPLE) and os.path.isfile(BCN), f"assimp-testmodels missing under {MODELS}")
OUT = tmpdir()


def export(model, *args):
    out = os.path.join(OUT, "out.obj")
    if os.path.exists(out):
        os.remove(out)
    run("export", model, *args, "--out", out)
    return read_obj(out)


def close(a, b, tol=1e-4):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def gltf_positions(path):
    """POSITION of the first primitive, decoded from the file's data URI."""
    g = json.load(open(path))
    acc = g["accessors"][g["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
    view = g["bufferViews"][acc["bufferView"]]
    data = base64.b64decode(g["buffers"][view["buffer"]]["uri"].split(",", 1)[1])
    off = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    return [struct.unpack_from("<3f", data, off + 12 * i) for i in range(acc["count"])]


# info: what BCN_Epileptic holds.
info = json.loads(run("info", BCN, "--json")[0])
check(info["joints"] == 54, f"BCN_Epileptic joints {info['joints']}")
check(info["vertices"] == 5898 + 6108 + 3372, f"vertices {info['vertices']}")
check([c["name"] for c in info["clips"]] == ["Epileptisch"], f"clips {info['clips']}")
check(abs(info["clips"][0]["duration"] - 15840 / 4800) < 1e-4, "duration in seconds from ticksPerSecond")

# --bind: the file's own positions, in its order, where its skin puts them at rest
# (glTF ignores a skinned mesh's node): both joints at (0, 1, 0), both inverse bind
# matrices T(-0.5, -1, 0), so every vertex moved by (-0.5, 0, 0).
vs, _, fs = export(SIMPLE, "--bind")
raw = [(x - 0.5, y, z) for x, y, z in gltf_positions(SIMPLE)]
check(len(vs) == len(raw) == 10 and all(close(a, b) for a, b in zip(vs, raw)), f"bind {vs} vs file {raw}")
check(len(fs) == 8, f"{len(fs)} triangles")

# --time 1: joint 1 turned 90 degrees about z around (0.5, 1) in mesh space, then
# moved by (-0.5, 0) like joint 0: the top vertices (0, 2), (1, 2) land at
# (-1, 0.5), (-1, 1.5); vertex 4 (0, 1), half on each, at (-0.25, 0.75).
vs, _, _ = export(SIMPLE, "--time", "1")
for i, want in ((8, (-1, 0.5, 0)), (9, (-1, 1.5, 0)), (4, (-0.25, 0.75, 0))):
    check(close(vs[i], want, 1e-3), f"--time 1: vertex {i} at {vs[i]}, expected {want}")
# --time 0.5: the file's key (0, 0, 0.383, 0.924), about 45 degrees.
a = 2 * math.atan2(0.383, 0.924)
top = (-0.5 * math.cos(a) - math.sin(a), -0.5 * math.sin(a) + math.cos(a) + 1, 0)
vs, _, _ = export(SIMPLE, "--time", "0.5")
check(close(vs[8], top, 1e-4), f"--time 0.5: vertex 8 at {vs[8]}, expected {top}")
# Wrapping at the clip's end (5.5 s): 6.5 s is 1 s.
a1, _, _ = export(SIMPLE, "--time", "1")
a2, _, _ = export(SIMPLE, "--time", "6.5")
check(all(close(p, q, 1e-5) for p, q in zip(a1, a2)), "--time 6.5 is not --time 1")

# A character: --clip by name, --time, the whole mesh in file order.
v1, _, f1 = export(BCN, "--clip", "Epileptisch", "--time", "1.25")
vb, _, fb = export(BCN, "--bind")
check(len(v1) == len(vb) == info["vertices"] and f1 == fb, "BCN export keeps vertices and faces")
check(max(abs(p[k] - q[k]) for p, q in zip(v1, vb) for k in range(3)) > 1e-3, "--time 1.25 does not move BCN")

# Refusals: one line, exit status 2, naming what is wrong.
line = fails("export", SIMPLE, "--time", "1", "--frame", "2", "--out", os.path.join(OUT, "x.obj"))
check("--time" in line and "--frame" in line, line)
line = fails("export", BCN, "--clip", "nope", "--out", os.path.join(OUT, "x.obj"))
check("Epileptisch" in line, line)
line = fails("export", os.path.join(MODELS, "FBX/box.fbx"), "--out", os.path.join(OUT, "x.obj"))
check("box.fbx" in line and "no bones" in line, line)
garbage = os.path.join(OUT, "garbage.gltf")
with open(garbage, "w") as f:
    f.write("{ not json\n")
line = fails("info", garbage)
check(garbage in line, line)
# A format that holds no skeleton is refused before assimp reads it: Debian's broken
# OFF file claims billions of vertices (assimp spends a minute and 16 GB on it).
oom = os.path.join(MODELS, "invalid/OutOfMemory.off")
started = time.monotonic()
line = fails("info", oom)
check(oom in line and "the OFF format holds no skeleton" in line, line)
check(time.monotonic() - started < 10, f"refusing {oom} took {time.monotonic() - started:.1f} s")
line = fails("export", os.path.join(MODELS, "PLY/cube.ply"), "--out", os.path.join(OUT, "x.obj"))
check("cube.ply" in line and "PLY format holds no skeleton" in line, line)
check(not os.path.exists(os.path.join(OUT, "x.obj")), "a refused export left a file")
print("ok")
