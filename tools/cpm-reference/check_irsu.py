#!/usr/bin/env python3
"""Independent accuracy check of a `cpm-reference irsu` run, from truth.csv and tracks.csv alone.

The paper's car-park comparison: the ground truth at 1 Hz (the rows of truth.csv at whole seconds)
against the nearest track of the same time step. Prints the position RMSE over the samples that
have a track at all. Exit 0 when the RMSE is below --max-rmse (and, with --metrics, within 5 cm
of metrics.json, which adds RTK noise and a 1.5 m gate), 1 when not, 2 on bad input.
"""
import argparse
import csv
import json
import math
import sys
from collections import defaultdict


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--max-rmse", type=float, default=0.4)
    ap.add_argument("--metrics", action="store_true", help="compare with DIR/metrics.json")
    a = ap.parse_args()
    try:
        with open(f"{a.dir}/truth.csv", newline="") as f:
            truth = list(csv.DictReader(f))
        with open(f"{a.dir}/tracks.csv", newline="") as f:
            tracks = defaultdict(list)
            for r in csv.DictReader(f):
                tracks[round(float(r["t"]) * 10)].append((float(r["x"]), float(r["y"])))
    except (OSError, KeyError, ValueError) as e:
        print(f"check_irsu: {e}", file=sys.stderr)
        return 2
    se, n, without = 0.0, 0, 0
    for r in truth:
        t = float(r["t"])
        if abs(t - round(t)) > 1e-6:
            continue
        x, y = float(r["x"]), float(r["y"])
        cands = tracks.get(round(t * 10), [])
        if not cands:
            without += 1
            continue
        d = min(math.hypot(tx - x, ty - y) for tx, ty in cands)
        se += d * d
        n += 1
    if n == 0:
        print("check_irsu: no sample has a track", file=sys.stderr)
        return 1
    rmse = math.sqrt(se / n)
    print(f"position RMSE {rmse:.4f} m over {n} samples ({without} without a track)")
    ok = rmse < a.max_rmse
    if not ok:
        print(f"check_irsu: RMSE {rmse:.4f} m is not below {a.max_rmse} m", file=sys.stderr)
    if a.metrics:
        with open(f"{a.dir}/metrics.json") as f:
            m = json.load(f)
        if abs(m["position_rmse_m"] - rmse) > 0.05:
            print(f"check_irsu: metrics.json says {m['position_rmse_m']:.4f} m", file=sys.stderr)
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
