"""skinlab --lab rebuilds while it runs (docs/lab.md): a file of the lab saved with a
mistake (Q18's product order) is rebuilt in the background and its code is in use
(the printed error becomes the mistake's), with the camera and the time unchanged (no
new view line, the same key); a file saved with a compile error keeps the last good
code running (a step forward shows the mistake's error at the next key) and prints
its first error with the file and line; skinning.vert saved with a syntax error is
refused with its line while the last good program stays."""
import math
import os
import sys

from viewertest import Viewer, Xvfb, check, event_of, parse_lab_error, tmpdir
from xinput import Display

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lab"))
import labtest  # noqa: E402

labtest.require_solution()
LENGTH = 50.0
work = tmpdir()
lab = labtest.copy_lab(labtest.SOLUTION, "rebuild")
skeleton = os.path.join(lab, "skeleton.cpp")


def lines_until(viewer, event, what):
    """Every script line up to the next `event` line, view lines included."""
    return viewer.lines_until(event, what, skip=())


with Xvfb() as x, Viewer(["--lab", lab, "--question", "Q19", "--size", "800x400", "--show", "mesh"],
                         env={**x.env(), "SKINLAB_LAB_FRAME_SECONDS": "5"}, cwd=work) as viewer:
    display = Display(x.display, viewer.settle)
    try:
        display.find_window("Skinlab")
        display.move(700, 300)  # the pointer over the view: keys go to the window
        viewer.next_event("lab built", "the first build")
        e = parse_lab_error(viewer.next_event("lab error", "the solution's first pose"))
        check(e.max < 1e-4, f"the solution differs from the reference: {e}")
        viewer.next_event("lab graded", "the first grade")
        viewer.settle("the first answers")
        viewer.lines_so_far()

        # A mistake saved: rebuilt, in use, nothing else changed.
        labtest.reverse_product(lab)
        lines = lines_until(viewer, "lab built", "the rebuild after saving skeleton.cpp")
        lines += lines_until(viewer, "lab error", "the new code's pose")
        print("after the edit:", lines)
        e = parse_lab_error(lines[-1])
        check(e.key == 2 and e.alpha == 0.0, f"the time moved with the rebuild: key {e.key} alpha {e.alpha}")
        # Joint 1 turned 60 degrees about the joint, or about the origin: L sin(30 degrees) apart.
        check(abs(e.max - LENGTH * math.sin(math.radians(30))) < 1e-3, f"the new code is not in use: {e}")
        check(not [line for line in lines if event_of(line) == "view"], f"the camera moved with the rebuild: {lines}")

        # A compile error saved: the error's file and line, the mistaken code still runs.
        broken_line = labtest.line_of(skeleton, "skeleton_geometry inversed(")
        labtest.replace_in(skeleton, "skeleton_geometry inversed(", "skeleton_geometry inversed( this is not C++")
        failed = viewer.next_event("lab build failed", "the build of the broken file")
        print(failed)
        check(f"skeleton.cpp:{broken_line}:" in failed, f"the first error does not name skeleton.cpp:{broken_line}")
        display.key("Right")  # a key on: the code of the last good build answers it
        e = parse_lab_error(viewer.next_event("lab error", "the pose one key on"))
        check(e.key == 3, f"one key on from key 2 is key {e.key}")
        # At 90 degrees: L sin(45 degrees) apart.
        check(abs(e.max - LENGTH * math.sin(math.radians(45))) < 1e-3, f"the last good code is not in use: {e}")
        viewer.settle("frames after the failed build", frames=3)

        # The file mended, then skinning.vert saved with a syntax error: the shader's line,
        # the build itself fine (the last good program draws on).
        labtest.replace_in(skeleton, "skeleton_geometry inversed( this is not C++", "skeleton_geometry inversed(")
        lines = lines_until(viewer, "lab shader ready", "the mended build's shader")
        check(any(event_of(line) == "lab built" for line in lines), f"no rebuild after mending: {lines}")
        shader = os.path.join(lab, "skinning.vert")
        broken_line = labtest.line_of(shader, "vec4 position = blended * vec4(a_position, 1.0);")
        labtest.replace_in(shader, "vec4 position = blended * vec4(a_position, 1.0);",
                           "vec4 position = blended * vec4(a_position, 1.0) oops;")
        lines = lines_until(viewer, "lab shader failed", "the broken shader's error")
        print(lines[-1])
        check(any(event_of(line) == "lab built" for line in lines), f"no rebuild after saving the shader: {lines}")
        check(f"skinning.vert:{broken_line}:" in lines[-1], f"the shader's error does not name line {broken_line}")
        viewer.settle("frames after the broken shader", frames=3)
    finally:
        display.close()
print("ok")
