"""The viewer's windows beside the model, drawn under Xvfb at 1280x800 and 800x500: the
inspector, opened on a joint or a vertex (lesson step 3 on the cylinder; the project's
cat), covers at most a quarter of the model's pixels and lies inside the window; no text
the viewer measures is cut (the inspector's table cells, the methods compared plot
labels and caption: `skinlab: cut off WHAT`, ui/text_fit.hpp), and the panel writes in
DejaVu Sans (no word on stderr of ImGui's built-in font)."""
import os

from viewertest import Xvfb, check, cut_off, differ, event_of, parse_inspector, read_png, run, tmpdir

work = tmpdir()


def shot(env, name, args, size):
    path = os.path.join(work, name + ".png")
    out, err = run([*args, "--size", f"{size[0]}x{size[1]}", "--frames", "12", "--screenshot", path], env)
    check("built-in font" not in err, f"{name}: the panel is not in DejaVu Sans: {err}")
    cut = cut_off(out)
    check(not cut, f"{name}: text cut off: {cut}")
    return read_png(path), out


def inspector_of(name, out, size):
    lines = [l for l in out.splitlines() if event_of(l) == "inspector"]
    check(lines, f"{name}: no inspector line")
    x, y, w, h = parse_inspector(lines[-1])
    check(x >= 0 and y >= 0 and x + w <= size[0] + 0.5 and y + h <= size[1] + 0.5,
          f"{name}: the inspector at {x, y, w, h} leaves the {size} window")
    return x, y, w, h


with Xvfb() as x:
    env = x.env()
    for size in ((1280, 800), (800, 500)):
        tag = f"{size[0]}x{size[1]}"
        # Lesson step 3 ("click joint 1 or 2"): its toggles are the step's.
        for what in ("joint:1", "vertex:812"):
            _, out = shot(env, f"lesson3_{what.replace(':', '')}_{tag}", ["cylinder", "--lesson", "local-global", "--select", what],
                          size)
            print(tag, "lesson 3", what, "inspector at", inspector_of(what, out, size))
        # The project's cat: the model's pixels are those the mesh changes (the same
        # view with and without it); the inspector may hide at most a quarter of them.
        cat = ["cat", "--clip", "walk", "--frame", "10"]
        bare, _ = shot(env, f"cat_nomesh_{tag}", [*cat, "--show", "panel"], size)
        model, _ = shot(env, f"cat_{tag}", [*cat, "--show", "mesh,panel"], size)
        pixels = [(px, py) for py, (ra, rb) in enumerate(zip(model[2], bare[2]))
                  for px, (p, q) in enumerate(zip(ra, rb)) if differ(p, q)]
        check(len(pixels) > 0.02 * size[0] * size[1], f"{tag}: the cat covers only {len(pixels)} pixels")
        for what in ("joint:5", "vertex:100"):
            _, out = shot(env, f"cat_{what.replace(':', '')}_{tag}", [*cat, "--show", "mesh,panel", "--select", what],
                          size)
            ix, iy, iw, ih = inspector_of(what, out, size)
            hidden = sum(1 for px, py in pixels if ix <= px < ix + iw and iy <= py < iy + ih)
            print(f"{tag} cat {what}: the inspector at {ix:.0f} {iy:.0f} {iw:.0f}x{ih:.0f} hides {hidden} of "
                  f"{len(pixels)} model pixels")
            check(hidden <= 0.25 * len(pixels), f"{tag} cat {what}: the inspector hides {hidden} of {len(pixels)}")
        # Methods compared over the clip: the plot labels (the data's min .. max) and the caption fit.
        shot(env, f"compare_{tag}", ["cylinder", "--frame", "2", "--show", "mesh,compare"], size)
print("ok")
