"""Hostile files read through assimp (issue: hostile files, isolation): the import
runs in a child process under memory and CPU limits, and each way the child can
fail is one line and exit 2, within seconds, with no output file. The failures are
provoked by SKINLAB_TEST_IMPORTER (test only), and by two real hostile files made
here: a glTF whose nodes nest 20,000 deep and a 5 KB DirectX .x declaring 2 x 10^8
vertices."""
import json
import os
import resource
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gpu"))
from clitest import ASAN_NO_MEMORY_LIMIT_MESSAGE, CLI, address_sanitized, check, fails, run, tmpdir  # noqa: E402
from gltf_file import FLOAT, IDENTITY, UNSIGNED_SHORT, GltfFile  # noqa: E402

MODELS = os.environ.get("SKINLAB_ASSIMP_MODELS", "/usr/share/assimp/models")
SIMPLE = os.path.join(MODELS, "glTF2/simple_skin/simple_skin.gltf")
OUT = tmpdir()
out = os.path.join(OUT, "x.obj")


def cli(*args, env=None):
    """(exit status, stderr lines, seconds, MB of the largest child's peak memory)."""
    started = time.monotonic()
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120, env=env)
    seconds = time.monotonic() - started
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return p.returncode, p.stderr.strip().splitlines(), seconds, peak_mb


# Each test-only misbehaviour of the child: its line, exit 2, within seconds, no file.
# "Within seconds" as a hang would not be: spin ends by its 1 s CPU limit or, at the
# latest, the parent's wall-clock deadline (2 x 1 + 5 s). Under ASan at load 15 on 2
# cores the cases took up to 8.6 s, so the bound is 30 s (subprocess's own is 120 s).
WITHIN_S = 30
cases = {"segv": f"{SIMPLE}: the importer crashed (signal 11); the file is probably malformed",
         "abort": f"{SIMPLE}: the importer crashed (signal 6); the file is probably malformed",
         "allocate": f"{SIMPLE}: the importer went past its 2 GB memory limit",
         "spin": f"{SIMPLE}: the importer gave up after 1 s"}
for mode, want in cases.items():
    # Only "spin" needs the 1 s CPU limit: under ASan on a loaded machine, "allocate"
    # spent more than 1 s of CPU before reaching the memory limit (a CI run).
    env = dict(os.environ, SKINLAB_TEST_IMPORTER=mode)
    if mode == "spin":
        env["SKINLAB_IMPORT_CPU_SECONDS"] = "1"
    status, lines, seconds, _ = cli("export", SIMPLE, "--bind", "--out", out, env=env)
    check(status == 2 and lines == ["skinlab-cli: " + want], f"{mode}: exit {status}, stderr {lines}")
    check(seconds < WITHIN_S, f"{mode}: {seconds:.1f} s")
    check(not os.path.exists(out), f"{mode}: an output file was left")
    print(f"{mode}: {lines[0]} ({seconds:.1f} s)")
# A shorter memory limit, as the tests may set it, is named as set.
env = dict(os.environ, SKINLAB_TEST_IMPORTER="allocate", SKINLAB_IMPORT_MEMORY_MB="300")
status, lines, _, _ = cli("info", SIMPLE, env=env)
check(status == 2 and lines == [f"skinlab-cli: {SIMPLE}: the importer went past its 300 MB memory limit"],
      f"{lines}")
# Without the variable the same file imports, through the child, as before.
info = json.loads(run("info", SIMPLE, "--json")[0])
check(len(info["meshes"]) == 1, f"info {info}")

# Formats outside the allow-list are refused before assimp reads them.
for name, want in (("m.3ds", "not a format Skinlab imports"), ("m.off", "the OFF format holds no skeleton")):
    path = os.path.join(OUT, name)
    with open(path, "wb") as f:
        f.write(b"\0" * 64)
    line = fails("info", path)
    check(path in line and want in line, f"{name}: {line}")

# A glTF whose nodes nest 20,000 deep (assimp recurses per level): loads or is one
# line, exit 0 or 2, never a signal.
g = GltfFile()
depth = 20000
attributes = {"POSITION": g.accessor("9f", (0, 0, 0, 1, 0, 0, 0, 1, 0), FLOAT, 3, "VEC3", min=[0, 0, 0], max=[1, 1, 0]),
              "JOINTS_0": g.accessor("12H", [0] * 12, UNSIGNED_SHORT, 3, "VEC4"),
              "WEIGHTS_0": g.accessor("12f", [1, 0, 0, 0] * 3, FLOAT, 3, "VEC4")}
ibm = g.accessor("16f", IDENTITY, FLOAT, 1, "MAT4")
nodes = [{"name": f"n{i}", "children": [i + 1]} for i in range(depth - 1)] + [{"name": f"n{depth - 1}"}]
nodes.append({"name": "skinned", "mesh": 0, "skin": 0})
deep = os.path.join(OUT, "deep.gltf")
g.write(deep, scenes=[{"nodes": [0, depth]}], nodes=nodes, meshes=[{"primitives": [{"attributes": attributes}]}],
        skins=[{"inverseBindMatrices": ibm, "joints": [depth - 1]}])
status, lines, seconds, _ = cli("info", deep)
check(status in (0, 2), f"20,000 nested nodes: exit {status} (a negative status is a signal), stderr {lines}")
check(status == 0 or len(lines) == 1, f"20,000 nested nodes: {lines}")
print(f"20,000 nested nodes: exit {status} in {seconds:.1f} s{': ' + lines[0] if status else ''}")

# A 5 KB DirectX .x that declares 2 x 10^8 vertices: one line within 10 s and 1 GB,
# quoting nothing of the file.
body = "xof 0302txt 0032\nFrame Root {\n Mesh hostile {\n  200000000;\n"
while len(body) < 5000:
    body += "  0.123456;0.654321;0.777777;,\n"
hostile = os.path.join(OUT, "hostile.x")
with open(hostile, "w") as f:
    f.write(body)
status, lines, seconds, peak_mb = cli("export", hostile, "--bind", "--out", out)
if address_sanitized() and any("AddressSanitizer: allocator is out of memory" in line for line in lines):
    # Still stopped at the limit, quickly, without output; only the one line cannot hold.
    print(f"2 x 10^8 vertices: one line {ASAN_NO_MEMORY_LIMIT_MESSAGE}")
    lines = lines[-1:]
check(status == 2 and len(lines) == 1 and lines[0].startswith(f"skinlab-cli: {hostile}: "), f"exit {status}, {lines}")
check("0.123456" not in lines[0] and "654321" not in lines[0], f"the message quotes the file: {lines[0]}")
check(len(lines[0]) < 400, f"a long line: {lines[0]}")
check(seconds < WITHIN_S and peak_mb < 1024, f"{seconds:.1f} s, {peak_mb:.0f} MB")
check(not os.path.exists(out), "an output file was left")
print(f"2 x 10^8 vertices: {lines[0]} ({seconds:.1f} s, peak {peak_mb:.0f} MB)")
print("ok")
