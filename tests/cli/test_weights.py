"""skinlab-cli weights and --weights heat|geodesic (issue 30): the written model reads
back through every command; an OBJ without sk lines with --skeleton; every command
takes the computed weights; measure compares weight sets by pairs."""
import json
import os
import shutil

from clitest import check, fails, read_obj, run, tmpdir

d = tmpdir()
out = os.path.join(d, "cat-heat")
printed, _ = run("weights", "cat", "--weights", "heat", "--out", out)
check("weights heat for cat: 8194 vertices" in printed, f"weights printed {printed!r}")
check("at most" in printed and "influences per vertex" in printed, "no influence count printed")
written = sorted(os.listdir(out))
check(written == ["blink.animations", "cat.names", "cat.obj", "cat.png", "cat.skeleton", "sit.animations",
                  "walk.animations"], f"weights wrote {written}")

# Every row of sk lines: six pairs, at most six weights, summing to 1.
rows = [line.split()[1:] for line in open(os.path.join(out, "cat.obj")) if line.startswith("sk ")]
check(len(rows) == 8194, f"{len(rows)} sk lines")
for r in rows:
    w = [float(x) for x in r[1::2]]
    check(len(r) == 12 and abs(sum(w) - 1.0) < 1e-5 and all(x >= 0.0 for x in w), f"sk row {r}")
    check(any(x > 0.0 for x in w), f"unweighted row {r}")

# Read back by every command.
info, _ = run("info", out, "--json")
check(json.loads(info)["vertices"] == 8194, "info does not read the written model")
posed = os.path.join(d, "posed.obj")
run("export", out, "--clip", "walk", "--frame", "3", "--out", posed)
same = os.path.join(d, "same.obj")
run("export", "cat", "--weights", "heat", "--clip", "walk", "--frame", "3", "--out", same)
a, _, fa = read_obj(posed)
b, _, fb = read_obj(same)
check(fa == fb and max(abs(x - y) for p, q in zip(a, b) for x, y in zip(p, q)) < 1e-3,
      "the written model poses as cat --weights heat does")
measured, _ = run("measure", out, "--clip", "walk", "--frame", "3", "--method", "lbs", "--json")
check(json.loads(measured)["edge_change"] >= 0.0, "measure does not read the written model")
glb = os.path.join(d, "cat.glb")
run("convert", out, "--out", glb)
check(os.path.getsize(glb) > 1000, "convert wrote nothing")
png = os.path.join(d, "cat.png")
run("render", out, "--frame", "3", "--size", "160x120", "--out", png)
check(os.path.getsize(png) > 0, "render wrote nothing")
again, _ = run("weights", out, "--weights", "geodesic", "--out", os.path.join(d, "again"))
check("weights geodesic" in again, "weights does not read its own output")

# An OBJ without sk lines, with --skeleton: refused as a model with its own weights, weighted by --weights.
bare = os.path.join(d, "bare")
os.makedirs(bare)
with open(os.path.join(out, "cat.obj")) as f, open(os.path.join(bare, "mesh.obj"), "w") as g:
    g.writelines(line for line in f if not line.startswith("sk "))
shutil.copy(os.path.join(out, "cat.skeleton"), os.path.join(d, "skel.skeleton"))
mesh, skel = os.path.join(bare, "mesh.obj"), os.path.join(d, "skel.skeleton")
message = fails("export", mesh, "--skeleton", skel, "--bind", "--out", os.path.join(d, "x.obj"))
check("no sk lines" in message and "mesh.obj" in message, f"export of a bare OBJ said {message!r}")
printed, _ = run("weights", mesh, "--skeleton", skel, "--weights", "geodesic", "--out", os.path.join(d, "bare-out"))
check("weights geodesic" in printed and "fallback" in printed, f"weights on a bare OBJ printed {printed!r}")
run("export", mesh, "--skeleton", skel, "--weights", "heat", "--bind", "--out", os.path.join(d, "x.obj"))

# --weights on every command, for the cylinder too; the cylinder's modes are its own.
for weights in ("heat", "geodesic", "own"):
    run("export", "cylinder", "--weights", weights, "--clip", "bend", "--frame", "2", "--out", os.path.join(d, "c.obj"))
    run("convert", "cylinder", "--weights", weights, "--out", os.path.join(d, "c.glb"))
    run("measure", "cylinder", "--weights", weights, "--clip", "bend", "--frame", "3", "--method", "dqs")
run("render", "cylinder", "--weights", "heat", "--frame", "2", "--size", "160x120", "--out", os.path.join(d, "c.png"))
# At rest the computed weights change nothing.
run("export", "cylinder", "--bind", "--out", os.path.join(d, "rest.obj"))
rest, _, _ = read_obj(os.path.join(d, "rest.obj"))
run("export", "cylinder", "--weights", "heat", "--clip", "bend", "--frame", "0", "--out", os.path.join(d, "zero.obj"))
zero, _, _ = read_obj(os.path.join(d, "zero.obj"))
check(max(abs(x - y) for p, q in zip(rest, zero) for x, y in zip(p, q)) < 1e-4, "frame 0 of bend is not the rest")
check("cylinder's modes" in fails("export", "cat", "--weights", "rigid", "--bind", "--out", os.path.join(d, "x.obj")),
      "--weights rigid on the cat is not refused as the cylinder's")
# --band, the width of the cylinder's smooth band, on another model: refused, as its modes are.
for model in ("cat", out):
    message = fails("export", model, "--weights", "heat", "--band", "4", "--bind", "--out", os.path.join(d, "b.obj"))
    check("--band" in message and "cylinder" in message and model in message, f"--band on {model}: {message!r}")
check(not os.path.exists(os.path.join(d, "b.obj")), "a refused --band wrote its output")
run("export", "cylinder", "--weights", "smooth", "--band", "4", "--bind", "--out", os.path.join(d, "band.obj"))
check("unknown weights 'paint'" in fails("export", "cat", "--weights", "paint", "--bind", "--out", os.path.join(d, "x.obj")),
      "an unknown --weights is not refused")
check("computes nothing" in fails("weights", "cat", "--weights", "own", "--out", os.path.join(d, "own")),
      "weights --weights own is not refused")

# measure --over-clip with both lists: every pair, rows weights/method, in the CSV too.
csv = os.path.join(d, "pairs.csv")
table, _ = run("measure", "cylinder", "--clip", "bend", "--method", "lbs,dqs", "--weights", "own,heat", "--over-clip",
               "--csv", csv)
for label in ("own/lbs", "own/dqs", "heat/lbs", "heat/dqs"):
    check(f"{label} " in table, f"no row {label} in {table}")
header = open(csv).readline().strip().split(",")
check("heat/dqs_edge_change" in header and "own/lbs_radius_ratio" in header, f"CSV header {header}")
single, _ = run("measure", "cylinder", "--clip", "bend", "--method", "lbs", "--over-clip")
check("\nlbs " in single, "one weight set: rows keep the method's name")

# bench weights, the cylinder alone.
bench, _ = run("bench", "weights", "--model", "cylinder", "--json")
times = json.loads(bench)
check(set(times) == {"cylinder_heat_s", "cylinder_geodesic_s"} and all(t > 0 for t in times.values()), f"bench {times}")
print("weights: ok")
