"""Weights without painting in the viewer (issue 30), under Xvfb:
- --weights own|heat|geodesic changes the drawn weight colours of the project's cat, each computed set
  announced once ("skinlab: weights ready METHOD cat"); --weights rigid stays the cylinder's mode;
- --split-weights own,heat draws the two sets side by side, each half what a window half as wide draws
  with that set alone, the halves different; the one-joint heat map (--heat) shows either set; its
  steady frames allocate nothing;
- refusals: a set that is none, the same set twice, --split-methods with --split-weights (exit 2);
- an OBJ without sk lines opens with --skeleton under --weights heat, and is refused without it;
- past 20k vertices the weights are computed on a worker while the viewer draws: "computing weights
  heat PATH", frames, then "weights ready heat PATH"; the panel's "geodesic" starts the next;
- the course's cat (when present): own | heat differ."""
import math
import os

from viewertest import (Viewer, Weights, Xvfb, check, count_differing, event_of, parse_weights, read_png, run,
                        steady_allocations, tmpdir)
from xinput import Display

W, H = 480, 320
work = tmpdir()


def shot(env, name, size, *args, model="cat"):
    """A screenshot of `model` at rest in weight colours, and the weights lines printed."""
    path = os.path.join(work, name + ".png")
    out, err = run([model, "--bind", "--show", "mesh,weights", "--size", f"{size[0]}x{size[1]}", "--frames", "3",
                    "--screenshot", path, *args], env)
    check(not err.strip(), f"{name}: stderr {err!r}")
    return read_png(path), [parse_weights(l) for l in out.splitlines() if event_of(l) == "weights ready"]


def half(image, x0, width):
    w, h, rows = image
    return width, h, [row[x0:x0 + width] for row in rows]


def write_tube(folder, around, along, rigged=True):
    """A tube along z (radius 4, length 50) in the course's formats: `around` x `along` vertices, three
    joints on its axis at z = 0, 25 and 50, a bend clip of four keys (joint 1 by 0 to 90 degrees about x);
    its weights linear along z (joint 0 to joint 1), or no sk lines at all."""
    os.makedirs(folder, exist_ok=True)
    lines = []
    for i in range(along):
        z = 50.0 * i / (along - 1)
        lines += [f"v {4 * math.cos(2 * math.pi * k / around):.6f} {4 * math.sin(2 * math.pi * k / around):.6f} "
                  f"{z:.6f}" for k in range(around)]
    if rigged:
        for i in range(along):
            w1 = i / (along - 1)
            lines += [f"sk 0 {1 - w1:.6f} 1 {w1:.6f} 0 0 0 0 0 0 0 0"] * around
    for i in range(along - 1):
        for k in range(around):
            a, b = i * around + k + 1, i * around + (k + 1) % around + 1
            lines += [f"f {a} {b} {b + around}", f"f {a} {b + around} {a + around}"]
    with open(os.path.join(folder, "tube.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(folder, "tube.skeleton"), "w") as f:
        f.write("-1 0 0 0 0 0 0 1\n0 0 0 25 0 0 0 1\n1 0 0 50 0 0 0 1\n")
    with open(os.path.join(folder, "bend.animations"), "w") as f:
        for key in range(4):
            half_angle = math.radians(30 * key) / 2
            f.write(f"# frame {key}\n0 0 0 0 0 0 1\n0 0 25 {math.sin(half_angle):.6f} 0 0 {math.cos(half_angle):.6f}\n"
                    "0 0 25 0 0 0 1\n")
    return folder


with Xvfb() as x:
    env = x.env()
    # The chosen set is what is drawn; each computed set announced once.
    sets = {}
    for weights in ("own", "heat", "geodesic"):
        sets[weights], ready = shot(env, weights, (W // 2, H), "--weights", weights)
        expected = [] if weights == "own" else [Weights(weights, "cat")]
        check(ready == expected, f"--weights {weights}: printed {ready}, expected {expected}")
    for a, b in (("own", "heat"), ("own", "geodesic"), ("heat", "geodesic")):
        n = count_differing(sets[a], sets[b])
        print(f"{a} against {b}: {n} pixels differ")
        check(n > 0.01 * W // 2 * H, f"--weights {a} and {b} drew alike ({n} pixels differ)")

    # own | heat: each half what the half-wide window draws with that set alone.
    split, ready = shot(env, "split", (W, H), "--split-weights", "own,heat")
    check(ready == [Weights("heat", "cat")], f"the split printed {ready}")
    left, right = half(split, 0, W // 2), half(split, W // 2, W // 2)
    for name, part, alone in (("left", left, sets["own"]), ("right", right, sets["heat"])):
        n = count_differing(part, alone)
        check(n <= 0.002 * W * H, f"own | heat: the {name} half differs from its set alone in {n} pixels")
    n = count_differing(left, right)
    check(n > 0.01 * W // 2 * H, f"own | heat: the halves differ in only {n} pixels")
    # A set shown and a split of two others: the split's two are drawn.
    other, _ = shot(env, "split_other", (W, H), "--weights", "heat", "--split-weights", "own,geodesic")
    check(count_differing(half(other, W // 2, W // 2), sets["geodesic"]) <= 0.002 * W * H,
          "--weights heat --split-weights own,geodesic: the right half is not geodesic's")
    # The one-joint heat map of either set.
    heat_map, _ = shot(env, "heat_map", (W, H), "--split-weights", "own,heat", "--heat", "spine_root")
    n = count_differing(half(heat_map, 0, W // 2), half(heat_map, W // 2, W // 2))
    check(n > 0.003 * W // 2 * H, f"the heat map of spine_root: own and heat differ in only {n} pixels")
    print(f"heat map of spine_root, own | heat: {n} pixels differ")
    # With the panel, by cor on the CPU (each set's copy its own centres): nothing allocated per frame.
    out, _ = run(["cat", "--split-weights", "heat,geodesic", "--skinning", "cpu", "--method", "cor", "--frames", "40",
                  "--size", "900x600", "--show", "mesh,skeleton,ground,panel,split,compare"], env)
    check(steady_allocations(out) == 0, f"the weights split: {steady_allocations(out)} allocations in the steady frames")
    # The cylinder's modes stay its own: --weights rigid on the cylinder, no weights computed.
    _, ready = shot(env, "rigid", (W // 2, H), "--weights", "rigid", model="cylinder")
    check(ready == [], f"--weights rigid computed {ready}")

    for bad, named in ((["--weights", "paint"], "--weights"), (["--split-weights", "own,own"], "--split-weights"),
                       (["--split-weights", "own,smooth"], "--split-weights"),
                       (["--split-methods", "lbs,dqs", "--split-weights", "own,heat"], "--split-weights")):
        _, err = run(["cat", *bad, "--frames", "1"], env, expect=2)
        check(named in err, f"{' '.join(bad)}: {err!r}")

    # A mesh without weights of its own: opened with --skeleton under --weights heat; refused without.
    bare = write_tube(os.path.join(work, "bare"), 24, 12, rigged=False)
    obj, skeleton = os.path.join(bare, "tube.obj"), os.path.join(bare, "tube.skeleton")
    image, ready = shot(env, "bare", (W // 2, H), "--skeleton", skeleton, "--weights", "heat", model=obj)
    check(ready == [Weights("heat", obj)], f"the bare OBJ: printed {ready}")
    _, err = run([obj, "--skeleton", skeleton, "--frames", "1"], env)
    check("no sk lines" in err and "tube.obj" in err, f"the bare OBJ under own weights: stderr {err!r}")

    # Past 20k vertices: computed on a worker while the viewer draws, then drawn.
    big = write_tube(os.path.join(work, "big"), 160, 140)  # 22,400 vertices
    with Viewer([big, "--weights", "heat", "--size", "1280x800"], env=env, cwd=work) as viewer:
        display = Display(x.display, viewer.settle)
        try:
            display.find_window("Skinlab")
            started = viewer.next_event("computing weights", "the heat weights started on the worker")
            check(parse_weights(started) == Weights("heat", big), started)
            done = viewer.next_event("weights ready", "the heat weights ready")
            check(parse_weights(done) == Weights("heat", big), done)
            frames = viewer.frames_before(done) - viewer.frames_before(started)
            check(frames >= 1, "no frame drawn while the heat weights were computed")
            print(f"heat on {big}: {frames} frame(s) drawn while computing")
            # The panel's "weights: own | heat | geodesic" (the panel docked at (0, 0): the row under the model's).
            viewer.settle("the panel drawn")
            display.click(225, 78)  # "geodesic"
            started = viewer.next_event("computing weights", "geodesic started after a click on the panel")
            check(parse_weights(started) == Weights("geodesic", big), started)
            done = viewer.next_event("weights ready", "the geodesic weights ready")
            check(parse_weights(done) == Weights("geodesic", big), done)
            display.key("q", ctrl=True, may_quit=True)
            check(viewer.wait("its exit after Ctrl+Q") == 0, "Ctrl+Q: not exit 0")
        finally:
            display.close()

    tp_cat = os.environ.get("SKINLAB_TP_CAT", "")
    if tp_cat and os.path.isdir(tp_cat):
        split, ready = shot(env, "tp_cat_split", (W, H), "--split-weights", "own,heat", model=tp_cat)
        check(ready == [Weights("heat", tp_cat)], f"the course's cat: printed {ready}")
        n = count_differing(half(split, 0, W // 2), half(split, W // 2, W // 2))
        check(n > 0.01 * W // 2 * H, f"the course's cat, own | heat: the halves differ in only {n} pixels")
        print(f"the course's cat, own | heat: {n} pixels differ")
    else:
        print("(the course's cat is not there: its split is not part of this test)")
print("ok", work)
