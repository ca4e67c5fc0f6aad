#!/usr/bin/env python3
"""Independent check of a `cpm-reference scenario` run, from trajectories.csv, cav_tracks.csv and
scene.json alone (the issue's checks; metrics.json is not read):

- urban-corner: the CAV tracks the hidden pedestrian (a track of class pedestrian within 1.5 m of
  them) at least 2 s before its first line of sight (the segment CAV-pedestrian clear of every
  building), and the localisation correction at --correction-s at least halves that track's
  covariance (trace, the step before against the step after).
- straight-road: the CAV tracks the crossing pedestrian while at least 30 m from them; keeps at
  least 1 m between its footprint (a rectangle about its centre) and every pedestrian; crosses the
  dashed line (its footprint reaches past the lanes' shared boundary) while passing behind the
  crossing pedestrian (they are on its right, walking away, as it passes); keeps its lane (its
  centre within 0.4 m of its lane's centreline) while passing the pedestrian walking along the
  opposite lane; and is back in its lane (within 0.5 m) 40 m after the crossing pedestrian.
- lab-crossing: the CAV comes to rest with its front before the stop line (at most 3 s before the
  runner steps on the crossing, or later, and before it passes the crossing), is never on the
  crossing while the runner is, starts again and goes on past the crossing at no more than the
  map's lower speed (--after-limit-kmh).
- lab-crossing-no-v2x: the CAV does not stop before it has passed the crossing.

Prints one line per check; exit 0 when all pass, 1 when one fails, 2 on bad input.
"""
import argparse
import csv
import json
import math
import sys
from collections import defaultdict


def load(d):
    rows = defaultdict(dict)  # t -> actor -> (x, y, heading_deg, speed)
    with open(f"{d}/trajectories.csv", newline="") as f:
        for r in csv.DictReader(f):
            rows[round(float(r["t"]) * 10)][r["actor"]] = (float(r["x"]), float(r["y"]), float(r["heading_deg"]),
                                                         float(r["speed"]))
    tracks = defaultdict(list)
    with open(f"{d}/cav_tracks.csv", newline="") as f:
        for r in csv.DictReader(f):
            tracks[round(float(r["t"]) * 10)].append(
                (r["class"], float(r["x"]), float(r["y"]), float(r["cov_xx"]), float(r["cov_yy"])))
    with open(f"{d}/scene.json") as f:
        scene = json.load(f)
    return rows, tracks, scene


def corners(c, scene):
    x, y, h = c[0], c[1], math.radians(c[2])
    l, w = scene["cav"]["length"] / 2, scene["cav"]["width"] / 2
    return [(x + math.cos(h) * a - math.sin(h) * b, y + math.sin(h) * a + math.cos(h) * b)
            for a, b in ((l, w), (l, -w), (-l, -w), (-l, w))]


def footprint_distance(c, scene, p):
    h = math.radians(c[2])
    dx, dy = p[0] - c[0], p[1] - c[1]
    lx, ly = math.cos(h) * dx + math.sin(h) * dy, -math.sin(h) * dx + math.cos(h) * dy
    return math.hypot(max(0.0, abs(lx) - scene["cav"]["length"] / 2), max(0.0, abs(ly) - scene["cav"]["width"] / 2))


def cross(a, b, c, d):
    def o(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    return (o(c, d, a) > 0) != (o(c, d, b) > 0) and (o(a, b, c) > 0) != (o(a, b, d) > 0)


def sight(scene, a, b):
    for poly in scene["buildings"]:
        for i in range(len(poly)):
            if cross(a, b, poly[i - 1], poly[i]):
                return False
    return True


def inside(poly, p):
    n, res = len(poly), False
    for i in range(n):
        (xi, yi), (xj, yj) = poly[i], poly[i - 1]
        if (yi > p[1]) != (yj > p[1]) and p[0] < (xj - xi) * (p[1] - yi) / (yj - yi) + xi:
            res = not res
    return res


def polygons_overlap(a, b):
    return any(inside(b, p) for p in a) or any(inside(a, p) for p in b) or any(
        cross(a[i - 1], a[i], b[j - 1], b[j]) for i in range(len(a)) for j in range(len(b)))


def first_track(rows, tracks, who, cls="pedestrian", gate=1.5):
    for k in sorted(rows):
        if who in rows[k]:
            p = rows[k][who]
            for t in tracks.get(k, []):
                if t[0] == cls and math.hypot(t[1] - p[0], t[2] - p[1]) < gate:
                    return k, t
    return None, None


def lateral(scene, p):
    """The distance from p to the nearest lane centreline, and that centreline's index."""
    best = (1e9, -1)
    for i, line in enumerate(scene["lane_centrelines"]):
        for a, b in zip(line, line[1:]):
            dx, dy = b[0] - a[0], b[1] - a[1]
            l2 = dx * dx + dy * dy
            f = max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) if l2 > 0 else 0
            best = min(best, (math.hypot(a[0] + f * dx - p[0], a[1] + f * dy - p[1]), i))
    return best


class Checks:
    def __init__(self):
        self.failed = 0

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        self.failed += 0 if ok else 1


def urban_corner(rows, tracks, scene, a, check):
    k_track, _ = first_track(rows, tracks, "hidden")
    k_sight = next((k for k in sorted(rows) if "hidden" in rows[k] and
                    sight(scene, rows[k]["cav"][:2], rows[k]["hidden"][:2])), None)
    check(k_track is not None and k_sight is not None,
          f"the hidden pedestrian is tracked (t {k_track and k_track / 10}) and seen (t {k_sight and k_sight / 10})")
    if k_track is None or k_sight is None:
        return
    check(k_sight - k_track >= 20, f"tracked {(k_sight - k_track) / 10:.1f} s before the first line of sight (>= 2 s)")
    kc = round(a.correction_s * 10)

    def trace(k):
        p = rows[k]["hidden"]
        near = [t for t in tracks.get(k, []) if t[0] == "pedestrian" and math.hypot(t[1] - p[0], t[2] - p[1]) < 1.5]
        return min((t[3] + t[4] for t in near), default=None)
    before, after = trace(kc - 1), trace(kc + 1)
    check(before is not None and after is not None and after < 0.5 * before,
          f"the correction at {a.correction_s} s shrinks the track's covariance trace {before} -> {after} m^2")


def straight_road(rows, tracks, scene, a, check):
    k, _ = first_track(rows, tracks, "crosser")
    d = math.hypot(rows[k]["cav"][0] - rows[k]["crosser"][0], rows[k]["cav"][1] - rows[k]["crosser"][1]) if k else 0
    check(k is not None and d >= 30, f"aware of the crossing pedestrian at {d:.1f} m (>= 30 m)")
    worst = min(footprint_distance(r["cav"], scene, r[who]) for r in rows.values() for who in r if who != "cav")
    check(worst >= 1.0, f"footprint to pedestrian at least {worst:.2f} m (>= 1 m)")
    # The lanes' shared boundary: midway between the two centrelines (straight, along x).
    ys = sorted(line[0][1] for line in scene["lane_centrelines"])
    boundary, own = 0.5 * (ys[0] + ys[1]), ys[0]
    passing = [r for r in rows.values() if "crosser" in r and abs(r["cav"][0] - r["crosser"][0]) < 6]
    over = [r for r in passing if max(p[1] for p in corners(r["cav"], scene)) > boundary]
    check(len(over) > 0, f"crosses the dashed line (y {boundary:.2f}) while passing the crossing pedestrian")
    ks = sorted(rows)
    k_pass = next((k for k in ks if "crosser" in rows[k] and rows[k]["cav"][0] >= rows[k]["crosser"][0]), None)
    if k_pass is not None:
        c, p = rows[k_pass]["cav"], rows[k_pass]["crosser"]
        prev = rows[k_pass - 5]["crosser"] if k_pass - 5 in rows and "crosser" in rows[k_pass - 5] else p
        check(p[1] < c[1] and p[1] < prev[1],
              f"passes behind them: at t {k_pass / 10} they are on its right ({p[1]:.2f} < {c[1]:.2f}), walking away")
    else:
        check(False, "passes the crossing pedestrian")
    walker = [abs(r["cav"][1] - own) for r in rows.values() if "walker" in r and abs(r["cav"][0] - r["walker"][0]) < 10]
    check(walker and max(walker) <= 0.4, f"keeps its lane passing the walker: {max(walker or [0]):.2f} m off (<= 0.4 m)")
    x_cross = rows[k_pass]["crosser"][0] if k_pass is not None else 0
    back = [abs(r["cav"][1] - own) for r in rows.values() if r["cav"][0] > x_cross + 40]
    check(back and max(back) <= 0.5, f"back in its lane 40 m on: {max(back or [9]):.2f} m off (<= 0.5 m)")


def lab_crossing(rows, tracks, scene, a, check, v2x):
    walk = scene["crosswalks"][0]
    line = scene["stop_lines"][0]
    line_y = 0.5 * (line[0][1] + line[1][1])
    ks = sorted(rows)
    on = [k for k in ks if "runner" in rows[k] and inside(walk, rows[k]["runner"][:2])]
    check(len(on) > 0, f"the runner is on the crossing from t {on and on[0] / 10} to {on and on[-1] / 10}")
    if not on:
        return
    front = {k: max(p[1] for p in corners(rows[k]["cav"], scene)) for k in ks}
    rest = [k for k in ks if rows[k]["cav"][3] < 0.05 and front[k] < line_y]
    if not v2x:
        passed = next((k for k in ks if front[k] > max(p[1] for p in walk)), None)
        stopped = [k for k in ks if rows[k]["cav"][3] < 0.05 and (passed is None or k < passed)]
        check(passed is not None and not stopped, f"does not stop before passing the crossing (passed at t "
              f"{passed and passed / 10}, {len(stopped)} steps at rest before)")
        return
    passed = next((k for k in ks if front[k] > max(p[1] for p in walk)), len(ks) * 10)
    waited = [k for k in rest if on[0] - 30 <= k < passed]
    check(len(waited) > 0, f"at rest before the stop line (front {max((front[k] for k in waited), default=0):.2f} m "
          f"< {line_y:.2f}) from at most 3 s before the runner steps on the crossing until it goes on")
    inside_when_occupied = [k for k in on if polygons_overlap(corners(rows[k]["cav"], scene), walk)]
    check(not inside_when_occupied, "never on the crossing while the runner is")
    after = [k for k in ks if k > on[-1] and front[k] > max(p[1] for p in walk) + 5]
    check(len(after) > 0, "starts again and goes past the crossing")
    v = max((rows[k]["cav"][3] for k in after if rows[k]["cav"][1] > max(p[1] for p in walk) + 8), default=0)
    check(0 < v <= a.after_limit_kmh / 3.6 + 0.05, f"past the crossing at {v * 3.6:.1f} km/h (<= {a.after_limit_kmh})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario", choices=["urban-corner", "straight-road", "lab-crossing", "lab-crossing-no-v2x"])
    ap.add_argument("dir")
    ap.add_argument("--correction-s", type=float, default=6.0)
    ap.add_argument("--after-limit-kmh", type=float, default=7.0)
    a = ap.parse_args()
    try:
        rows, tracks, scene = load(a.dir)
    except (OSError, KeyError, ValueError) as e:
        print(f"check_scenario.py: {a.dir}: {e}", file=sys.stderr)
        return 2
    check = Checks()
    if a.scenario == "urban-corner":
        urban_corner(rows, tracks, scene, a, check)
    elif a.scenario == "straight-road":
        straight_road(rows, tracks, scene, a, check)
    else:
        lab_crossing(rows, tracks, scene, a, check, a.scenario == "lab-crossing")
    return 1 if check.failed else 0


if __name__ == "__main__":
    sys.exit(main())
