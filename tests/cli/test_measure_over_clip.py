"""measure --over-clip: every frame by lbs, dqs and cor, against values worked out by hand
and an independent computation from the exported surfaces.

Twist clip with linear weights (w = z / L, 1/2 at the joint): frame f turns joint 1 by
a = 60 f degrees. LBS gives a ring at the joint (p + R p) / 2, radius ratio |cos(a / 2)|,
and at 180 degrees a volume of 1/3 (test_measures.cpp derives it); DQS and CoR turn each
ring rigidly about the axis: radius ratio 1. Edge change is recomputed here from the OBJ
that export writes for the same pose: the mean over distinct edges (seam copies welded
by position) of |l / l0 - 1|."""
import math
import os

from clitest import check, fails, read_obj, run, tmpdir

d = tmpdir()
csv_path = os.path.join(d, "twist.csv")
out, _ = run("measure", "cylinder", "--clip", "twist", "--method", "lbs,dqs,cor", "--over-clip", "--csv", csv_path)
with open(csv_path) as f:
    lines = f.read().splitlines()
header = lines[0].split(",")
want_header = ["frame"] + [f"{m}_{k}" for m in ("lbs", "dqs", "cor")
                           for k in ("edge_change", "volume_ratio", "radius_ratio")]
check(header == want_header, f"CSV header {header}")
rows = [dict(zip(header, map(float, line.split(",")))) for line in lines[1:]]
check(len(rows) == 4 and [r["frame"] for r in rows] == [0, 1, 2, 3], f"one row per frame: {len(rows)} rows")
for r in rows:
    a = math.radians(60 * r["frame"])
    check(abs(r["lbs_radius_ratio"] - abs(math.cos(a / 2))) < 1e-5, f"frame {r['frame']}: LBS radius {r}")
    for m in ("dqs", "cor"):
        check(abs(r[f"{m}_radius_ratio"] - 1) < 1e-5, f"frame {r['frame']}: {m} radius {r}")
check(abs(rows[3]["lbs_volume_ratio"] - 1 / 3) < 1e-5, f"LBS volume at 180: {rows[3]}")


def edge_change(rest_path, posed_path):
    rest, _, faces = read_obj(rest_path)
    posed, _, _ = read_obj(posed_path)
    weld = {}
    ids = [weld.setdefault(p, len(weld)) for p in rest]
    first = {}
    for v, i in enumerate(ids):
        first.setdefault(i, v)
    edges = set()
    for f in faces:
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            a, b = ids[a], ids[b]
            if a != b:
                edges.add((min(a, b), max(a, b)))
    total = 0.0
    for a, b in edges:
        l0 = math.dist(rest[first[a]], rest[first[b]])
        total += abs(math.dist(posed[first[a]], posed[first[b]]) / l0 - 1)
    return total / len(edges)


rest_path = os.path.join(d, "rest.obj")
run("export", "cylinder", "--bind", "--out", rest_path)
for frame in (1, 3):
    for m in ("lbs", "dqs", "cor"):
        posed = os.path.join(d, f"twist_{m}_{frame}.obj")
        run("export", "cylinder", "--clip", "twist", "--frame", frame, "--method", m, "--out", posed)
        want = edge_change(rest_path, posed)
        got = rows[frame][f"{m}_edge_change"]
        check(abs(got - want) < 1e-4 * max(1.0, want) + 2e-6, f"frame {frame} {m}: edge change {got}, recomputed {want}")

# The summary: worst (farthest from the rest value) and mean of each CSV column.
summary = {}
for line in out.splitlines():
    parts = line.split()
    if len(parts) == 5 and parts[0] in ("lbs", "dqs", "cor"):
        summary[(parts[0], parts[1])] = (float(parts[2]), int(parts[3]), float(parts[4]))
check(len(summary) == 9, f"expected 9 summary lines:\n{out}")
for (m, k), (worst, worst_frame, mean) in summary.items():
    column = [r[f"{m}_{k}"] for r in rows]
    ideal = 0.0 if k == "edge_change" else 1.0
    far = max(column, key=lambda v: abs(v - ideal))
    check(abs(worst - far) < 1e-6 and abs(column[worst_frame] - far) < 1e-6, f"{m} {k}: worst {worst} vs {far}")
    check(abs(mean - sum(column) / len(column)) < 1e-6, f"{m} {k}: mean {mean}")

# The project's cat walking: no radius column; two frames' edge change recomputed.
cat_csv = os.path.join(d, "cat.csv")
run("measure", "cat", "--method", "cor,lbs", "--over-clip", "--csv", cat_csv)
with open(cat_csv) as f:
    lines = f.read().splitlines()
check(lines[0] == "frame,cor_edge_change,cor_volume_ratio,lbs_edge_change,lbs_volume_ratio", f"cat header {lines[0]}")
cat_rows = [list(map(float, line.split(","))) for line in lines[1:]]
cat_rest = os.path.join(d, "cat_rest.obj")
run("export", "cat", "--bind", "--out", cat_rest)
for frame in (0, 19):
    posed = os.path.join(d, f"cat_cor_{frame}.obj")
    run("export", "cat", "--frame", frame, "--method", "cor", "--out", posed)
    want = edge_change(cat_rest, posed)
    check(abs(cat_rows[frame][1] - want) < 2e-4 * want, f"cat frame {frame}: {cat_rows[frame][1]} vs {want}")

# Bad input: one line, exit 2.
for args, says in ((("--method", "lbs,foo", "--over-clip"), "--method"),
                   (("--method", "lbs,lbs", "--over-clip"), "twice"),
                   (("--method", "lbs", "--over-clip", "--frame", "1"), "--frame"),
                   (("--method", "lbs", "--frame", "1", "--csv", csv_path), "--over-clip"),
                   (("--method", "cor", "--over-clip", "--cor-sigma", "0"), "--cor-sigma"),
                   (("--method", "lbs", "--over-clip", "--csv", os.path.join(d, "no", "such", "x.csv")), "x.csv")):
    line = fails("measure", "cylinder", "--clip", "twist", *args)
    check(says in line, f"{args}: {line}")
