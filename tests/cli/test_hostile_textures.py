"""Hostile textures and outputs (issue: hostile files): an image is recognized by its
first bytes (PNG and JPEG only, whatever its name), measured from its header before
it is decoded and refused above 8192 x 8192 pixels, and a PNG is encoded in memory
and written whole or not at all (render --out /dev/full: exit 2, "No space left on
device")."""
import os
import resource
import struct
import subprocess
import sys
import time
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gpu"))
from clitest import CLI, TP_CAT, check, fails, require_course_cat, run, tmpdir  # noqa: E402
from gltf_file import FLOAT, IDENTITY, UNSIGNED_SHORT, GltfFile  # noqa: E402

OUT = tmpdir()
require_course_cat()


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def png(width, height, idat=None):
    """An 8-bit RGBA PNG; by default its pixels are all zero (for a huge size, an IDAT
    of only the first rows: the refusal must come from the header, before decoding)."""
    if idat is None:
        idat = zlib.compress(b"".join(b"\0" + b"\0" * 4 * width for _ in range(min(height, 16))))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", idat) + chunk(b"IEND", b""))


def write(name, data):
    path = os.path.join(OUT, name)
    with open(path, "wb") as f:
        f.write(data)
    return path


def timed(*args):
    started = time.monotonic()
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    return p, time.monotonic() - started, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024


cat = ["--mesh", os.path.join(TP_CAT, "cat.obj"), "--skeleton", os.path.join(TP_CAT, "cat_bind_pose.skeleton"),
       "--names", os.path.join(TP_CAT, "cat_bind_pose.names")]
frame = os.path.join(OUT, "frame.png")

# A 12000 x 12000 PNG as the course cat's texture: refused from its header, fast and small.
huge = write("huge.png", png(12000, 12000))
p, seconds, peak_mb = timed("render", *cat, "--texture", huge, "--frame", "0", "--size", "64x48", "--out", frame)
lines = p.stderr.strip().splitlines()
check(p.returncode == 2 and len(lines) == 1 and lines[0].startswith(f"skinlab-cli: {huge}: ") and
      lines[0].endswith("is 12000 x 12000 pixels, over the budget of 8192 x 8192"), f"exit {p.returncode}, {lines}")
check(seconds < 10 and peak_mb < 1024, f"{seconds:.1f} s, {peak_mb:.0f} MB")
check(not os.path.exists(frame), "a refused render left a file")
print(lines[0])
# A GIF named .png as the cat's texture: not a PNG.
gif = write("fake.png", b"GIF89a" + struct.pack("<HH", 64, 64) + b"\0" * 32)
line = fails("info", *cat, "--texture", gif)
check(line == f"skinlab-cli: {gif}: the texture is not a PNG image", line)


def quad_gltf(path, image):
    """One skinned textured quad whose texture is `image` (a glTF image object)."""
    g = GltfFile()
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    attributes = {
        "POSITION": g.accessor("12f", sum([(x, 1 + y, 0.0) for x, y in corners], ()), FLOAT, 4, "VEC3",
                               min=[-1, 0, 0], max=[1, 2, 0]),
        "NORMAL": g.accessor("12f", [0, 0, 1] * 4, FLOAT, 4, "VEC3"),
        "TEXCOORD_0": g.accessor("8f", sum([((x + 1) / 2, (1 - y) / 2) for x, y in corners], ()), FLOAT, 4, "VEC2"),
        "JOINTS_0": g.accessor("16H", [0] * 16, UNSIGNED_SHORT, 4, "VEC4"),
        "WEIGHTS_0": g.accessor("16f", [1, 0, 0, 0] * 4, FLOAT, 4, "VEC4"),
    }
    indices = g.accessor("6H", (0, 1, 2, 0, 2, 3), UNSIGNED_SHORT, 6, "SCALAR")
    ibm = g.accessor("16f", IDENTITY, FLOAT, 1, "MAT4")
    g.write(path, scenes=[{"nodes": [0, 1]}], nodes=[{"name": "root"}, {"name": "quad", "mesh": 0, "skin": 0}],
            meshes=[{"name": "quad", "primitives": [{"attributes": attributes, "indices": indices, "material": 0}]}],
            skins=[{"inverseBindMatrices": ibm, "joints": [0]}],
            materials=[{"name": "m", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
            textures=[{"source": 0}], images=[image])


# 40-byte GIF and TGA headers referenced by a glTF as its texture: refused by their
# first bytes (a warning naming the file; the quad drawn in its material colour).
tga = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 64, 64, 32, 8) + b"\0" * 22
for name, data in (("tex.gif", gif_bytes := b"GIF89a" + struct.pack("<HH", 64, 64) + b"\0" * 30), ("tex.tga", tga),
                   ("tga_named.png", tga)):
    check(len(data) == 40, f"{name}: {len(data)} bytes")
    image = write(name, data)
    model = os.path.join(OUT, name + ".gltf")
    quad_gltf(model, {"uri": name})
    _, err = run("render", model, "--bind", "--size", "64x48", "--out", frame)
    warnings = [line for line in err.splitlines() if "warning" in line]
    check(len(warnings) == 1 and image in warnings[0] and "not a PNG or JPEG image" in warnings[0], f"{name}: {err!r}")
    print(warnings[0])

# The huge PNG inside a glTF (data URI): refused from its header, within 10 s and 1 GB.
import base64  # noqa: E402
model = os.path.join(OUT, "huge.gltf")
quad_gltf(model, {"uri": "data:image/png;base64," + base64.b64encode(png(12000, 12000)).decode()})
p, seconds, peak_mb = timed("render", model, "--bind", "--size", "64x48", "--out", frame)
check(p.returncode == 0 and "12000 x 12000 pixels, over the budget of 8192 x 8192" in p.stderr, p.stderr)
check(seconds < 10 and peak_mb < 1024, f"{seconds:.1f} s, {peak_mb:.0f} MB")
print([line for line in p.stderr.splitlines() if "warning" in line][0])

# A truncated PNG whose header is fine: the decoder's own reason, never "()".
cut = write("cut.png", png(64, 64, idat=b"\x78\x9c\x00"))
model = os.path.join(OUT, "cut.gltf")
quad_gltf(model, {"uri": "cut.png"})
_, err = run("render", model, "--bind", "--size", "64x48", "--out", frame)
check("cannot read the image (" in err and "()" not in err and cut in err, err)

# Honest PNG writer: a full disk is exit 2 with the system's reason; a directory
# given as --out is left alone.
line = fails("render", "cylinder", "--frame", "0", "--size", "64x48", "--out", "/dev/full")
check("/dev/full" in line and "No space left on device" in line, line)
print(line)
folder = os.path.join(OUT, "folder.png")
os.mkdir(folder)
fails("render", "cylinder", "--frame", "0", "--size", "64x48", "--out", folder)
check(os.path.isdir(folder), "a directory given as --out was removed")
print("ok")
