"""skinlab --lab contains faults in the student's code (docs/lab.md): a function that
throws (multiply), one that crashes (apply_skinning) and one that never returns
(interpolated) are each reported with the function's name and how it failed; the
reference stands in for each, so the student's pipeline then equals the reference's;
and the viewer keeps drawing frames throughout."""
import os
import re
import sys

from viewertest import Viewer, Xvfb, check, parse_lab_error, tmpdir

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lab"))
import labtest  # noqa: E402

labtest.require_solution()
work = tmpdir()
lab = labtest.copy_lab(labtest.SOLUTION, "faults")
labtest.replace_in(os.path.join(lab, "skeleton.cpp"),
                   "skeleton_geometry multiply(const skeleton_geometry& a, const skeleton_geometry& b) {\n",
                   "skeleton_geometry multiply(const skeleton_geometry& a, const skeleton_geometry& b) {\n"
                   "  if (!a.empty()) throw std::runtime_error(\"a student's bug\");\n")
labtest.replace_in(os.path.join(lab, "skinning.cpp"),
                   "std::vector<glm::vec3> apply_skinning(const mesh_skinned& rest, const skeleton_geometry& binded) {\n",
                   "std::vector<glm::vec3> apply_skinning(const mesh_skinned& rest, const skeleton_geometry& binded) {\n"
                   "  volatile int* nowhere = nullptr;\n"
                   "  *nowhere = 1;\n")
labtest.replace_in(os.path.join(lab, "interpolation.cpp"),
                   "skeleton_geometry interpolated(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {\n",
                   "skeleton_geometry interpolated(const skeleton_geometry& a, const skeleton_geometry& b, float alpha) {\n"
                   "  for (volatile int spin = 0;; spin = spin + 1) {\n"
                   "  }\n")
EXPECTED = {
    "multiply": "threw std::runtime_error (a student's bug) in multiply",
    "apply_skinning": "crashed (signal 11) in apply_skinning",
}
# An endless loop passes the CPU limit (1 s here), or on a machine too loaded to give it
# that much, the wall-clock limit: "timed out after 1 s in ...", "timed out after 10 s (waiting) in ...".
TIMED_OUT = re.compile(r"timed out after \d+ s( \(waiting\))? in interpolated$")

with Xvfb() as x, Viewer(["--lab", lab, "--question", "Q19", "--size", "800x400", "--show", "mesh"],
                         env={**x.env(), "SKINLAB_LAB_FRAME_SECONDS": "1"}, cwd=work) as viewer:
    viewer.next_event("lab built", "the first build")
    faults = {}
    while len(faults) < len(EXPECTED) + 1:  # and interpolated
        line = viewer.next_event("lab fault", f"the faults (so far {sorted(faults)})")
        function, what = line[len("skinlab: lab fault "):].split(": ", 1)
        faults[function] = what
        viewer.settle(f"frames after the fault in {function}", frames=2)  # drawing on meanwhile
    print(faults)
    check(TIMED_OUT.match(faults.pop("interpolated", "")), f"the endless loop's fault: {faults}")
    check(faults == EXPECTED, f"faults {faults}, expected {EXPECTED} and interpolated's timeout")
    e = parse_lab_error(viewer.next_event("lab error", "the pose with the reference standing in"))
    check(e.max < 1e-4 and e.key == 2, f"with the reference standing in for the faulty functions: {e}")
    viewer.settle("frames after the faults", frames=5)
    check(viewer.proc.poll() is None, "the viewer exited")
print("ok")
