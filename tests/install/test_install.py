"""`make install PREFIX=DIR` (cmake --install BUILD --prefix DIR) gives a layout that
works on its own: the programs in DIR/bin, the importer's helper in
DIR/libexec/skinlab, the project's cat in DIR/share/skinlab/assets/cat, grade's lab
project (lab.hpp, library/CMakeLists.txt, the stubs in student/; not the solution) in
DIR/share/skinlab/lab and the manual pages in DIR/share/man/man1, and nothing else. The installed programs read nothing of
the source or build tree:
- none of the paths of either is in what the programs load (the ELF sections mapped at
  run time: code, strings, data; debugging information is not loaded);
- where the kernel allows user namespaces (`unshare`), the installed programs run with
  the source tree and the build tree hidden under empty folders and the prefix moved to
  another path: `skinlab-cli info cat` (the installed cat: its counts are the source's
  files' own), `export cylinder --out x.obj` (the build's bytes), `convert` then `info`
  of the glTF (an assimp import, through the installed helper), `skinlab --help`, and
  `grade` of the installed stubs (every question not started, exit 1) and of a copy of
  lab/solution (Q10 and Q17 pass, exit 0), built in the user's cache ($XDG_CACHE_HOME);
  elsewhere the same commands run from a folder outside both trees, and the test says
  that it could not hide them.
The installed manual pages render with `man -l`, without a warning, and name every
command and every option that the programs' --help lists.
Usage: test_install.py BUILD_DIR SOURCE_DIR CMAKE"""
import filecmp
import json
import os
import re
import shutil
import struct
import subprocess
import sys

BUILD, SOURCE = (os.path.realpath(a) for a in sys.argv[1:3])
CMAKE = sys.argv[3]
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tests/: scratch.py
from scratch import scratch_dir  # noqa: E402

COMMANDS = ("info", "export", "render", "inspect", "measure", "bench", "convert", "weights", "grade")


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def run(args, **kwargs):
    p = subprocess.run(args, capture_output=True, text=True, timeout=600, **kwargs)
    check(p.returncode == 0, f"{' '.join(args)}: exit {p.returncode}\nstdout: {p.stdout}\nstderr: {p.stderr}")
    return p.stdout, p.stderr


root = scratch_dir(os.path.join(BUILD, "bin"))
prefix = os.path.join(root, "prefix")
run([CMAKE, "--install", BUILD, "--prefix", prefix])

# --- The layout, whole: every file where the programs look for it, and no other.
assets = sorted(os.listdir(os.path.join(SOURCE, "assets", "cat")))
stubs = sorted(os.listdir(os.path.join(SOURCE, "lab", "student")))
lab_files = ["lab.hpp", "library/CMakeLists.txt"] + [f"student/{name}" for name in stubs]
expected = {"bin/skinlab", "bin/skinlab-cli", "libexec/skinlab/skinlab-import",
            "share/man/man1/skinlab.1", "share/man/man1/skinlab-cli.1"} | \
           {f"share/skinlab/assets/cat/{name}" for name in assets} | \
           {f"share/skinlab/lab/{name}" for name in lab_files}
installed = {os.path.relpath(os.path.join(d, n), prefix) for d, _, names in os.walk(prefix) for n in names}
check(installed == expected, f"installed {sorted(installed - expected)} beyond the layout, "
                             f"missing {sorted(expected - installed)}")
for name in assets:
    check(filecmp.cmp(os.path.join(SOURCE, "assets", "cat", name),
                      os.path.join(prefix, "share/skinlab/assets/cat", name), shallow=False), f"{name} differs")
for name in lab_files:
    check(filecmp.cmp(os.path.join(SOURCE, "lab", name), os.path.join(prefix, "share/skinlab/lab", name),
                      shallow=False), f"lab/{name} differs")
for program in ("bin/skinlab", "bin/skinlab-cli", "libexec/skinlab/skinlab-import"):
    check(os.access(os.path.join(prefix, program), os.X_OK), f"{program} is not executable")


# --- No path of the source or build tree in what the programs load.
def loaded_bytes(path):
    """The bytes of an ELF64 file's sections that are mapped at run time (SHF_ALLOC,
    not SHT_NOBITS): code, read-only strings, data, the dynamic section."""
    with open(path, "rb") as f:
        data = f.read()
    check(data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, f"{path}: not a little-endian ELF64 file")
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    out = []
    for i in range(shnum):
        _, sh_type, flags, _, offset, size = struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize)
        if flags & 2 and sh_type != 8:  # SHF_ALLOC, not SHT_NOBITS (.bss)
            out.append(data[offset:offset + size])
    return b"".join(out)


trees = {SOURCE, BUILD, os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])}
# bench's default model is where the build found the course's cat (outside the project).
course_cat = os.environ.get("SKINLAB_TP_CAT", "").encode()
for program in ("bin/skinlab", "bin/skinlab-cli", "libexec/skinlab/skinlab-import"):
    loaded = loaded_bytes(os.path.join(prefix, program))
    if course_cat:
        loaded = loaded.replace(course_cat, b"")
    for tree in trees:
        # A sanitized build names each compiled source in its globals' metadata
        # and checks (AddressSanitizer's module names, UBSan's FILE:LINE:COL): names
        # of sources, never read at run time. Any other path into a tree fails.
        for found in re.findall(re.escape(tree.encode()) + rb"[\w./+-]*", loaded):
            check(re.search(rb"\.(c|cc|cpp|h|hpp)$", found) is not None, f"{program} holds the path {found.decode(errors='replace')}")


# --- The installed programs, run with the source and build trees out of reach.
def counts_of_own_cat():
    """The project's cat's counts from its files: v and f lines, skeleton lines."""
    with open(os.path.join(SOURCE, "assets", "cat", "cat.obj")) as f:
        lines = [line.split(None, 1)[0] for line in f if line.strip()]
    with open(os.path.join(SOURCE, "assets", "cat", "cat.skeleton")) as f:
        joints = sum(1 for line in f if line.strip() and not line.startswith("#"))
    return lines.count("v"), lines.count("f"), joints


work = os.path.join(root, "work")
os.makedirs(work)
# A student's folder: a copy of the solution, outside both trees once they are hidden.
solution = os.path.join(SOURCE, "lab", "solution")
has_solution = os.path.isdir(solution)  # not in the student edition (scripts/student-edition.sh)
if has_solution:
    shutil.copytree(solution, os.path.join(work, "my-lab"))
reference_obj = os.path.join(root, "reference.obj")
run([os.path.join(BUILD, "bin", "skinlab-cli"), "export", "cylinder", "--quiet", "--out", reference_obj])

# The commands, as a shell script run in `work` with the installed programs in `bin`.
session = """set -e
"$BIN/skinlab-cli" info cat > info.txt
"$BIN/skinlab-cli" export cylinder --out x.obj > export.txt
"$BIN/skinlab-cli" convert cylinder --out c.glb > convert.txt
"$BIN/skinlab-cli" info c.glb > info-glb.txt
"$BIN/skinlab" --help > viewer-help.txt
export XDG_CACHE_HOME="$PWD/cache"
status=0; "$BIN/skinlab-cli" grade --json > grade-stubs.json || status=$?; test $status = 1
if [ -d my-lab ]; then "$BIN/skinlab-cli" grade --lab my-lab --question Q10,Q17 --json > grade-mine.json; fi
"""
hide = """set -e
mount -t tmpfs tmpfs /tmp
mkdir /tmp/prefix /tmp/work
mount --bind "$PREFIX" /tmp/prefix
mount --bind "$WORK" /tmp/work
mount -t tmpfs tmpfs "$SOURCE"
if [ -d "$BUILD" ]; then mount -t tmpfs tmpfs "$BUILD"; fi
test ! -e "$SOURCE/CMakeLists.txt" && test ! -e "$BUILD/CMakeCache.txt"
cd /tmp/work
BIN=/tmp/prefix/bin
""" + session
env = dict(os.environ, PREFIX=prefix, WORK=work, SOURCE=SOURCE, BUILD=BUILD)
for variable in ("SKINLAB_IMPORTER", "SKINLAB_LAB_PROJECT", "SKINLAB_LAB_BUILD_ROOT"):
    env.pop(variable, None)
namespaces = subprocess.run(["unshare", "--user", "--map-root-user", "--mount", "true"],
                            capture_output=True).returncode == 0
if namespaces:
    run(["unshare", "--user", "--map-root-user", "--mount", "sh", "-c", hide], env=env)
    print("ran with the source and build trees hidden and the prefix at /tmp/prefix (a private mount)")
else:
    run(["sh", "-c", session], env=dict(env, BIN=os.path.join(prefix, "bin")), cwd=work)
    print("could not hide the source and build trees (no user namespaces here): ran from", work)

with open(os.path.join(work, "info.txt")) as f:
    info = dict(line.split(None, 1) for line in f if re.match(r"(vertices|triangles|joints) ", line))
vertices, triangles, joints = counts_of_own_cat()
check((int(info["vertices"]), int(info["triangles"]), int(info["joints"])) == (vertices, triangles, joints),
      f"info cat: {info}, the files say {vertices} vertices, {triangles} triangles, {joints} joints")
check(filecmp.cmp(os.path.join(work, "x.obj"), reference_obj, shallow=False),
      "the installed export cylinder differs from the build's")
with open(os.path.join(work, "info-glb.txt")) as f:
    glb = f.read()
check(re.search(r"^vertices +1640$", glb, re.M) and re.search(r"^joints +3$", glb, re.M),
      f"info of the converted cylinder (40 x 41 vertices, 3 joints), through the installed helper:\n{glb}")
with open(os.path.join(work, "viewer-help.txt")) as f:
    check(f.read().startswith("usage: skinlab "), "skinlab --help")
# grade: the installed project, the installed stubs by default, built in the user's cache.
with open(os.path.join(work, "grade-stubs.json")) as f:
    stubs_report = json.load(f)
statuses = {q["status"] for q in stubs_report["questions"]}
check(stubs_report["passed"] == 0 and stubs_report["total"] >= 10 and statuses == {"not_started"},
      f"grade of the installed stubs: {stubs_report['passed']} of {stubs_report['total']}, {statuses}")
built = os.listdir(os.path.join(work, "cache", "skinlab", "lab"))
check(any(name.startswith("student-") for name in built), f"grade built the stubs in {built}, not in the cache")
if has_solution:
    with open(os.path.join(work, "grade-mine.json")) as f:
        mine = json.load(f)
    check([(q["id"], q["status"]) for q in mine["questions"]] == [("Q10", "pass"), ("Q17", "pass")],
          f"grade of a copy of the solution: {mine}")
else:
    print("no lab/solution here (the student edition): the installed grade ran on the stubs only")


# --- The manual pages render without a warning and name what --help lists.
def rendered(page):
    p = subprocess.run(["man", "--warnings", "-l", page], capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, MANWIDTH="100", MANPAGER="cat", PAGER="cat", LC_ALL="C.UTF-8"))
    check(p.returncode == 0 and p.stderr == "", f"man -l {page}: exit {p.returncode}, stderr {p.stderr!r}")
    return p.stdout


def options_of(help_text):
    return set(re.findall(r"^  (?:-h, )?(--[a-z-]+)", help_text, re.M))


cli = os.path.join(prefix, "bin", "skinlab-cli")
page = rendered(os.path.join(prefix, "share/man/man1/skinlab-cli.1"))
check(page.startswith("SKINLAB-CLI(1)"), f"skinlab-cli.1 starts with {page[:40]!r}")
sections = re.split(r"^   (\w+)$", page.split("\nCOMMANDS\n", 1)[1], flags=re.M)[1:]
described = dict(zip(sections[::2], sections[1::2]))
check(tuple(described) == COMMANDS, f"skinlab-cli.1's commands: {tuple(described)}")
for command in COMMANDS:
    listed = options_of(run([cli, command, "--help"])[0])
    shown = set(re.findall(r"^       (?:-h, )?(--[a-z-]+)", described[command], re.M))
    check(listed and shown == listed, f"skinlab-cli.1, {command}: {sorted(shown ^ listed)} differ from its --help")
page = rendered(os.path.join(prefix, "share/man/man1/skinlab.1"))
listed = options_of(run([os.path.join(prefix, "bin", "skinlab"), "--help"])[0])
options = page.split("\nOPTIONS\n", 1)[1].split("\nKEYS AND MOUSE\n", 1)[0]
shown = set(re.findall(r"^       (?:-h, )?(--[a-z-]+)", options, re.M))
check(listed and shown == listed, f"skinlab.1: {sorted(shown ^ listed)} differ from skinlab --help")
check(re.search(r"^       Esc +close", page, re.M), "skinlab.1 lists the keys")
for name in ("skinlab.1", "skinlab-cli.1"):
    check(filecmp.cmp(os.path.join(BUILD, "share/man/man1", name), os.path.join(prefix, "share/man/man1", name),
                      shallow=False), f"the installed {name} is not the build's")
print("ok")
