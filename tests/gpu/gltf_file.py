"""Small glTF 2.0 files written by the tests: one embedded buffer that accessors are
appended to, and the document's other parts given by the caller."""
import base64
import json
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
