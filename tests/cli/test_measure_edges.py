"""measure's edge_change and volume_ratio, recomputed here from the exported meshes.

edge_change: the mean over the mesh's distinct edges of |l / l0 - 1|, vertices that
share a rest position (the texture seam) taken as one. volume_ratio: the enclosed
volume, each open end closed by a fan to its centroid, over the rest volume."""
import json
import os

from clitest import check, read_obj, run, tmpdir


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def length(a):
    return sum(x * x for x in a) ** 0.5


def det(a, b, c):
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]))


def welded(rest, faces):
    first = {}
    weld = [first.setdefault(p, i) for i, p in enumerate(rest)]
    return [tuple(weld[i] for i in f) for f in faces]


def edge_change(rest, moved, faces):
    edges = {tuple(sorted((f[k], f[(k + 1) % 3]))) for f in faces for k in range(3)}
    changes = [abs(length(sub(moved[a], moved[b])) / length(sub(rest[a], rest[b])) - 1) for a, b in edges if a != b]
    return sum(changes) / len(changes)


def volume(points, faces, rest):
    six_v = sum(det(points[a], points[b], points[c]) for a, b, c in faces)
    uses = {}
    for f in faces:
        for k in range(3):
            e = (f[k], f[(k + 1) % 3])
            uses.setdefault(tuple(sorted(e)), []).append(e)
    boundary = [es[0] for es in uses.values() if len(es) == 1]
    # The cylinder's two open ends, told apart by their rest height.
    for loop in ([e for e in boundary if rest[e[0]][2] < 25], [e for e in boundary if rest[e[0]][2] > 25]):
        verts = {v for e in loop for v in e}
        c = tuple(sum(points[v][k] for v in verts) / len(verts) for k in range(3))
        six_v += sum(det(points[b], points[a], c) for a, b in loop)
    return six_v / 6


d = tmpdir()
rest_path = os.path.join(d, "rest.obj")
run("export", "cylinder", "--bind", "--out", rest_path)
rest_points, _, rest_faces = read_obj(rest_path)
faces = welded(rest_points, rest_faces)
rest_volume = volume(rest_points, faces, rest_points)
for clip, frame in (("twist", "1.5"), ("twist", "3"), ("bend", "2")):
    for method in ("lbs", "dqs"):
        path = os.path.join(d, f"{clip}-{frame}-{method}.obj")
        run("export", "cylinder", "--clip", clip, "--frame", frame, "--method", method, "--out", path)
        moved, _, _ = read_obj(path)
        out, _ = run("measure", "cylinder", "--clip", clip, "--frame", frame, "--method", method, "--json")
        m = json.loads(out)
        want = edge_change(rest_points, moved, faces)
        # The OBJ keeps 7 significant digits: agreement to about 1e-6 of an edge.
        check(abs(m["edge_change"] - want) < 2e-5, f"{clip} {frame} {method}: edge_change {m['edge_change']} vs {want}")
        want_v = volume(moved, faces, rest_points) / rest_volume
        check(abs(m["volume_ratio"] - want_v) < 1e-5,
              f"{clip} {frame} {method}: volume {m['volume_ratio']} vs {want_v}")
print("ok")
