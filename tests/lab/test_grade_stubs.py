"""`skinlab-cli grade` on the stubs students start from (lab/student, the default
folder): every question "not started", exit 1, each with the file to write it in."""
from labtest import QUESTIONS, STUDENT, check, grade, grade_json

code, q, report, seconds = grade_json(STUDENT, expect=1)
print(f"built (or found built) and graded: {seconds:.1f} s")
check(report["passed"] == 0 and report["total"] == len(QUESTIONS), f"counts: {report}")
for id in QUESTIONS:
    check(q[id]["status"] == "not_started" and q[id]["case"] is None and q[id]["got"] is None, f"{id}: {q[id]}")
check("cylinder.cpp" in q["Q3"]["hint"] and "skeleton.cpp" in q["Q10"]["hint"] and
      "interpolation.cpp" in q["Q23"]["hint"] and "skinning.cpp" in q["Q19"]["hint"], "hints name the files")
check("LAB_NOT_STARTED" in q["Q28"]["hint"], q["Q28"]["hint"])

# The default folder is lab/student; the table says "not started" for each.
_, out, _, _ = grade(expect=1)
rows = [line for line in out.splitlines() if line[:1] == "Q"]
check(len(rows) == len(QUESTIONS) and all("not started" in r for r in rows), out)
check(out.rstrip().endswith(f"passed 0 of {len(QUESTIONS)}"), out)

# --help: the usage line, exit 0; a slip in an option's name gets the nearest.
code, out, err, _ = grade("--help", expect=0)
check(out.startswith("usage: skinlab-cli grade [--lab DIR] [--question Q...] [--json]") and err == "", out)
code, out, err, _ = grade("--questoin", "Q3", expect=2)
check("unknown option --questoin (did you mean --question?)" in err and out == "", err)
