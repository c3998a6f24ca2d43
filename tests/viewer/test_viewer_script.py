"""A timeline script in the viewer under Xvfb, on the project's cat: --script
(skinlab-cli's format) with a fixed time step (--fps) shows at time T what
`skinlab-cli render cat --script FILE --time T` draws: walking, easing into
sitting, the lids shut in a blink once seated; nothing allocates in the steady
frames, with the panel's script controls too."""
import os
import subprocess

from viewertest import BIN, WAIT, Xvfb, check, count_differing, differ, read_png, run, steady_allocations, tmpdir

W, H = 320, 240
out_dir = tmpdir()
SCRIPT = """# walk, ease into sitting, blink once seated
play walk
at 0.5 crossfade sit 1.0 ease-in-out
loop clamp
at 1.92 blink
end 2.5
"""
script = os.path.join(out_dir, "cat.script")
with open(script, "w") as f:
    f.write(SCRIPT)
no_blink = os.path.join(out_dir, "no_blink.script")
with open(no_blink, "w") as f:
    f.write(SCRIPT.replace("at 1.92 blink\n", ""))


def viewer(env, name, *args):
    path = os.path.join(out_dir, name + ".png")
    out, _ = run(["cat", "--size", f"{W}x{H}", "--screenshot", path, *args], env)
    check(steady_allocations(out) == 0, f"{name}: allocations in the steady frames: {out}")
    return read_png(path)


def cli(name, script_file, time):
    path = os.path.join(out_dir, name + ".png")
    p = subprocess.run([os.path.join(BIN, "skinlab-cli"), "render", "cat", "--script", script_file, "--time", str(time),
                        "--size", f"{W}x{H}", "--show", "mesh", "--out", path], capture_output=True, text=True,
                       timeout=WAIT)
    check(p.returncode == 0, f"skinlab-cli render: {p.stderr}")
    return read_png(path)


def blocks(image, k=4):
    """The image averaged over k x k blocks: antialiased edges (the CLI renders
    multisampled, the window does not) average out, poses do not."""
    w, h, rows = image
    out = []
    for by in range(h // k):
        row = []
        for bx in range(w // k):
            s = [0, 0, 0]
            for y in range(by * k, by * k + k):
                for p in rows[y][bx * k:bx * k + k]:
                    s[0] += p[0]
                    s[1] += p[1]
                    s[2] += p[2]
            row.append((s[0] // (k * k), s[1] // (k * k), s[2] // (k * k)))
        out.append(row)
    return w // k, h // k, out


def same_picture(a, b, what):
    n = count_differing(blocks(a), blocks(b), 16)
    check(n <= 0.01 * (W // 4) * (H // 4), f"{what}: {n} of {(W // 4) * (H // 4)} 4x4 blocks differ")
    print(f"{what}: {n} blocks differ")


def closer_to(image, right, wrong, what):
    """On the pixels where `right` and `wrong` differ, `image` is mostly `right`."""
    mask = [(x, y) for y in range(H) for x in range(W) if differ(right[2][y][x], wrong[2][y][x], 24)]
    check(len(mask) > 50, f"{what}: the two references differ in only {len(mask)} pixels")
    hits = sum(not differ(image[2][y][x], right[2][y][x], 24) for x, y in mask)
    misses = sum(not differ(image[2][y][x], wrong[2][y][x], 24) for x, y in mask)
    print(f"{what}: of {len(mask)} telling pixels {hits} match, {misses} match the other")
    check(hits > 0.7 * len(mask) and misses < 0.2 * len(mask), what)


with Xvfb() as x:
    env = x.env()
    # t = 1.0 (frame 10 at 10 fps): halfway through the walk -> sit crossfade.
    fade = viewer(env, "fade", "--script", script, "--fps", "10", "--frames", "11", "--show", "mesh,texture")
    fade_cli = cli("fade_cli", script, 1.0)
    same_picture(fade, fade_cli, "t = 1.0, viewer vs skinlab-cli")
    closer_to(fade, fade_cli, cli("earlier_cli", script, 0.8), "t = 1.0 rather than 0.8")
    # t = 2.0: seated, the lids shut (the blink at 1.92, closed 80 ms in).
    shut = viewer(env, "shut", "--script", script, "--fps", "10", "--frames", "21", "--show", "mesh,texture")
    shut_cli = cli("shut_cli", script, 2.0)
    same_picture(shut, shut_cli, "t = 2.0, viewer vs skinlab-cli")
    closer_to(shut, shut_cli, cli("open_cli", no_blink, 2.0), "lids shut at t = 2.0")

    # A script the model cannot play: one line naming the file and line, exit 2.
    bad = os.path.join(out_dir, "bad.script")
    with open(bad, "w") as f:
        f.write("play walk\nat 1 crossfade gallop 0.5\n")
    _, err = run(["cat", "--script", bad, "--frames", "2"], env, expect=2)
    check(f"{bad}:2:" in err and "gallop" in err, f"the bad line is not named: {err!r}")
    _, err = run(["cat", "--script", bad, "--frame", "2"], env, expect=2)
    check("--script and --frame" in err, f"--script with --frame: {err!r}")

    # The panel with its script controls allocates nothing either.
    for name, args in (("script_panel", ["--script", script, "--fps", "30", "--frames", "24"]),):
        path = os.path.join(out_dir, name + ".png")
        out, _ = run(["cat", "--size", "720x560", "--show", "mesh,texture,panel", "--screenshot", path, *args], env)
        check(steady_allocations(out) == 0, f"{name}: allocations in the steady frames: {out}")
    print(f"screenshots in {out_dir}")

print("ok")
