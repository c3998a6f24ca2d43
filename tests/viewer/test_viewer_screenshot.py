"""The viewer under Xvfb: it runs a few frames on the cylinder and exits 0, its
screenshot shows the model (not a blank or uniform picture), and every display
toggle changes what is drawn."""
import os
import subprocess

from viewertest import BIN, WAIT, Xvfb, check, count_differing, differ, read_png, run, tmpdir

W, H = 400, 300
out_dir = tmpdir()


def shot(env, name, *args):
    path = os.path.join(out_dir, name + ".png")
    run(["cylinder", "--size", f"{W}x{H}", "--frames", "3", "--screenshot", path, *args], env)
    image = read_png(path)
    check(image[0] == W and image[1] == H, f"{name}: {image[0]}x{image[1]}, expected {W}x{H}")
    return image


def model_pixels(image):
    """Pixels that differ from the background (the top-left corner's colour)."""
    w, h, rows = image
    bg = rows[0][0]
    return [(x, y, rows[y][x]) for y in range(h) for x in range(w) if differ(rows[y][x], bg)]


with Xvfb() as x:
    env = x.env()

    # The cylinder bent by 60 degrees (key 2 of "bend"), the mesh alone.
    mesh = shot(env, "mesh", "--frame", "2", "--show", "mesh")
    w, h, rows = mesh
    corners = {rows[0][0], rows[0][w - 1], rows[h - 1][0], rows[h - 1][w - 1]}
    check(len(corners) == 1, f"the four corners should be background, got {corners}")
    px = model_pixels(mesh)
    share = len(px) / (w * h)
    check(0.03 < share < 0.8, f"model covers {share:.1%} of the picture")
    colours = {c for _, _, c in px}
    check(len(colours) > 50, f"a lit surface has many shades, got {len(colours)}")
    cx = sum(p[0] for p in px) / len(px) / w
    cy = sum(p[1] for p in px) / len(px) / h
    check(0.25 < cx < 0.75 and 0.25 < cy < 0.75, f"framed model's centre at ({cx:.2f}, {cy:.2f}) of the picture")
    xs, ys = [p[0] for p in px], [p[1] for p in px]
    check(min(xs) > 0 and max(xs) < w - 1 and min(ys) > 0 and max(ys) < h - 1,
          "framed model should not touch the border")

    # Every toggle changes the picture (at least 0.2% of the pixels by more than 8/255).
    def changes(name, image, against=mesh):
        n = count_differing(image, against)
        check(n > 0.002 * W * H, f"{name}: only {n} pixels differ")
        print(f"{name}: {n} pixels differ")

    changes("skeleton", shot(env, "skeleton", "--frame", "2", "--show", "mesh,skeleton"))
    changes("joint axes", shot(env, "axes", "--frame", "2", "--show", "mesh,axes"))
    changes("wireframe", shot(env, "wireframe", "--frame", "2", "--show", "mesh,wireframe"))
    changes("ground", shot(env, "ground", "--frame", "2", "--show", "mesh,ground"))
    changes("bind ghost", shot(env, "ghost", "--frame", "2", "--show", "mesh,bind"))
    changes("no mesh", shot(env, "bones_only", "--frame", "2", "--show", "skeleton"))
    changes("panel", shot(env, "panel", "--frame", "2", "--show", "mesh,panel"))
    weights = shot(env, "weights", "--frame", "2", "--show", "mesh,weights")
    changes("weight colours", weights)
    heat0 = shot(env, "heat0", "--frame", "2", "--show", "mesh", "--heat", "0")
    heat1 = shot(env, "heat1", "--frame", "2", "--show", "mesh", "--heat", "1")
    changes("heatmap", heat0)
    changes("heatmap of another joint", heat1, heat0)
    changes("heatmap vs all joints", heat0, weights)
    changes("bind pose", shot(env, "bind", "--bind", "--show", "mesh"))
    changes("rigid weights", shot(env, "rigid", "--frame", "2", "--show", "mesh", "--weights", "rigid"))
    changes("another frame", shot(env, "frame1", "--frame", "1", "--show", "mesh"))
    # Dual quaternions keep the twisted tube's thickness where linear blend pinches it.
    twist_lbs = shot(env, "twist_lbs", "--clip", "twist", "--frame", "3", "--show", "mesh")
    changes("dual quaternion skinning",
            shot(env, "twist_dqs", "--clip", "twist", "--frame", "3", "--show", "mesh", "--method", "dqs"), twist_lbs)

    # The lab sheet's CPU path draws the same picture as GPU skinning.
    cpu = shot(env, "cpu", "--frame", "2", "--show", "mesh", "--skinning", "cpu")
    n = count_differing(cpu, mesh)
    check(n <= 0.005 * W * H, f"CPU and GPU skinning differ in {n} pixels")
    print(f"cpu vs gpu: {n} pixels differ")

    # The home view is the one skinlab-cli render frames: the same picture (up to
    # antialiased edges: the window is not multisampled).
    path = os.path.join(out_dir, "render.png")
    cli = subprocess.run([os.path.join(BIN, "skinlab-cli"), "render", "cylinder", "--frame", "2", "--size",
                          f"{W}x{H}", "--show", "mesh", "--out", path], capture_output=True, text=True, timeout=WAIT)
    check(cli.returncode == 0, f"skinlab-cli render: {cli.stderr}")
    n = count_differing(read_png(path), mesh)
    check(n <= 0.01 * W * H, f"viewer and skinlab-cli render differ in {n} pixels")
    print(f"viewer vs skinlab-cli render: {n} pixels differ")

    # A model that cannot load does not stop the viewer: it shows the cylinder.
    path = os.path.join(out_dir, "bad.png")
    run(["/nonexistent/model", "--size", f"{W}x{H}", "--frames", "2", "--show", "mesh", "--frame", "2",
         "--screenshot", path], env)
    check(count_differing(read_png(path), mesh) <= 0.005 * W * H, "after a failed load the cylinder shows")

print("ok")
