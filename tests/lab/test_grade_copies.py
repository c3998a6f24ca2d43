"""The grader end to end on real copies of the lab, built as a student's are: one
copy of the solution with two mistakes (the product order of Q18, alpha reversed in
Q21's lerp), a crash in apply_skinning, an endless loop in inversed and an exception
in current_key; each fails its own question only, named, and the others pass
(Q22 and Q19 call the copy's broken lerp and inversed, which the reference answers).
Then the same copy with a syntax error: exit 2 and the compiler's first error at its
file and line, nothing graded; then fixed again, rebuilt incrementally."""
import os

from labtest import (QUESTIONS, SOLUTION, check, copy_lab, grade, grade_json, line_of, replace_in, require_solution,
                     reverse_product)

require_solution()
lab = copy_lab(SOLUTION, "mixed")
skeleton = os.path.join(lab, "skeleton.cpp")
interpolation = os.path.join(lab, "interpolation.cpp")
skinning = os.path.join(lab, "skinning.cpp")

reverse_product(lab)
replace_in(interpolation, "return (1.0f - alpha) * p1 + alpha * p2;", "return alpha * p1 + (1.0f - alpha) * p2;")
replace_in(skinning, "const glm::vec3& p0 = rest.positions[v];",
           "const glm::vec3& p0 = *static_cast<const glm::vec3*>(nullptr);  // crash")
replace_in(skeleton, "for (std::size_t j = 0; j < skeleton.size(); ++j) {\n    // x = q y + t",
           "for (std::size_t j = 0; j < skeleton.size(); j += 0) {  // never ends\n    // x = q y + t")
replace_in(interpolation, "return (elapsed_ms / key_duration_ms) % key_count;",
           "return std::vector<int>(1).at(static_cast<std::size_t>(elapsed_ms));")
replace_in(interpolation, "#include <cmath>", "#include <cmath>\n#include <vector>")

# A 2 s CPU limit instead of 10 s keeps the endless loop short.
code, q, report, cold = grade_json(lab, expect=1, env={"SKINLAB_LAB_CPU_SECONDS": "2"})
print(f"cold build and grade: {cold:.1f} s")
check(report["total"] == len(QUESTIONS) and report["passed"] == len(QUESTIONS) - 5, f"passed: {report}")
check(q["Q18"]["status"] == "fail" and q["Q18"]["mistake"] == "wrong_order", f"Q18: {q['Q18']}")
check(q["Q21"]["status"] == "fail" and q["Q21"]["mistake"] == "lerp_alpha_reversed", f"Q21: {q['Q21']}")
check(q["Q19"]["status"] == "crashed" and q["Q19"]["got"] == "crashed (signal 11) in apply_skinning",
      f"Q19: {q['Q19']}")
check(q["Q19"]["case"]["name"].startswith("apply_skinning"), f"Q19's case: {q['Q19']}")
check(q["Q17"]["status"] == "timeout" and q["Q17"]["got"] == "timed out after 2 s in inversed", f"Q17: {q['Q17']}")
check(q["Q15"]["status"] == "crashed" and q["Q15"]["got"].startswith("threw std::out_of_range (") and
      q["Q15"]["got"].endswith(" in current_key"), f"Q15: {q['Q15']}")
for id in set(QUESTIONS) - {"Q15", "Q17", "Q18", "Q19", "Q21"}:
    check(q[id]["status"] == "pass", f"{id} should pass: {q[id]}")

# The table says the same, the diagnosis named.
_, out, _, _ = grade("--lab", lab, "--question", "Q18", "--question", "19", expect=1)
check("Q18  \u2718" in out and "diagnosis  wrong_order" in out and "crashed (signal 11) in apply_skinning" in out
      and "passed 0 of 2" in out, out)

# A syntax error: the compiler's first error, nothing graded, exit 2.
replace_in(skeleton, "inverse[j].rotation = q_inverse;", "inverse[j].rotation = q_inverse")
code, out, err, _ = grade("--lab", lab, expect=2)
broken = line_of(skeleton, "inverse[j].rotation = q_inverse")
lines = err.strip().splitlines()
check(out == "", f"nothing graded: {out!r}")
check(len(lines) == 1 and lines[0].startswith("skinlab-cli: ") and f"skeleton.cpp:{broken}:" in lines[0] and
      "error:" in lines[0] and "nothing graded" in lines[0], f"one line, the first error at skeleton.cpp:{broken}: {err!r}")

# Fixed again: only skeleton.cpp is compiled again.
replace_in(skeleton, "inverse[j].rotation = q_inverse\n", "inverse[j].rotation = q_inverse;\n")
_, _, _, again = grade_json(lab, "--question", "Q10", expect=0)
print(f"rebuilt after editing one file and graded Q10: {again:.1f} s")
