"""`skinlab-cli grade` on the teaching solution: every question passes, exit 0, in
the table and in the JSON (its shape exactly: questions with id, status, case,
expected, got, mistake, hint; passed; total); --question chooses questions; usage
errors are one line and exit 2."""
import os

from labtest import QUESTIONS, SOLUTION, check, grade, grade_json, require_solution

require_solution()

code, q, report, seconds = grade_json(SOLUTION, expect=0)
print(f"built (or found built) and graded: {seconds:.1f} s")
check(list(report.keys()) == ["questions", "passed", "total"], f"top-level keys: {list(report.keys())}")
check(report["passed"] == report["total"] == len(QUESTIONS), f"counts: {report['passed']} of {report['total']}")
check([x["id"] for x in report["questions"]] == QUESTIONS, f"ids: {[x['id'] for x in report['questions']]}")
for x in report["questions"]:
    check(list(x.keys()) == ["id", "status", "case", "expected", "got", "mistake", "hint"], f"keys of {x}")
    check(x["status"] == "pass" and x["case"] is None and x["mistake"] is None, f"{x['id']}: {x}")

_, out, err, _ = grade("--lab", SOLUTION, expect=0)
rows = [line for line in out.splitlines() if line[:1] == "Q"]
check([r.split()[0] for r in rows] == QUESTIONS and all(r.split()[1] == "\u2714" for r in rows), out)
check(out.rstrip().endswith(f"passed {len(QUESTIONS)} of {len(QUESTIONS)}"), out)
check(err == "", f"nothing on stderr: {err!r}")

# --question: repeated, comma-separated, with or without the Q; the sheet's order.
_, q, report, _ = grade_json(SOLUTION, "--question", "q17,10", "--question", "Q28", expect=0)
check(list(q) == ["Q10", "Q17", "Q28"] and report["total"] == 3, f"chosen: {list(q)}")

for args, words in [(["--question", "Q9"], "no question Q9 is graded"),
                    (["--question", "Q4", "--lab", SOLUTION], "no question Q4 is graded"),
                    (["--lab", os.path.join(SOLUTION, "missing")], "no such lab folder"),
                    (["--lab", os.path.dirname(SOLUTION)], "no .cpp file"),
                    (["--lab"], "--lab needs a value"),
                    (["--labs", "x"], "unknown option --labs")]:
    code, out, err, _ = grade(*args, expect=2)
    lines = err.strip().splitlines()
    check(len(lines) == 1 and words in lines[0] and out == "", f"grade {args}: {err!r}")
