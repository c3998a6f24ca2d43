"""scripts/student-edition.sh OUT: the tree it writes holds the project's files but
lab/solution, configures, builds its lab (the stubs, through its own lab project)
and grades it "not started" everywhere; its tests of the solution say they are
skipped, and why. With SKINLAB_EDITION_FULL=1 the whole tree is built and its
whole suite run as well (minutes: for a release, not for every `make test`)."""
import os
import subprocess

from labtest import BIN, QUESTIONS, SOURCE_DIR, check, grade_json, scratch_dir

edition = os.path.join(scratch_dir(BIN), "edition")
p = subprocess.run([os.path.join(SOURCE_DIR, "scripts", "student-edition.sh"), edition], capture_output=True,
                   text=True, timeout=600)
check(p.returncode == 0 and "without lab/solution" in p.stdout, f"student-edition.sh: {p.returncode} {p.stdout} {p.stderr}")


def files(root, skip=()):
    found = set()
    for folder, dirs, names in os.walk(root):
        rel = os.path.relpath(folder, root)
        dirs[:] = [d for d in dirs if d != ".git" and os.path.normpath(os.path.join(rel, d)) not in skip
                   and not d.startswith("build")]
        found.update(os.path.normpath(os.path.join(rel, n)) for n in names)
    return found


written = files(edition)
check(not os.path.exists(os.path.join(edition, "lab", "solution")), "lab/solution was handed out")
# Every file written is the project's, byte for byte; every source file of the
# project (but the solution's) is written.
for f in written:
    with open(os.path.join(edition, f), "rb") as a, open(os.path.join(SOURCE_DIR, f), "rb") as b:
        check(a.read() == b.read(), f"{f} differs from the project's")
source_kinds = (".cpp", ".hpp", ".h", ".c", ".py", ".sh", ".cmake", ".txt", ".md", ".vert", ".frag", ".geom", ".list")
expected = {f for f in files(SOURCE_DIR, skip={os.path.join("lab", "solution")})
            if f.endswith(source_kinds) and "__pycache__" not in f}
check(expected <= written, f"missing from the edition: {sorted(expected - written)[:10]}")
for f in ["lab/lab.hpp", "lab/student/skinning.vert", "lab/library/CMakeLists.txt", "docs/lab.md",
          "scripts/student-edition.sh"]:
    check(f in written, f"{f} is missing")

build = os.path.join(edition, "build")
p = subprocess.run(["cmake", "-S", edition, "-B", build, "-DCMAKE_BUILD_TYPE=Release"], capture_output=True,
                   text=True, timeout=900)
check(p.returncode == 0, f"the edition does not configure: {p.stdout[-2000:]} {p.stderr[-2000:]}")

# Its tests of the solution are skipped there, saying why (they stop before running anything).
p = subprocess.run(["ctest", "-R", "^lab\\.grade_(solution|copies)$", "-V"], cwd=build,
                   capture_output=True, text=True, timeout=600)
check(p.returncode == 0 and p.stdout.count("Skipped") >= 2 and "lab/solution is not in this tree" in p.stdout,
      f"the solution's tests in the edition: {p.stdout}")

# Its lab, built by its own lab project into its own build folder, graded: all not started.
env = {"SKINLAB_LAB_PROJECT": os.path.join(edition, "lab", "library"),
       "SKINLAB_LAB_BUILD_ROOT": os.path.join(build, "lab")}
code, q, report, seconds = grade_json(os.path.join(edition, "lab", "student"), expect=1, env=env)
print(f"the edition's stubs built and graded: {seconds:.1f} s")
check(report["passed"] == 0 and all(q[id]["status"] == "not_started" for id in QUESTIONS), f"{report}")
check(any(d.startswith("student-") for d in os.listdir(os.path.join(build, "lab"))), "built in the edition's build/lab")

if os.environ.get("SKINLAB_EDITION_FULL") == "1":
    jobs = str(os.cpu_count() or 2)
    p = subprocess.run(["cmake", "--build", build, "-j", jobs], capture_output=True, text=True)
    check(p.returncode == 0, f"the edition does not build: {p.stdout[-3000:]} {p.stderr[-3000:]}")
    p = subprocess.run([os.path.join(build, "bin", "skinlab-cli"), "grade", "--json"], capture_output=True, text=True)
    check(p.returncode == 1 and '"passed":0' in p.stdout, f"the edition's own grader: {p.stdout} {p.stderr}")
    # Its own student_edition test writes an edition of the edition: not a whole one again.
    quick = {k: v for k, v in os.environ.items() if k != "SKINLAB_EDITION_FULL"}
    p = subprocess.run(["ctest", "--output-on-failure", "-j", jobs, "--timeout", "2400"], cwd=build,
                       capture_output=True, text=True, env=quick)
    print(p.stdout[-4000:])
    check(p.returncode == 0, "the edition's make test fails")
