"""skinlab --lab (docs/lab.md): the student's pipeline beside the reference's.

- lab/solution, split yours | reference at the 60 degree pose of the sheet's figure 4
  (Q19): the printed per-vertex maximum is within rounding and no vertex is off; the
  two halves are the same picture; the error view has no pixel off the ramp's zero.
- The solution with Q18's product order swapped (multiply gives b_j a_j): the error is
  non-zero on exactly the vertices that move, the printed maximum equals the maximum
  over vertices of the distance between the two pipelines' positions computed here,
  independently, and the grade the panel shows names the mistake.
- A lesson step in lab mode shows the student's result beside the reference's.
- The student's skeleton from their own extract_bones (Q11): with bones from the origin
  to each joint, the student's half draws those bones and the reference's half draws
  them over its own: both halves differ from the solution's by bone-coloured pixels only,
  and with the solution the two halves are the same picture, skeleton and all.
- The weights view in lab mode colours the student's half by their weight_colour (Q25):
  the solution's halves are the same picture; one that answers pure green paints its
  whole half green and leaves the reference's half as the solution's.
- Steady frames in lab mode allocate nothing, the clip playing (a pose answer nearly
  every frame), the panel and the split view shown.
- The inspector in lab mode: the student's numbers beside the reference's, for a joint
  (G_1 and S_1 at 60 degrees, by hand) and for a vertex (both positions, by hand)."""
import math
import os
import sys

from viewertest import (Xvfb, check, count_differing, differ, event_of, halves, lab_lines, off_zero, parse_lab_error,
                        read_png, run, steady_allocations, tmpdir)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lab"))
import labtest  # noqa: E402

labtest.require_solution()
W, H = 800, 400
out_dir = tmpdir()
run_lines = []  # the last run's stdout lines

# The viewer's cylinder (its defaults): radius 4, length 50; the solution's
# build_cylinder makes 40 rings of 40 vertices, ring i at z = 50 i / 39.
RADIUS, LENGTH, AROUND, ALONG = 4.0, 50.0, 40, 40


def lab_run(name, lab, *args):
    """A --lab run of a few frames (counted from the lab's first answer and grade);
    its picture and its lab lines by event."""
    path = os.path.join(out_dir, name + ".png")
    out, _ = run(["--lab", lab, "--size", f"{W}x{H}", "--frames", "2", "--screenshot", path, *args], env)
    run_lines[:] = out.splitlines()
    lines = lab_lines(out)
    check("lab built" in lines, f"{name}: no 'lab built' line in {out}")
    return read_png(path), lines


def rotate_x(p, degrees):
    """p turned about +x (right-handed: +z towards -y), as the lab's animation turns joint 1."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return (p[0], c * p[1] - s * p[2], s * p[1] + c * p[2])


def parse_inspected(line):
    """'lab inspected joint J: yours T x y z Q x y z w S x y z x y z w reference ...' as
    (J, {side: (t, q, st, sq)}), or 'lab inspected vertex V: yours x y z reference x y z
    distance d' as (V, {side: p}, d)."""
    head, rest = line.split(": ", 2)[1:]
    index = int(head.split()[-1])
    words = rest.split()
    if head.startswith("lab inspected joint"):
        sides = {}
        for side in ("yours", "reference"):
            i = words.index(side)
            n = [float(w) for w in words[i + 1:i + 18] if w not in ("T", "Q", "S")]
            sides[side] = (n[0:3], n[3:7], n[7:10], n[10:14])
        return index, sides
    yours = [float(w) for w in words[1:4]]
    reference = [float(w) for w in words[5:8]]
    return index, {"yours": yours, "reference": reference}, float(words[9])


def close(a, b, tolerance=1e-4):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b)) and len(a) == len(b)


def expected_q18_error():
    """The two pipelines at key 2 (joint 1 turned 60 degrees about x at (0, 0, L/2)), rigid
    weights: the reference's S_1 = T_1 B_1^-1 turns a vertex about the joint, c + R (p - c);
    the mistaken B_1^-1 T_1 turns it about the origin, R p. Joint 0 does not move (T_0 = B_0
    = identity). Returns (the largest distance, how many vertices are apart, the count)."""
    c = (0.0, 0.0, LENGTH / 2)
    largest, moved, count = 0.0, 0, 0
    for i in range(ALONG):
        z = LENGTH * i / (ALONG - 1)
        for k in range(AROUND):
            a = 2 * math.pi * k / AROUND
            p = (RADIUS * math.cos(a), RADIUS * math.sin(a), z)
            count += 1
            if z < LENGTH / 2:
                continue  # weight 1 on joint 0: both pipelines leave it where it is
            right = tuple(ci + ri for ci, ri in zip(c, rotate_x(tuple(pi - ci for pi, ci in zip(p, c)), 60)))
            wrong = rotate_x(p, 60)
            d = math.dist(right, wrong)
            largest = max(largest, d)
            moved += d > 1e-3
    return largest, moved, count


with Xvfb() as x:
    env = {**x.env(), "SKINLAB_LAB_FRAME_SECONDS": "5"}

    # The solution: the same as the reference, number for number and pixel for pixel.
    image, lines = lab_run("solution", labtest.SOLUTION, "--frame", "2", "--weights", "rigid", "--split",
                           "--show", "mesh")
    e = parse_lab_error(lines["lab error"][-1])
    print("solution:", e)
    check(e.key == 2 and e.alpha == 0.0, f"the solution at key {e.key} alpha {e.alpha}, expected key 2 (60 degrees)")
    check(e.vertices == AROUND * ALONG, f"{e.vertices} vertices, expected {AROUND * ALONG}")
    check(e.max < 1e-4 and e.above == 0, f"the solution differs from the reference: {e}")
    left, right = halves(image)
    differing = count_differing(left, right)
    check(differing == 0, f"the solution's half and the reference's differ on {differing} pixels")
    check(count_differing(left, (left[0], left[1], [[left[2][0][0]] * left[0]] * left[1])) > 0.02 * W * H / 2,
          "the solution's half shows no model")
    check("lab fault" not in lines, f"the solution has faults: {lines.get('lab fault')}")
    graded = lines.get("lab graded", [""])[-1]
    check(graded.endswith("lab graded 16 of 16"), f"the solution's grade: {graded!r}")

    # A lesson step in lab mode: the student's result for it beside the reference's.
    image, lines = lab_run("solution-lesson", labtest.SOLUTION, "--lesson", "skinning", "--show", "mesh")
    check(any(line.startswith("skinlab: lesson step 6 of") for line in run_lines), "no lesson step line")
    left, right = halves(image)  # --show mesh: the panel and the lesson's window hidden
    check(count_differing(left, right) == 0, "the lesson's step: the solution's half and the reference's differ")
    check(count_differing(left, (left[0], left[1], [[left[2][0][0]] * left[0]] * left[1])) > 0.02 * W * H / 2,
          "the lesson's step shows no split view of the model")

    error_view, lines = lab_run("solution-error", labtest.SOLUTION, "--question", "Q19", "--show", "mesh")
    check(off_zero(error_view) == 0, f"the solution's error view has {off_zero(error_view)} pixels off zero")

    # One mistake: Q18's product in the wrong order.
    mistaken = labtest.copy_lab(labtest.SOLUTION, "q18-wrong-order")
    labtest.reverse_product(mistaken)
    image, lines = lab_run("q18-wrong-order", mistaken, "--question", "Q19", "--show", "mesh")
    e = parse_lab_error(lines["lab error"][-1])
    largest, moved, count = expected_q18_error()
    print("Q18 mistake:", e, "expected max", largest, "on", moved, "of", count)
    check(e.key == 2 and e.alpha == 0.0, f"Q19's scene at key {e.key} alpha {e.alpha}, expected key 2")
    check(e.vertices == count, f"{e.vertices} vertices, expected {count}")
    check(abs(e.max - largest) <= 1e-4 * largest, f"printed maximum {e.max}, computed {largest}")
    check(e.above == moved, f"the error is non-zero on {e.above} vertices, {moved} move")
    check(off_zero(image) > 0.01 * W * H / 2, "the error view shows no error")
    graded = lines.get("lab graded", [""])[-1]
    check(graded.endswith("lab graded 15 of 16: Q18 wrong_order"), f"the grade does not name the mistake: {graded!r}")

    # The inspector, the panel shown: joint 1 at key 2 (turned 60 degrees about x at
    # (0, 0, L/2)). G_1 = (R, c) in both; the reference's S_1 = G_1 B_1^-1 has
    # translation c - R c, the mistaken B_1^-1 G_1 has c + (-c) = 0 (B_1 = (1, c)).
    _, lines = lab_run("q18-inspect-joint", mistaken, "--question", "Q19", "--select", "joint:1")
    check("lab inspected joint" in lines, f"no 'lab inspected joint' line: {run_lines}")
    joint, sides = parse_inspected(lines["lab inspected joint"][-1])
    print("inspected joint:", joint, sides)
    c = (0.0, 0.0, LENGTH / 2)
    q60 = [math.sin(math.radians(30)), 0.0, 0.0, math.cos(math.radians(30))]
    rc = rotate_x(c, 60)
    for side, skinning_t in (("yours", (0.0, 0.0, 0.0)), ("reference", tuple(a - b for a, b in zip(c, rc)))):
        t, q, st, sq = sides[side]
        check(joint == 1, f"inspected joint {joint}")
        check(close(t, c) and close(q, q60), f"{side}: G_1 = {t} {q}, expected {c} {q60}")
        check(close(st, skinning_t) and close(sq, q60), f"{side}: S_1 = {st} {sq}, expected {skinning_t} {q60}")

    # A vertex of the top ring (ring 39, k = 0: p = (R, 0, L)), rigid weights on joint 1:
    # the reference's c + R (p - c), the mistake's R p.
    vertex = (ALONG - 1) * AROUND
    _, lines = lab_run("q18-inspect-vertex", mistaken, "--question", "Q19", "--select", f"vertex:{vertex}")
    check("lab inspected vertex" in lines, f"no 'lab inspected vertex' line: {run_lines}")
    index, positions, distance = parse_inspected(lines["lab inspected vertex"][-1])
    print("inspected vertex:", index, positions, distance)
    p = (RADIUS, 0.0, LENGTH)
    right = tuple(ci + ri for ci, ri in zip(c, rotate_x(tuple(pi - ci for pi, ci in zip(p, c)), 60)))
    wrong = rotate_x(p, 60)
    check(index == vertex, f"inspected vertex {index}")
    check(close(positions["reference"], right), f"the reference's vertex at {positions['reference']}, expected {right}")
    check(close(positions["yours"], wrong), f"the student's vertex at {positions['yours']}, expected {wrong}")
    check(abs(distance - math.dist(right, wrong)) <= 1e-4, f"distance {distance}, expected {math.dist(right, wrong)}")

    # The student's own bones (Q11): each bone from the origin instead of from the parent.
    # At key 2 the bone to joint 2 is then off the bent tube's axis.
    bones_view = ("--frame", "2", "--weights", "rigid", "--split", "--show", "mesh,skeleton")
    solution_bones, _ = lab_run("solution-bones", labtest.SOLUTION, *bones_view)
    left, right = halves(solution_bones)
    # The solution's joints are a rounding (a few 1e-6) from the reference's: a pixel or two
    # on a line's antialiased edge may flip, no more.
    differing = count_differing(left, right)
    check(differing <= 3, f"with the skeleton, the solution's half and the reference's differ on {differing} pixels")
    wrong_bones = labtest.copy_lab(labtest.SOLUTION, "q11-from-origin")
    labtest.replace_in(os.path.join(wrong_bones, "skeleton.cpp"),
                       "bones.push_back(global[static_cast<std::size_t>(p)].translation);",
                       "bones.push_back(glm::vec3(0.0f));")
    image, lines = lab_run("q11-from-origin", wrong_bones, *bones_view)
    e = parse_lab_error(lines["lab error"][-1])
    check(e.above == 0, f"a mistake in extract_bones moved the surface: {e}")

    def overlay_coloured(pixel):
        """The overlay's colours (palette.hpp): its bone yellow (1, 0.86, 0.32) down to its dark
        antialiased edge, its joints' white, the root's red (1, 0.45, 0.3); the clay and the
        background are greys, blue and red within 25 of each other."""
        r, g, b = pixel[:3]
        return (r - b > 25 and g - b > 20) or min(r, g, b) > 200 or (r > g + 30 and r > 80)

    for name, mine, theirs in (("student's", halves(image)[0], left), ("reference's", halves(image)[1], right)):
        w, h, rows = mine
        differing = [(x, y) for y in range(h) for x in range(w) if differ(rows[y][x], theirs[2][y][x], 8)]
        check(len(differing) > 20, f"the {name} half does not show the student's bones ({len(differing)} pixels)")
        # Bone pixels drawn where the solution's had none, or the solution's bone gone (the
        # student's half): either picture's pixel there is the overlay's.
        unexplained = [(x, y) for x, y in differing if not (overlay_coloured(rows[y][x]) or overlay_coloured(theirs[2][y][x]))]
        check(len(unexplained) <= 0.02 * len(differing),
              f"the {name} half differs from the solution's beyond the bones: {len(unexplained)} of {len(differing)}")

    # Steady frames allocate nothing: the answers' bytes, the poses read from them, the
    # normals and the requests reuse their storage (and the folder is watched by inotify).
    path = os.path.join(out_dir, "steady.png")
    out, _ = run(["--lab", labtest.SOLUTION, "--size", f"{W}x{H}", "--frames", "60", "--fps", "30", "--show",
                  "mesh,panel,split", "--screenshot", path], env)
    poses = sum(1 for line in out.splitlines() if event_of(line) == "lab error")
    check(poses >= 2, f"the clip did not play: {poses} pose answers")
    check(steady_allocations(out) == 0, f"allocations in lab mode's steady frames: {out}")

    # The weights view (Q25): the student's weight_colour colours their half.
    colours_view = ("--frame", "2", "--weights", "rigid", "--split", "--show", "mesh,weights")
    solution_colours, _ = lab_run("solution-colours", labtest.SOLUTION, *colours_view)
    left, right = halves(solution_colours)
    check(count_differing(left, right) == 0, "the weights view: the solution's half and the reference's differ")
    green = labtest.copy_lab(labtest.SOLUTION, "q25-green")
    labtest.replace_in(os.path.join(green, "skinning.cpp"),
                       "  glm::vec3 colour(0.0f);\n  for (const joint_weight& influence : weights.influences)\n"
                       "    colour += influence.weight * joint_colours[static_cast<std::size_t>(influence.joint)];\n"
                       "  return colour;",
                       "  (void)weights;\n  (void)joint_colours;\n  return glm::vec3(0.0f, 1.0f, 0.0f);")
    image, lines = lab_run("q25-green", green, *colours_view)
    check("lab fault" not in lines, f"a green weight_colour faulted: {lines.get('lab fault')}")
    mine, theirs = halves(image)
    check(count_differing(theirs, right) == 0, "a student's weight_colour changed the reference's half")
    background = left[2][2][0]
    model = [p for row in mine[2] for p in row if differ(p, background, 8)]
    greens = [p for p in model if p[1] > p[0] + 20 and p[1] > p[2] + 20]
    print("green weight_colour:", len(greens), "green of", len(model), "model pixels")
    check(len(model) > 0.02 * W * H / 2, "the student's half shows no model")
    check(len(greens) >= 0.95 * len(model), f"only {len(greens)} of {len(model)} model pixels are the student's green")
print("ok")
