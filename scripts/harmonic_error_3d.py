#!/usr/bin/env python3
"""Error of the 3D harmonic coordinates against the mesh size, on the concave L-shaped prism.

The prism is tests/support/cage_family.h's lPrismCage ([0,2]^2 less [1,2]^2, z in [0,1]; 12
vertices, 20 faces; reentrant edge x = y = 1). Points: 400 spread inside, at least 0.02 from the
faces, and 100 within 0.005-0.05 of the reentrant edge (z in [0.1, 0.9]), from a fixed seed.
Each size runs `greencage coords --method harmonic --mesh-size s` once; the error of a size is the
largest |phi_i - reference| over the points and i (and the rms), split into the two sets. The
reference is the finest size given with --reference (several: the finest is the reference and the
others are compared to it too, which shows how far the reference itself is from converged).

usage: scripts/harmonic_error_3d.py [--greencage build/greencage] [--reference 0.008]
       [--sizes 0.05 0.03 ...] [--work DIR]
"""
import argparse
import math
import os
import random
import subprocess
import sys

XY = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]


def cage_faces():
    faces = []
    for t in [(3, 4, 5), (3, 5, 0), (3, 0, 1), (3, 1, 2)]:
        faces.append((6 + t[0], 6 + t[1], 6 + t[2]))
        faces.append((t[0], t[2], t[1]))
    for i in range(6):
        j = (i + 1) % 6
        faces.append((i, j, 6 + j))
        faces.append((i, 6 + j, 6 + i))
    return faces


def cage_vertices():
    return [(x, y, z) for z in (0, 1) for x, y in XY]


def write_cage(path):
    faces = cage_faces()
    with open(path, "w") as f:
        for z in (0, 1):
            for x, y in XY:
                f.write(f"v {x} {y} {z}\n")
        for a, b, c in faces:
            f.write(f"f {a + 1} {b + 1} {c + 1}\n")


def segment_distance(p, a, b):
    ab = [b[k] - a[k] for k in range(3)]
    ap = [p[k] - a[k] for k in range(3)]
    t = max(0.0, min(1.0, sum(x * y for x, y in zip(ab, ap)) / sum(x * x for x in ab)))
    return math.dist(p, [a[k] + t * ab[k] for k in range(3)])


def edge_distance(p):
    v = cage_vertices()
    return min(segment_distance(p, v[f[k]], v[f[(k + 1) % 3]]) for f in cage_faces() for k in range(3))


def make_points(seed=7):
    rnd = random.Random(seed)
    spread, near = [], []
    while len(spread) < 400:
        x, y, z = rnd.uniform(0, 2), rnd.uniform(0, 2), rnd.uniform(0.02, 0.98)
        # At least 0.02 from every face: inside the L shrunk by 0.02 (the reentrant corner's
        # faces are x = 1 for y > 1 and y = 1 for x > 1).
        if x < 0.02 or y < 0.02 or x > 1.98 or y > 1.98:
            continue
        if x > 1 and y > 1:
            continue
        if y > 1 and x > 0.98:
            continue
        if x > 1 and y > 0.98:
            continue
        if math.hypot(x - 1, y - 1) < 0.02:
            continue
        spread.append((x, y, z))
    while len(near) < 100:
        r = rnd.uniform(0.005, 0.05)
        # The interior angles around the edge: from the face y = 1 (x > 1), angle 0, through the
        # inside, to the face x = 1 (y > 1), angle 3 pi / 2.
        t = rnd.uniform(0.0, 1.5 * math.pi)
        x, y = 1 + r * math.cos(-t), 1 + r * math.sin(-t)
        near.append((x, y, rnd.uniform(0.1, 0.9)))
    return spread, near


def run(greencage, cage, points, size, out):
    """Runs coords once; its rows, wall seconds and peak memory (MB, from /usr/bin/time)."""
    timing = out + ".time"
    with open(out, "w") as f:
        subprocess.run(["/usr/bin/time", "-o", timing, "-f", "%e %M", greencage, "coords",
                        "--cage", cage, "--points", points, "--method", "harmonic",
                        "--mesh-size", str(size)], stdout=f, check=True)
    with open(timing) as f:
        seconds, kb = f.read().split()[-2:]
    rows = []
    with open(out) as f:
        for line in f:
            rows.append([float(v) for v in line.split(",")][:12])
    return rows, float(seconds), float(kb) / 1024


def errors(rows, ref, index):
    worst, sq, n = 0.0, 0.0, 0
    for p in index:
        for a, b in zip(rows[p], ref[p]):
            worst = max(worst, abs(a - b))
            sq += (a - b) ** 2
            n += 1
    return worst, math.sqrt(sq / n)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--greencage", default="build/greencage")
    ap.add_argument("--reference", type=float, nargs="+", default=[0.008])
    ap.add_argument("--sizes", type=float, nargs="*",
                    default=[0.1, 0.07, 0.05, 0.035, 0.03, 0.025, 0.02, 0.015, 0.012])
    ap.add_argument("--work", default="/tmp/greencage_harmonic_error_3d")
    ap.add_argument("--worst", action="store_true", help="print where the largest errors are")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    cage = os.path.join(a.work, "lprism.obj")
    write_cage(cage)
    spread, near = make_points()
    points = os.path.join(a.work, "points.txt")
    with open(points, "w") as f:
        for p in spread + near:
            f.write("%.17g %.17g %.17g\n" % p)
    iSpread, iNear = range(0, 400), range(400, 500)
    results = {}
    for s in sorted(set(a.reference + a.sizes), reverse=True):
        cached = os.path.join(a.work, f"coords_{s}.csv")
        rows, seconds, peak = run(a.greencage, cage, points, s, cached)
        results[s] = (rows, seconds, peak)
        print(f"# s = {s}: {seconds:.2f} s, {peak:.0f} MB", file=sys.stderr, flush=True)
    ref = results[min(a.reference)][0]
    print(f"reference s = {min(a.reference)}")
    print("| s | time | peak memory | max error, spread / near the edge | rms, spread / near the edge |")
    print("|---|---|---|---|---|")
    for s in sorted(results, reverse=True):
        if s == min(a.reference):
            continue
        rows, seconds, peak = results[s]
        ms, rs = errors(rows, ref, iSpread)
        mn, rn = errors(rows, ref, iNear)
        print(f"| {s} | {seconds:.2f} s | {peak:.0f} MB | {ms:.2g} / {mn:.2g} | {rs:.2g} / {rn:.2g} |")
        if a.worst:
            pts = spread + near
            for name, index in (("spread", iSpread), ("near", iNear)):
                w = max(index, key=lambda p: max(abs(u - v) for u, v in zip(rows[p], ref[p])))
                x, y, z = pts[w]
                print(f"    worst {name}: point {w} ({x:.3f}, {y:.3f}, {z:.3f}), "
                      f"{math.hypot(x - 1, y - 1):.3f} from the reentrant edge, "
                      f"{edge_distance(pts[w]):.3f} from the nearest cage edge")


if __name__ == "__main__":
    main()
