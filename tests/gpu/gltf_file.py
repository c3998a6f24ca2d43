"""Small glTF 2.0 files written by the tests: one embedded buffer that accessors are
appended to, and the document's other parts given by the caller."""
import base64
import json
import math
import struct

FLOAT, UNSIGNED_SHORT = 5126, 5123
IDENTITY = (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)


class GltfFile:
    def __init__(self):
        self.buffer = b""
        self.views = []
        self.accessors = []

    def accessor(self, fmt, values, component, count, kind, **extra):
        """Packs `values` with struct format `fmt` (little-endian) as a new accessor; returns its index."""
        self.buffer += b"\0" * (-len(self.buffer) % 4)
        data = struct.pack("<" + fmt, *values)
        self.views.append({"buffer": 0, "byteOffset": len(self.buffer), "byteLength": len(data)})
        self.buffer += data
        self.accessors.append({"bufferView": len(self.views) - 1, "componentType": component, "count": count,
                               "type": kind, **extra})
        return len(self.accessors) - 1

    def view(self, data):
        """`data` (an image file's bytes, say) as a new buffer view; returns its index."""
        self.buffer += b"\0" * (-len(self.buffer) % 4)
        self.views.append({"buffer": 0, "byteOffset": len(self.buffer), "byteLength": len(data)})
        self.buffer += data
        return len(self.views) - 1

    def document(self, **parts):
        return {"asset": {"version": "2.0"}, "scene": 0, **parts, "bufferViews": self.views,
                "accessors": self.accessors}

    def write(self, path, **parts):
        """The document (nodes, meshes, skins, ...) with this file's buffer, views and accessors."""
        g = self.document(**parts)
        g["buffers"] = [{"byteLength": len(self.buffer),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(self.buffer).decode()}]
        with open(path, "w") as f:
            json.dump(g, f)

    def write_glb(self, path, **parts):
        """The same as one binary glTF: a JSON chunk, then the buffer as the BIN chunk."""
        g = self.document(**parts)
        self.buffer += b"\0" * (-len(self.buffer) % 4)
        g["buffers"] = [{"byteLength": len(self.buffer)}]
        text = json.dumps(g).encode()
        text += b" " * (-len(text) % 4)
        chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(self.buffer), b"BIN\0") + \
            self.buffer
        with open(path, "wb") as f:
            f.write(struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks)


def one_triangle(g, joint):
    """(attributes, indices) of the triangle (0, 0, 0), (1, 0, 0), (0, 1, 0), all on `joint`."""
    attributes = {"POSITION": g.accessor("9f", (0, 0, 0, 1, 0, 0, 0, 1, 0), FLOAT, 3, "VEC3",
                                         min=[0, 0, 0], max=[1, 1, 0]),
                  "JOINTS_0": g.accessor("12H", [joint, 0, 0, 0] * 3, UNSIGNED_SHORT, 3, "VEC4"),
                  "WEIGHTS_0": g.accessor("12f", [1, 0, 0, 0] * 3, FLOAT, 3, "VEC4")}
    return attributes, g.accessor("3H", (0, 1, 2), UNSIGNED_SHORT, 3, "SCALAR")


def write_neck(path, mesh_name, binary):
    """A strip from y = 0 to y = 2: the lower row on bone "Root", the upper rows on bone
    "Head" (at y = 1), which turns 90 degrees about z over one second. The skinned mesh's
    node is called `mesh_name`, turned and placed off the origin (glTF ignores that
    transform for a skinned mesh, so only a wrong binding would use it)."""
    g = GltfFile()
    xs, ys = (0.0, 0.5), (0.0, 1.0, 1.5, 2.0)
    positions = [c for y in ys for x in xs for c in (x, y, 0.0)]
    joints = [j for y in ys for _ in xs for j in ((0 if y < 1.0 else 1), 0, 0, 0)]
    weights = [w for _ in ys for _ in xs for w in (1.0, 0.0, 0.0, 0.0)]
    n = len(xs) * len(ys)
    quads = [(r * 2, r * 2 + 1, r * 2 + 3, r * 2 + 2) for r in range(len(ys) - 1)]
    indices = [i for a, b, c, d in quads for i in (a, b, c, a, c, d)]
    attributes = {"POSITION": g.accessor(f"{3 * n}f", positions, FLOAT, n, "VEC3", min=[0, 0, 0], max=[0.5, 2, 0]),
                  "JOINTS_0": g.accessor(f"{4 * n}H", joints, UNSIGNED_SHORT, n, "VEC4"),
                  "WEIGHTS_0": g.accessor(f"{4 * n}f", weights, FLOAT, n, "VEC4")}
    index = g.accessor(f"{len(indices)}H", indices, UNSIGNED_SHORT, len(indices), "SCALAR")
    # Inverse bind matrices: Root at the origin, Head at y = 1.
    ibm = g.accessor("32f", (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                             1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1), FLOAT, 2, "MAT4")
    s = math.sqrt(0.5)
    times = g.accessor("2f", (0.0, 1.0), FLOAT, 2, "SCALAR", min=[0.0], max=[1.0])
    turns = g.accessor("8f", (0, 0, 0, 1, 0, 0, s, s), FLOAT, 2, "VEC4")
    parts = dict(
        scenes=[{"nodes": [2, 0]}],  # the mesh first, as Blender writes it
        nodes=[{"name": "Root", "children": [1]},
               {"name": "Head", "translation": [0, 1, 0]},
               {"name": mesh_name, "mesh": 0, "skin": 0, "translation": [5, -3, 0], "rotation": [s, 0, 0, s]}],
        meshes=[{"name": mesh_name, "primitives": [{"attributes": attributes, "indices": index}]}],
        skins=[{"inverseBindMatrices": ibm, "joints": [0, 1]}],
        animations=[{"name": "nod", "samplers": [{"input": times, "output": turns}],
                     "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}]}])
    (g.write_glb if binary else g.write)(path, **parts)
