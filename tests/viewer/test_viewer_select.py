"""--select under Xvfb: the viewer starts with a joint or a vertex in the inspector,
as a click would, and an inspector left open allocates nothing from frame to frame
(its reports and read-back buffers are kept); a --select the model cannot meet is
refused with one line and exit status 2."""
import os

from viewertest import Xvfb, check, count_differing, read_png, run, steady_allocations, tmpdir

W, H = 800, 600
out_dir = tmpdir()


def shot(env, name, *args):
    path = os.path.join(out_dir, name + ".png")
    out, _ = run([*args, "--size", f"{W}x{H}", "--frames", "30", "--screenshot", path], env)
    check(steady_allocations(out) == 0, f"{name}: allocations in the steady frames: {out}")
    return read_png(path)


def right_part(image):
    """The part of the window where the inspector opens (its right 430 pixels)."""
    w, h, rows = image
    return (430, h, [row[w - 430:] for row in rows])


with Xvfb() as x:
    env = x.env()
    plain = shot(env, "plain", "cylinder", "--frame", "1")
    for name, args in (("joint", ["cylinder", "--frame", "1", "--select", "joint:1"]),
                       ("joint by name", ["cylinder", "--frame", "1", "--select", "joint:joint2"]),
                       ("vertex", ["cylinder", "--frame", "1", "--select", "vertex:100"]),
                       ("playing cat joint", ["cat", "--select", "joint:1"]),
                       ("playing cat vertex", ["cat", "--select", "vertex:2000"])):
        image = shot(env, name.replace(" ", "_"), *args)
        if args[0] == "cylinder":
            n = count_differing(right_part(image), right_part(plain))
            check(n > 5000, f"{name}: the inspector's part of the window barely changed ({n} pixels)")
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
