"""Helpers for the viewer's end-to-end tests: an Xvfb display of our own, runs of
the skinlab binary, and PNG files read back without third-party modules."""
import os
import struct
import subprocess
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tests/: scratch.py
from scratch import scratch_dir  # noqa: E402

BIN = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/bin")
VIEWER = os.path.join(BIN, "skinlab")


class Xvfb:
    """An X server on a free display number (Xvfb picks it: -displayfd)."""

    def __enter__(self):
        read_fd, write_fd = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
            pass_fds=[write_fd], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        number = b""
        with os.fdopen(read_fd, "rb") as r:
            while not number.endswith(b"\n"):
                chunk = r.read(1)
                if not chunk:
                    raise AssertionError("Xvfb exited before giving its display number")
                number += chunk
        self.display = ":" + number.decode().strip()
        return self

    def __exit__(self, *exc):
        self.process.terminate()
        self.process.wait(timeout=30)

    def env(self):
        e = dict(os.environ)
        e["DISPLAY"] = self.display
        e.pop("WAYLAND_DISPLAY", None)
        return e


def run(args, env, expect=0, cwd=None):
    """Runs the viewer; checks its exit status; returns (stdout, stderr)."""
    p = subprocess.run([VIEWER, *map(str, args)], capture_output=True, text=True, timeout=300, env=env, cwd=cwd)
    if p.returncode != expect:
        raise AssertionError(f"skinlab {' '.join(map(str, args))}: exit {p.returncode}, expected {expect}\n"
                             f"stdout: {p.stdout}\nstderr: {p.stderr}")
    return p.stdout, p.stderr


def steady_allocations(out):
    """The heap allocations of the last frames, from the viewer's --frames summary line."""
    line = [l for l in out.splitlines() if "heap allocations" in l]
    check(len(line) == 1, f"no allocation summary in {out!r}")
    words = line[0].split()
    return int(words[words.index("start,") + 1])


def read_png(path):
    """(width, height, rows): rows of (r, g, b) tuples, top row first. 8-bit RGB/RGBA only."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(f"{path}: not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise AssertionError(f"{path}: depth {depth} colour type {colour} not handled")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        filt, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if filt == 1:
                line[i] = (line[i] + a) & 255
            elif filt == 2:
                line[i] = (line[i] + b) & 255
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def differ(p, q, threshold=8):
    return max(abs(p[0] - q[0]), abs(p[1] - q[1]), abs(p[2] - q[2])) > threshold


def count_differing(a, b, threshold=8):
    """Pixels of two same-sized images whose largest channel difference exceeds threshold."""
    assert a[0] == b[0] and a[1] == b[1], "images of different sizes"
    return sum(differ(p, q, threshold) for ra, rb in zip(a[2], b[2]) for p, q in zip(ra, rb))


def tmpdir():
    """A new empty folder in the build tree (see tests/scratch.py)."""
    return scratch_dir(BIN)


def check(condition, message):
    if not condition:
        raise AssertionError(message)
