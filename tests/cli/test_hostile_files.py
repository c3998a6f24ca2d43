"""Hostile and broken input files and outputs (issue: hostile files, parts 2 and 3):
inputs are checked to be regular files within a size cap before anything is
allocated, a UTF-8 byte-order mark is skipped in every text format, timeline numbers
that would overflow a frame count are errors naming the line, and outputs are written
whole or not at all without removing or replacing what the writer did not make."""
import os
import shutil
import stat

from clitest import TP_CAT, check, fails, read_obj, require_course_cat, run, tmpdir

require_course_cat()

d = tmpdir()
out = os.path.join(d, "x.obj")

# A directory, a FIFO and a /proc file where a file is expected: named, no bad_alloc.
files = {k: os.path.join(TP_CAT, n) for k, n in
         (("--mesh", "cat.obj"), ("--skeleton", "cat_bind_pose.skeleton"), ("--animation", "cat.animations"),
          ("--names", "cat_bind_pose.names"))}
empty_dir = os.path.join(d, "dir")  # alone in its parent, so no texture is found beside it
os.mkdir(empty_dir)
for option in files:
    args = []
    for o, path in files.items():
        args += [o, empty_dir if o == option else path]
    line = fails("export", *args, "--frame", "1", "--out", out)
    check("is a directory" in line and "bad_alloc" not in line, f"{option} DIR: {line}")
fifo = os.path.join(d, "fifo")
os.mkfifo(fifo)
line = fails("export", "--mesh", files["--mesh"], "--skeleton", fifo, "--frame", "0", "--out", out)
check("not a regular file" in line, f"a FIFO as --skeleton: {line}")
os.remove(fifo)
line = fails("export", "cylinder", "--script", d, "--time", "0", "--out", out)
check("is a directory" in line, f"a directory as --script: {line}")
proc = os.path.join(d, "proc.skeleton")
os.symlink("/proc/self/status", proc)
line = fails("export", "--mesh", files["--mesh"], "--skeleton", proc, "--frame", "0", "--out", out)
check(line.startswith("skinlab-cli: " + proc), f"a /proc file as --skeleton is read and refused as a skeleton: {line}")
os.remove(proc)
check(not os.path.exists(out), "no output for bad inputs")
os.rmdir(empty_dir)

# A byte-order mark at the start of each course file and of a script: read as if absent.
bom = os.path.join(d, "bom")
os.mkdir(bom)
for name in os.listdir(TP_CAT):
    src = os.path.join(TP_CAT, name)
    with open(src, "rb") as f:
        data = f.read()
    with open(os.path.join(bom, name), "wb") as f:
        f.write((b"\xef\xbb\xbf" if not name.endswith(".png") else b"") + data)
run("export", TP_CAT, "--frame", "3", "--out", out)
plain = read_obj(out)[0]
run("export", bom, "--frame", "3", "--out", out)
check(read_obj(out)[0] == plain, "a BOM in every course file changes nothing")
names = run("info", bom, "--json")[0]
check("\ufeff" not in names and "\\ufeff" not in names, "the first joint's name carries no BOM")
script = os.path.join(d, "bom.script")
with open(script, "wb") as f:
    f.write(b"\xef\xbb\xbfplay bend\nend 1\n")
run("export", "cylinder", "--script", script, "--time", "0.5", "--out", out)
shutil.rmtree(bom)
os.remove(script)
os.remove(out)

# Timeline numbers that would overflow: errors naming the line.
for text, named in (("play bend\nend 1e300\n", "s.script:2: end time 1e300 is beyond"),
                    ("at 1e308 play bend\n", "s.script:1: time 1e308 is beyond"),
                    ("play bend\nspeed 1e-300\n", "s.script:2: speed 1e-300 is outside")):
    s = os.path.join(d, "s.script")
    with open(s, "w") as f:
        f.write(text)
    line = fails("render", "cylinder", "--script", s, "--out", os.path.join(d, "frames"))
    check(named in line, f"{text!r}: {line}")
    check(not os.path.exists(os.path.join(d, "frames")), "no frames directory for a refused script")
with open(s, "w") as f:
    f.write("play bend\nend 100000\n")
line = fails("render", "cylinder", "--script", s, "--out", os.path.join(d, "frames"))
check("more than 10000 frames" in line, f"a script too long to render: {line}")
os.remove(s)
fps_dir = os.path.join(d, "fps")
shutil.copytree(TP_CAT, fps_dir)
with open(os.path.join(TP_CAT, "cat.animations")) as f:
    animation = f.read()
with open(os.path.join(fps_dir, "cat.animations"), "w") as f:
    f.write("# fps 1e-30\n" + animation)
line = fails("info", fps_dir)
check("cat.animations:1: fps 1e-30 is outside" in line, f"# fps 1e-30: {line}")
shutil.rmtree(fps_dir)

# Outputs: a directory is left alone; /dev/null is written in place; /dev/full fails
# with the system's reason; a failure leaves the existing file as it was; a user's
# OUT.tmp is not the writer's temporary.
target = os.path.join(d, "dir.obj")
os.mkdir(target)
check("is a directory" in fails("export", "cylinder", "--frame", "1", "--out", target), "--out DIR")
check(os.path.isdir(target) and os.listdir(target) == [], "the directory is left alone")
os.rmdir(target)
run("export", "cylinder", "--frame", "1", "--out", "/dev/null")
check(stat.S_ISCHR(os.stat("/dev/null").st_mode), "/dev/null is still a device")
if os.path.exists("/dev/full"):
    line = fails("export", "cylinder", "--frame", "1", "--out", "/dev/full")
    check("No space left on device" in line, f"/dev/full: {line}")
existing = os.path.join(d, "existing.obj")
with open(existing, "w") as f:
    f.write("precious\n")
user_tmp = existing + ".tmp"
with open(user_tmp, "w") as f:
    f.write("mine\n")
run("export", "cylinder", "--frame", "1", "--out", existing)
with open(user_tmp) as f:
    check(f.read() == "mine\n", "a user's OUT.tmp is not overwritten")
os.chmod(existing, 0o444)
if os.geteuid() != 0:  # root may write anything: the read-only refusal is a user's case
    check("cannot overwrite" in fails("export", "cylinder", "--frame", "2", "--out", existing), "read-only --out")
os.chmod(existing, 0o644)
check(sorted(os.listdir(d)) == ["existing.obj", "existing.obj.tmp"], f"nothing else left behind: {os.listdir(d)}")
print("ok")
