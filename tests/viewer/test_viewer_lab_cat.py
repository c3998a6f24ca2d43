"""skinlab --lab DIR MODEL (docs/lab.md): the sheet's Q24-25, a cat through the
student's own functions (local_to_global, pose_at, binded_skeleton, apply_skinning,
extract_bones, weight_colour) beside the reference's, on the project's cat and, where
the build found it, the course's.

- lab/solution at a key of the cat's clip: the printed per-vertex maximum is within
  rounding, no vertex is off, and the two halves are the same picture, in the shaded
  view and in the weights view (the student's weight_colour, Q25).
- The solution with Q18's product order swapped: the printed maximum equals the
  maximum over vertices of the distance between the two pipelines' positions,
  computed here independently from the cat's files (S_j = T_j B_j^-1 against the
  mistake's B_j^-1 T_j, each vertex blended by its normalized weights), on the
  vertices this computation finds apart; the error view shows it, and Q24's scene (the
  model's clip played) is the model's, the error there too.
- The cylinder is listed after the cat: --question Q19 goes to it, and the solution's
  cylinder is again the reference's (the scene follows the model shown, and the shader
  is tried again for three joints)."""
import math
import os
import shutil
import sys

from viewertest import (Viewer, Xvfb, check, count_differing, event_of, halves, lab_lines, off_zero, parse_lab_error,
                        read_png, run, tmpdir)
from xinput import Display

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lab"))
import labtest  # noqa: E402

labtest.require_solution()
W, H = 800, 400
out_dir = tmpdir()
SOURCE = os.path.abspath(os.environ.get("SKINLAB_SOURCE_DIR", "."))


# ---- The cat's files, read here (the course's formats: docs/formats.md) ----

def numbers(line):
    return [float(x) for x in line.split()]


def normalized(q):
    n = math.sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q)


def read_skeleton(path):
    """[(parent, B_j)]: each joint's global bind frame, as docs/formats.md reads a .skeleton
    line `parent x y z qx qy qz qw`: translation first, B x = q (x + t), the frame (q t, q)."""
    joints = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                v = numbers(line)
                q = normalized(v[4:8])
                joints.append((int(v[0]), (q_rotate(q, tuple(v[1:4])), q)))
    return joints


def read_key(path, key):
    """Frame `key` of a .animations file: one (t, q) per joint."""
    frames, current = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("# frame"):
                current = []
                frames.append(current)
            elif line.strip() and not line.startswith("#") and current is not None:
                v = numbers(line)
                current.append((tuple(v[0:3]), normalized(v[3:7])))
    return frames[key]


def read_obj(path):
    """The positions and each vertex's (joint, weight) pairs, weights normalized."""
    positions, weights = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                positions.append(tuple(numbers(line[2:])[:3]))
            elif line.startswith("sk "):
                v = numbers(line[3:])
                pairs = [(int(v[i]), v[i + 1]) for i in range(0, len(v), 2) if v[i + 1] != 0.0]
                total = sum(w for _, w in pairs)
                weights.append([(j, w / total) for j, w in pairs])
    return positions, weights


# ---- Rigid frames (q, t): x -> q x q* + t ----

def q_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def q_rotate(q, p):
    x, y, z, w = q
    r = q_mul(q_mul(q, (p[0], p[1], p[2], 0.0)), (-x, -y, -z, w))
    return r[:3]


def compose(a, b):
    """a b: b first, then a."""
    (ta, qa), (tb, qb) = a, b
    rb = q_rotate(qa, tb)
    return (tuple(ta[i] + rb[i] for i in range(3)), q_mul(qa, qb))


def inverse(f):
    t, q = f
    qi = (-q[0], -q[1], -q[2], q[3])
    r = q_rotate(qi, t)
    return ((-r[0], -r[1], -r[2]), qi)


def apply(f, p):
    t, q = f
    r = q_rotate(q, p)
    return tuple(r[i] + t[i] for i in range(3))


def to_global(parents, local):
    g = []
    for j, f in enumerate(local):
        g.append(f if parents[j] < 0 else compose(g[parents[j]], f))
    return g


def expected_q18(folder, skeleton, clip, frame):
    """The two pipelines at key `frame`: (the largest distance, how many vertices are apart by
    more than the viewer's rounding, the vertex count)."""
    joints = read_skeleton(os.path.join(folder, skeleton))
    parents = [p for p, _ in joints]
    bind = [f for _, f in joints]
    posed = to_global(parents, read_key(os.path.join(folder, clip), frame))
    right = [compose(t, inverse(b)) for t, b in zip(posed, bind)]
    wrong = [compose(inverse(b), t) for t, b in zip(posed, bind)]
    positions, weights = read_obj(os.path.join(folder, "cat.obj"))
    # LabSession::rounding(): 40 float epsilons times the rest mesh's largest |p|.
    rounding = 40 * 2.0 ** -23 * max(1.0, max(math.sqrt(sum(c * c for c in p)) for p in positions))
    largest, apart = 0.0, 0
    for p, w in zip(positions, weights):
        a = [sum(wi * apply(right[j], p)[i] for j, wi in w) for i in range(3)]
        b = [sum(wi * apply(wrong[j], p)[i] for j, wi in w) for i in range(3)]
        d = math.dist(a, b)
        largest = max(largest, d)
        apart += d > rounding
    return largest, apart, len(positions)


def lab_run(name, lab, model, *args):
    path = os.path.join(out_dir, name + ".png")
    out, _ = run(["--lab", lab, model, "--size", f"{W}x{H}", "--frames", "2", "--screenshot", path, *args], env)
    lines = lab_lines(out)
    check("lab built" in lines, f"{name}: no 'lab built' line in {out}")
    check("lab fault" not in lines, f"{name}: faults {lines.get('lab fault')}")
    return read_png(path), lines


CAT_VERTICES = sum(1 for line in open(os.path.join(SOURCE, "assets", "cat", "cat.obj")) if line.startswith("v "))
# (MODEL, its folder, skeleton, first clip, a key of it: frame F is key F, alpha 0)
cats = [("cat", os.path.join(SOURCE, "assets", "cat"), "cat.skeleton", "walk.animations", 20)]
tp_cat = os.environ.get("SKINLAB_TP_CAT", "")
if tp_cat and os.path.isfile(os.path.join(tp_cat, "cat.obj")):
    cats.append((tp_cat, tp_cat, "cat_bind_pose.skeleton", "cat.animations", 40))
else:
    print(f"(the course's cat is not there{' at ' + tp_cat if tp_cat else ''}: the project's cat only)")

mistaken = labtest.copy_lab(labtest.SOLUTION, "q18-wrong-order-cat")
labtest.reverse_product(mistaken)

with Xvfb() as x:
    env = {**x.env(), "SKINLAB_LAB_FRAME_SECONDS": "5"}
    for model, folder, skeleton, clip, FRAME in cats:
        name = os.path.basename(model)
        vertices = sum(1 for line in open(os.path.join(folder, "cat.obj")) if line.startswith("v "))
        key_view = ("--frame", str(FRAME), "--split")

        image, lines = lab_run(f"{name}-solution", labtest.SOLUTION, model, *key_view, "--show", "mesh,skeleton")
        e = parse_lab_error(lines["lab error"][-1])
        print(f"{name}, the solution:", e)
        check(e.key == FRAME and e.alpha == 0.0, f"{name}: the solution at key {e.key} alpha {e.alpha}")
        check(e.vertices == vertices, f"{name}: {e.vertices} vertices, the file has {vertices}")
        check(e.max < 1e-3 and e.above == 0, f"{name}: the solution differs from the reference: {e}")
        left, right = halves(image)
        # The solution's joints are a rounding (1e-5) from the reference's: an antialiased
        # pixel of a bone may flip, no more.
        differing = count_differing(left, right)
        check(differing <= 4, f"{name}: the solution's half and the reference's differ on {differing} pixels")
        check(count_differing(left, (left[0], left[1], [[left[2][0][0]] * left[0]] * left[1])) > 0.02 * W * H / 2,
              f"{name}: the solution's half shows no cat")

        colours, _ = lab_run(f"{name}-solution-colours", labtest.SOLUTION, model, *key_view, "--show", "mesh,weights")
        left, right = halves(colours)
        check(count_differing(left, right) == 0, f"{name}: the weights view's halves differ (Q25)")

        image, lines = lab_run(f"{name}-q18", mistaken, model, *key_view, "--show", "mesh")
        e = parse_lab_error(lines["lab error"][-1])
        largest, apart, count = expected_q18(folder, skeleton, clip, FRAME)
        print(f"{name}, Q18's mistake:", e, "computed max", largest, "on", apart, "of", count)
        check(e.key == FRAME and e.alpha == 0.0, f"{name}: Q18's copy at key {e.key} alpha {e.alpha}")
        check(e.vertices == count, f"{name}: {e.vertices} vertices, expected {count}")
        check(abs(e.max - largest) <= 1e-4 * largest, f"{name}: printed maximum {e.max}, computed {largest}")
        check(e.above == apart, f"{name}: the error is non-zero on {e.above} vertices, {apart} are apart")
        graded = lines.get("lab graded", [""])[-1]
        check(graded.endswith("lab graded 15 of 16: Q18 wrong_order"), f"{name}: the grade: {graded!r}")

        # The error view at that key (a fixed pose: the colours' spread over the scale
        # depends on it), and Q24's scene: the model's clip played in the error view.
        error_view, _ = lab_run(f"{name}-q18-error", mistaken, model, *key_view, "--show", "mesh,error")
        check(off_zero(error_view) > 0.01 * W * H / 2, f"{name}: the error view shows no error")
        _, lines = lab_run(f"{name}-q18-q24", mistaken, model, "--question", "Q24", "--show", "mesh")
        e = parse_lab_error(lines["lab error"][-1])
        check(e.vertices == count and e.above > 0, f"{name}: Q24's scene is not the model's, or shows no error: {e}")

    # The cylinder after the cat: Q19 goes to it.
    _, lines = lab_run("cat-then-cylinder", labtest.SOLUTION, "cat", "--question", "Q19", "--show", "mesh")
    e = parse_lab_error(lines["lab error"][-1])
    print("the cylinder after the cat:", e)
    check(e.key == 2 and e.alpha == 0.0 and e.vertices == 40 * 40, f"Q19 did not show the cylinder at key 2: {e}")
    check(e.max < 1e-4 and e.above == 0, f"the solution's cylinder differs from the reference: {e}")

    # A model the lab cannot run on (the project's cat without its clips): stderr says why
    # (the panel shows the same line), no pose is answered, and the run ends as asked.
    still = os.path.join(out_dir, "cat-without-clips")
    os.makedirs(still, exist_ok=True)
    for f in ("cat.obj", "cat.skeleton", "cat.png"):
        shutil.copy(os.path.join(SOURCE, "assets", "cat", f), still)
    path = os.path.join(out_dir, "cat-without-clips.png")
    out, err = run(["--lab", labtest.SOLUTION, still, "--size", f"{W}x{H}", "--frames", "2", "--screenshot", path],
                   env)
    check(f"skinlab: the lab cannot run on {still}: it has no animation" in err, f"no refusal on stderr: {err}")
    check("lab error" not in lab_lines(out), f"a pose answered for a model the lab refused: {out}")

    # The lesson in lab mode, live: its cat-rest step shows the cat's bind pose through the
    # student's functions (key -1); PageUp goes back to a cylinder step, whose scene
    # follows, and the shader, tried first for the cat's 37 joints, is tried again for 3.
    work = os.path.join(out_dir, "live")
    os.makedirs(work, exist_ok=True)
    with Viewer(["--lab", labtest.SOLUTION, "--lesson", "cat-rest", "--size", f"{W}x{H}", "--show", "mesh"], env,
                work) as viewer:
        display = Display(x.display, viewer.settle)
        try:
            def lab_pose_and_shader(vertices, what):
                """The next pose answered on a mesh of `vertices`, and whether a 'lab shader
                ready' line came before it or comes right with it (the same frame's poll)."""
                shader = False
                while True:
                    line = viewer.next_event(("lab error", "lab shader ready"), what)
                    if event_of(line) == "lab shader ready":
                        shader = True
                        continue
                    e = parse_lab_error(line)
                    if e.vertices == vertices:
                        if not shader:  # the trial is answered before the pose: its line, if any, is next
                            shader = viewer.next_event(("lab error", "lab shader ready"), what).find("shader") >= 0
                        return e, shader

            e, shader = lab_pose_and_shader(CAT_VERTICES, "the cat's pose in the lesson's cat-rest step")
            print("the lesson's cat-rest:", e)
            check(e.key == -1 and e.max < 1e-3 and e.above == 0, f"cat-rest: the bind pose through the lab: {e}")
            check(shader, "no shader tried for the cat")
            display.move(W // 2, H // 2)  # the pointer inside: keys go to the window
            display.key("Prior")
            shown = viewer.next_lesson_step("the lesson step printed after PageUp")
            check(shown.name == "interpolation", f"PageUp from cat-rest: {shown}")
            e, shader = lab_pose_and_shader(40 * 40, "the cylinder's pose after PageUp")
            print("the lesson's interpolation after it:", e)
            check(e.max < 1e-4 and e.above == 0, f"the cylinder after the cat: {e}")
            check(shader, "the shader was not tried again for the cylinder's three joints")
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: exit status")
        finally:
            display.close()
print("ok")
