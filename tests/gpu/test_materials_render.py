"""Materials of an imported file, end to end: a glTF with three quads, one mesh
each, red (a colour), green (a texture beside the file) and blue (a colour whose
texture cannot be read). `info` lists each mesh's colour and texture; `render`
draws each quad in its own material, left to right, and warns on one line about
the unreadable texture."""
import base64
import json
import os
import struct
import zlib

from clitest import check, run, tmpdir
from gltf_file import FLOAT, IDENTITY, UNSIGNED_SHORT, GltfFile
from png_image import png_rgba

OUT = tmpdir()


def write_png(path, width, height, rgba):
    """An 8-bit RGBA PNG of one colour."""
    raw = b"".join(b"\0" + bytes(rgba) * width for _ in range(height))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def write_quads(path, green_image="file"):
    """Three 2 x 2 quads in z = 0 centred at x = -3, 0, 3, each its own mesh and
    material, all on one joint (identity inverse bind matrix). The green texture
    is green.png beside the file, or inside it: "data-uri" (a .gltf) or "buffer"
    (a buffer view of a .glb)."""
    g = GltfFile()
    meshes, nodes = [], [{"name": "root"}]
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    for q in range(3):
        cx = 3.0 * (q - 1)
        attributes = {
            "POSITION": g.accessor("12f", sum([(cx + x, 1 + y, 0.0) for x, y in corners], ()), FLOAT, 4, "VEC3",
                                   min=[cx - 1, 0, 0], max=[cx + 1, 2, 0]),
            "NORMAL": g.accessor("12f", [0, 0, 1] * 4, FLOAT, 4, "VEC3"),
            "TEXCOORD_0": g.accessor("8f", sum([((x + 1) / 2, (1 - y) / 2) for x, y in corners], ()), FLOAT, 4,
                                     "VEC2"),
            "JOINTS_0": g.accessor("16H", [0, 0, 0, 0] * 4, UNSIGNED_SHORT, 4, "VEC4"),
            "WEIGHTS_0": g.accessor("16f", [1, 0, 0, 0] * 4, FLOAT, 4, "VEC4"),
        }
        indices = g.accessor("6H", (0, 1, 2, 0, 2, 3), UNSIGNED_SHORT, 6, "SCALAR")
        meshes.append({"name": f"quad {q}", "primitives": [{"attributes": attributes, "indices": indices,
                                                             "material": q}]})
        nodes.append({"name": f"quad node {q}", "mesh": q, "skin": 0})
    ibm = g.accessor("16f", IDENTITY, FLOAT, 1, "MAT4")
    with open(os.path.join(OUT, "green.png"), "rb") as f:
        png = f.read()
    green = {"file": {"uri": "green.png"},
             "data-uri": {"uri": "data:image/png;base64," + base64.b64encode(png).decode()},
             "buffer": {"bufferView": g.view(png) if green_image == "buffer" else None, "mimeType": "image/png"}}
    write = g.write_glb if green_image == "buffer" else g.write
    write(path, scenes=[{"nodes": [0, 1, 2, 3]}], nodes=nodes, meshes=meshes,
            skins=[{"inverseBindMatrices": ibm, "joints": [0]}],
            materials=[
                {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.1, 0.1, 1]}},
                {"name": "green texture", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1],
                                                                   "baseColorTexture": {"index": 0}}},
                {"name": "blue, unreadable texture",
                 "pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.2, 0.9, 1], "baseColorTexture": {"index": 1}}},
            ],
            textures=[{"source": 0}, {"source": 1}], images=[green[green_image], {"uri": "broken.png"}])


write_png(os.path.join(OUT, "green.png"), 4, 4, (0, 255, 0, 255))
quads = os.path.join(OUT, "quads.gltf")
write_quads(quads)
with open(os.path.join(OUT, "broken.png"), "w") as f:
    f.write("this is no image\n")

# info: each mesh's colour (the file's baseColorFactor) and texture, in file order.
info = json.loads(run("info", quads, "--json")[0])
meshes = info["meshes"]
check([m["name"] for m in meshes] == ["quad 0", "quad 1", "quad 2"], f"meshes {meshes}")
for m, want in zip(meshes, [(0.9, 0.1, 0.1, 1), (1, 1, 1, 1), (0.1, 0.2, 0.9, 1)]):
    check(all(abs(a - b) < 1e-6 for a, b in zip(m["base_color"], want)), f"{m['name']}: colour {m['base_color']}")
check(meshes[0]["texture"] == "", "quad 0 has no texture")
check(os.path.samefile(meshes[1]["texture"], os.path.join(OUT, "green.png")), f"quad 1's texture {meshes[1]['texture']}")

# render: exit 0, one warning line naming the unreadable file and its mesh.
png = os.path.join(OUT, "quads.png")
_, err = run("render", quads, "--bind", "--size", "400x300", "--out", png)
warnings = [line for line in err.splitlines() if "warning" in line]
check(len(warnings) == 1 and "broken.png" in warnings[0] and "quad 2" in warnings[0], f"stderr: {err!r}")

# Each quad in its own hue, left to right as the default camera sees x.
width, height, rows = png_rgba(png)
found = {0: [], 1: [], 2: []}
for y, row in enumerate(rows):
    for x in range(width):
        rgb = row[4 * x:4 * x + 3]
        for c in range(3):
            if rgb[c] > 40 and all(rgb[c] > 2 * rgb[k] for k in range(3) if k != c):
                found[c].append(x)
counts = {c: len(xs) for c, xs in found.items()}
check(all(n > 0.01 * width * height for n in counts.values()), f"pixels of each hue (red, green, blue): {counts}")
mean_x = [sum(found[c]) / len(found[c]) for c in range(3)]
check(mean_x[0] < mean_x[1] < mean_x[2], f"mean columns of red, green, blue: {mean_x}")

# The same green texture inside the file, as a data URI and as a .glb's buffer view:
# listed as embedded, and drawn exactly as the file beside it draws.
for mode, name in (("data-uri", "embedded.gltf"), ("buffer", "embedded.glb")):
    path = os.path.join(OUT, name)
    write_quads(path, mode)
    mesh = json.loads(run("info", path, "--json")[0])["meshes"][1]
    check(mesh["texture"] == "" and mesh["embedded_texture"] != "", f"{name}: quad 1 {mesh}")
    out = os.path.join(OUT, name + ".png")
    run("render", path, "--bind", "--size", "400x300", "--out", out)
    check(png_rgba(out)[2] == rows, f"{name}: the embedded texture draws differently from green.png")
    print(f"{name}: embedded texture {mesh['embedded_texture']} drawn as the file beside it")
print("ok")
