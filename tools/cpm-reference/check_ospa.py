#!/usr/bin/env python3
"""Independent OSPA of a `cpm-reference track-study` run, from truth.csv and estimates.csv alone.

OSPA (Schuhmacher, Vo & Vo 2008) with cut-off c and order p between the truth set X and the
estimate set Y of each time step (m = |X| <= n = |Y| after swapping):
    d(X, Y) = ( (min over assignments of sum min(c, |x - y|)^p  +  c^p (n - m)) / n )^(1/p),
0 when both are empty. The assignment is solved with a Hungarian algorithm written here (pure
Python, sharing nothing with the C++). Prints the mean OSPA and the mean |cardinality error|;
with --compare ospa.csv also checks the tool's per-step values (to 2 mm: the CSV positions are rounded to 1 mm). Exit 0 agree, 1 not, 2 bad input.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict


def hungarian(cost):
    """Minimum-cost perfect assignment of a square matrix: the total cost."""
    n = len(cost)
    inf = float("inf")
    u, v = [0.0] * (n + 1), [0.0] * (n + 1)
    match = [0] * (n + 1)  # match[j]: row assigned to column j (1-based, 0 = none)
    for i in range(1, n + 1):
        match[0] = i
        j0 = 0
        minv, used, way = [inf] * (n + 1), [False] * (n + 1), [0] * (n + 1)
        while True:
            used[j0] = True
            i0, delta, j1 = match[j0], inf, 0
            for j in range(1, n + 1):
                if not used[j]:
                    cur = cost[i0 - 1][j - 1] - u[i0] - v[j]
                    if cur < minv[j]:
                        minv[j], way[j] = cur, j0
                    if minv[j] < delta:
                        delta, j1 = minv[j], j
            for j in range(n + 1):
                if used[j]:
                    u[match[j]] += delta
                    v[j] -= delta
                else:
                    minv[j] -= delta
            j0 = j1
            if match[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            match[j0] = match[j1]
            j0 = j1
    return sum(cost[match[j] - 1][j - 1] for j in range(1, n + 1))


def ospa(xs, ys, c, p):
    if not xs and not ys:
        return 0.0
    if len(xs) > len(ys):
        xs, ys = ys, xs
    m, n = len(xs), len(ys)
    if m == 0:
        return c
    cost = [[min(c, math.dist(x, y)) ** p for y in ys] for x in xs] + [[c ** p] * n for _ in range(n - m)]
    return (hungarian(cost) / n) ** (1 / p)


def read(path, key):
    sets = defaultdict(list)
    with open(path, newline="") as f:
        r = csv.DictReader(f)
        if r.fieldnames != ["t", key, "x", "y"]:
            raise ValueError(f"{path}: columns {r.fieldnames}, expected t,{key},x,y")
        for row in r:
            sets[round(float(row["t"]), 6)].append((float(row["x"]), float(row["y"])))
    return sets


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--c", type=float, default=100.0)
    ap.add_argument("--p", type=float, default=1.0)
    ap.add_argument("--compare", help="the tool's ospa.csv (t,ospa,cardinality_truth,cardinality_estimate)")
    a = ap.parse_args()
    try:
        truth = read(f"{a.dir}/truth.csv", "id")
        est = read(f"{a.dir}/estimates.csv", "label")
        times = sorted(set(truth) | set(est))
        tool = {}
        if a.compare:
            with open(a.compare, newline="") as f:
                for row in csv.DictReader(f):
                    tool[round(float(row["t"]), 6)] = (float(row["ospa"]), int(row["cardinality_truth"]),
                                                     int(row["cardinality_estimate"]))
            times = sorted(set(times) | set(tool))
    except (OSError, ValueError, KeyError) as e:
        print(f"check_ospa: {e}", file=sys.stderr)
        return 2
    if not times:
        print("check_ospa: no time steps", file=sys.stderr)
        return 2
    total = card = 0.0
    bad = 0
    for t in times:
        d = ospa(truth.get(t, []), est.get(t, []), a.c, a.p)
        total += d
        card += abs(len(truth.get(t, [])) - len(est.get(t, [])))
        if a.compare:
            o = tool.get(t)
            if o is None or abs(o[0] - d) > 2e-3 or o[1] != len(truth.get(t, [])) or o[2] != len(est.get(t, [])):
                bad += 1
                if bad <= 5:
                    print(f"DISAGREE t={t}: here OSPA {d:.6f}, |X| {len(truth.get(t, []))}, |Y| {len(est.get(t, []))}; tool {o}")
    n = len(times)
    print(f"check_ospa: {n} steps, c = {a.c:g} m, p = {a.p:g}: mean OSPA {total / n:.3f} m, "
          f"mean |cardinality error| {card / n:.3f}" + (f"; {bad} steps disagree with the tool" if a.compare else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
