"""Every step of the lesson renders: `skinlab --lesson N --frames 3 --screenshot`
for every step N (their count is the one step 1 prints: "step 1 of COUNT") exits 0, says which step it
showed (its number and name), and draws a picture with the model in it (not just background) that
differs from the step before where the step changes what is drawn. --lesson NAME shows the step of
that name, as its number does; --lesson outside 1..COUNT or naming no step is refused (exit 2). With
the course's cat on the command line (when present) the cat's steps use it, the automatic weights'
step its own weights beside bone heat's."""
import os

from viewertest import Xvfb, check, count_differing, lesson_steps, read_png, run, tmpdir

W, H = 1000, 700
# The free area: right of the docked panel (380 wide) and above the lesson window and
# the timeline (28 % of 700 = 196 and 64 rows: the bottom 260).
VIEW = (380, 0, W, H - 260)
work = tmpdir()
BACKGROUND = (43, 46, 54)  # the renderer's clear colour (0.17, 0.18, 0.21)


def view(image):
    x0, y0, x1, y1 = VIEW
    return (x1 - x0, y1 - y0, [row[x0:x1] for row in image[2][y0:y1]])


def not_background(image):
    return sum(max(abs(p[i] - BACKGROUND[i]) for i in range(3)) > 24 for row in image[2] for p in row)


with Xvfb() as x:
    previous = None
    out, _ = run(["--lesson", 1, "--frames", "1", "--size", f"{W}x{H}"], env=x.env())
    first = lesson_steps(out)
    check(len(first) == 1 and first[0].step == 1, f"--lesson 1: stdout {out!r}")
    STEPS = first[0].count
    check(STEPS >= 18, f"{STEPS} steps: the DQS | CoR step or the automatic weights' step is missing")
    names = {}
    for n in range(1, STEPS + 1):
        path = os.path.join(work, f"step{n:02d}.png")
        out, err = run(["--lesson", n, "--frames", "3", "--size", f"{W}x{H}", "--screenshot", path], env=x.env())
        check([(s.step, s.count) for s in lesson_steps(out)] == [(n, STEPS)], f"step {n}: stdout {out!r}")
        names[lesson_steps(out)[0].name] = n
        check(not err.strip(), f"step {n}: stderr {err!r}")
        whole = read_png(path)
        check(whole[0] == W and whole[1] == H, f"step {n}: {whole[0]}x{whole[1]}")
        image = view(whole)
        drawn = not_background(image)
        check(drawn > 0.2 * image[0] * image[1], f"step {n}: only {drawn} pixels differ from the background")
        if previous is not None:
            changed = count_differing(previous, image)
            check(changed > 0.005 * image[0] * image[1], f"step {n} looks like step {n - 1} ({changed} pixels differ)")
        previous = image
        print(f"step {n}: {drawn} pixels drawn")

    check(len(names) == STEPS, f"the steps' names are not all different: {names}")
    # By name: the same step, the same picture, as by its number.
    for name in ("rigid-weights", "heat-weights", "dqs-cor"):
        check(name in names, f"no step called {name}: {sorted(names)}")
        path = os.path.join(work, f"{name}.png")
        out, _ = run(["--lesson", name, "--frames", "3", "--size", f"{W}x{H}", "--screenshot", path], env=x.env())
        shown = lesson_steps(out)
        check([(s.step, s.name) for s in shown] == [(names[name], name)], f"--lesson {name}: stdout {out!r}")
        image = view(read_png(path))  # the panel's figures (fps, timings) change from run to run
        n = count_differing(image, view(read_png(os.path.join(work, f"step{names[name]:02d}.png"))))
        check(n <= 0.001 * image[0] * image[1], f"--lesson {name} drew {n} pixels unlike --lesson {names[name]}")
    # The automatic weights come right after the linear weights (Q20).
    check(names["heat-weights"] == names["linear-weights"] + 1, f"the weights' steps: {names}")

    for bad in ("0", str(STEPS + 1), "no-such-step"):
        _, err = run(["--lesson", bad, "--frames", "1"], env=x.env(), expect=2)
        check("--lesson" in err, f"--lesson {bad}: {err!r}")

    tp_cat = os.environ.get("SKINLAB_TP_CAT", "")  # where the build found it (ctest's environment)
    if tp_cat and os.path.isdir(tp_cat):
        for name in ("cat-weights", "heat-weights"):
            path = os.path.join(work, f"tp_cat_{name}.png")
            out, _ = run([tp_cat, "--lesson", name, "--frames", "3", "--size", f"{W}x{H}", "--screenshot", path],
                         env=x.env())
            check([(s.step, s.name) for s in lesson_steps(out)] == [(names[name], name)], out)
            own = view(read_png(os.path.join(work, f"step{names[name]:02d}.png")))
            n = count_differing(own, view(read_png(path)))
            check(n > 0.05 * own[0] * own[1], f"{name}: the course's cat drew like the project's cat ({n} pixels differ)")
            print(f"course's cat at {name}: {n} pixels differ from the project's cat")
    else:
        where = f" at {tp_cat}" if tp_cat else " (the build found none)"
        print(f"(the course's cat is not there{where}: its lesson run is not part of this test)")
print("ok", work)
