"""--select under Xvfb: the viewer starts with a joint or a vertex in the inspector,
as a click would, and an inspector left open allocates nothing from frame to frame
(its reports and read-back buffers are kept); a --select the model cannot meet is
refused with one line and exit status 2."""
import os

from viewertest import (Xvfb, check, count_differing, event_of, parse_inspector, read_png, run, steady_allocations,
                        tmpdir)

W, H = 800, 600
out_dir = tmpdir()


def shot(env, name, *args):
    """The last frame, and where the inspector was drawn (x, y, w, h; None without one)."""
    path = os.path.join(out_dir, name + ".png")
    out, _ = run([*args, "--size", f"{W}x{H}", "--frames", "30", "--screenshot", path], env)
    check(steady_allocations(out) == 0, f"{name}: allocations in the steady frames: {out}")
    placed = [parse_inspector(l) for l in out.splitlines() if event_of(l) == "inspector"]
    return read_png(path), placed[-1] if placed else None


def part(image, box):
    """The box (x, y, w, h) of the window: where the inspector opened."""
    x, y, w, h = (int(round(v)) for v in box)
    return (w, h, [row[x:x + w] for row in image[2][y:y + h]])


with Xvfb() as x:
    env = x.env()
    plain, none = shot(env, "plain", "cylinder", "--frame", "1")
    check(none is None, f"an inspector drawn with nothing selected, at {none}")
    for name, args in (("joint", ["cylinder", "--frame", "1", "--select", "joint:1"]),
                       ("joint by name", ["cylinder", "--frame", "1", "--select", "joint:joint2"]),
                       ("vertex", ["cylinder", "--frame", "1", "--select", "vertex:100"]),
                       ("playing cat joint", ["cat", "--select", "joint:1"]),
                       ("playing cat vertex", ["cat", "--select", "vertex:2000"])):
        image, box = shot(env, name.replace(" ", "_"), *args)
        check(box is not None, f"{name}: no inspector drawn")
        if args[0] == "cylinder":
            n = count_differing(part(image, box), part(plain, box))
            check(n > 0.2 * box[2] * box[3], f"{name}: the inspector's part of the window at {box} barely changed "
                                              f"({n} pixels)")
            print(f"{name}: inspector drawn ({n} pixels differ from no selection), 0 allocations in steady frames")
    for start, bad, says in (
            (["cylinder"], "joint:nope", "cylinder has no joint 'nope'"),
            (["cylinder"], "vertex:1640", "cylinder has vertices 0 to 1639"),
            (["cylinder"], "vertex:-1", "cylinder has vertices 0 to 1639"),
            (["cylinder"], "bone:1", "--select expects joint:NAME"),
            # The lesson's first step shows the cylinder: the vertex is read against it, not the cat.
            (["cat", "--lesson", "cylinder-mesh"], "vertex:5000", "cylinder has vertices 0 to 1639")):
        _, err = run([*start, "--select", bad, "--frames", "1"], env, expect=2)
        lines = err.strip().splitlines()
        check(len(lines) == 1 and says in lines[0], f"--select {bad}: {err!r}")
print("ok")
