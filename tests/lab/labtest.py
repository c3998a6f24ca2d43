"""Helpers for the lab's end-to-end tests: run `skinlab-cli grade` on a lab folder,
copy a lab folder and edit one function of it, read the JSON report."""
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tests/: scratch.py
from scratch import scratch_dir  # noqa: E402

BIN = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/bin")
CLI = os.path.join(BIN, "skinlab-cli")
SOURCE_DIR = os.path.abspath(os.environ.get("SKINLAB_SOURCE_DIR", "."))
SOLUTION = os.path.join(SOURCE_DIR, "lab", "solution")
STUDENT = os.path.join(SOURCE_DIR, "lab", "student")
QUESTIONS = ["Q3", "Q8", "Q10", "Q11", "Q13", "Q15", "Q16", "Q17", "Q18", "Q19", "Q20", "Q21", "Q22", "Q23",
             "Q25", "Q28"]


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def require_solution():
    """For a test of the teaching solution: in the student edition (no lab/solution)
    the test says so and exits 77, which ctest reports as skipped there (and only
    there: tests/CMakeLists.txt sets SKIP_RETURN_CODE only without lab/solution)."""
    if not os.path.isfile(os.path.join(SOLUTION, "skeleton.cpp")):
        print("skipped: lab/solution is not in this tree (the student edition, scripts/student-edition.sh): "
              "this test grades the teaching solution")
        sys.exit(77)


def grade(*args, expect=None, env=None):
    """Runs skinlab-cli grade ARGS; returns (exit status, stdout, stderr, seconds)."""
    started = time.monotonic()
    p = subprocess.run([CLI, "grade", *map(str, args)], capture_output=True, text=True, timeout=900,
                       env=None if env is None else {**os.environ, **env})
    seconds = time.monotonic() - started
    if expect is not None and p.returncode != expect:
        raise AssertionError(f"skinlab-cli grade {' '.join(map(str, args))}: exit {p.returncode}, expected {expect}\n"
                             f"stdout: {p.stdout}\nstderr: {p.stderr}")
    return p.returncode, p.stdout, p.stderr, seconds


def grade_json(lab, *args, expect=None, env=None):
    """The JSON report of grading `lab`, as {id: question}, with the whole report."""
    code, out, err, seconds = grade("--lab", lab, "--json", *args, expect=expect, env=env)
    report = json.loads(out)
    return code, {q["id"]: q for q in report["questions"]}, report, seconds


def copy_lab(source, name):
    """A copy of the lab folder `source` in this script's scratch folder, as NAME, its files
    dated now: a scratch folder of an earlier run has the same path, hence the same build
    folder, whose objects are newer than the sources' own dates (make would keep them)."""
    target = os.path.join(scratch_dir(BIN), name)
    shutil.copytree(source, target)
    for entry in os.listdir(target):
        os.utime(os.path.join(target, entry))
    return target


def replace_in(path, old, new):
    """Replaces the one occurrence of `old` in the file (an edit of one function)."""
    with open(path) as f:
        text = f.read()
    check(text.count(old) == 1, f"{path}: expected one {old!r}")
    with open(path, "w") as f:
        f.write(text.replace(old, new))


def reverse_product(lab):
    """Q18's mistake in the lab folder `lab` (a copy of the solution): multiply's product
    in the wrong order, b_j a_j instead of a_j b_j (the grader names it wrong_order)."""
    replace_in(os.path.join(lab, "skeleton.cpp"),
               "product[j].rotation = a[j].rotation * b[j].rotation;\n"
               "    product[j].translation = a[j].translation + a[j].rotation * b[j].translation;",
               "product[j].rotation = b[j].rotation * a[j].rotation;\n"
               "    product[j].translation = b[j].translation + b[j].rotation * a[j].translation;")


def line_of(path, text):
    """The 1-based line of the file where `text` first appears."""
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if text in line:
                return number
    raise AssertionError(f"{path}: no {text!r}")
