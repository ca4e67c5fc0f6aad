#!/usr/bin/env python3
"""Independent check of an ellipses.csv of `cpm-reference transform-study`.

For chosen rows, a Monte Carlo of the row's own inputs (the three poses' means and
standard deviations, as the CSV states them) is compared with the row's result:
the receiver-frame mean within 2 cm plus four Monte Carlo standard errors per
axis, each covariance axis (square root of an eigenvalue) within 5 %. Pure
Python, sharing nothing with the C++ implementation.

Rows: every sigma setting at the first, middle and last time for the nearest,
a middle and the farthest object, plus --random others. Exit 0 when every row
agrees, 1 otherwise, 2 on bad input.
"""
import argparse
import csv
import math
import random
import sys

COLUMNS = ("test,case,t_s,object,px,py,sx,sy,stheta_deg,rx,ry,rtheta_deg,sigma_p_pos,sigma_p_heading_deg,"
           "sigma_s_pos,sigma_s_heading_deg,sigma_r_pos,sigma_r_heading_deg,mean_x,mean_y,cov_xx,cov_xy,cov_yy").split(",")


def monte_carlo(row, n, rng):
    d = math.radians
    xr, yr, tr = row["rx"], row["ry"], d(row["rtheta_deg"])
    xs, ys, ts = row["sx"], row["sy"], d(row["stheta_deg"])
    xo, yo = row["px"], row["py"]
    sr, srh = row["sigma_r_pos"], d(row["sigma_r_heading_deg"])
    ss, ssh = row["sigma_s_pos"], d(row["sigma_s_heading_deg"])
    sp = row["sigma_p_pos"]
    g = rng.gauss
    sum_x = sum_y = sum_xx = sum_xy = sum_yy = 0.0
    for _ in range(n):
        a, b, c = xr + g(0, sr), yr + g(0, sr), tr + g(0, srh)
        e, f, h = xs + g(0, ss), ys + g(0, ss), ts + g(0, ssh)
        u, v = xo + g(0, sp), yo + g(0, sp)
        # object in the sensing frame -> global -> receiver frame
        gx = e + math.cos(h) * u - math.sin(h) * v
        gy = f + math.sin(h) * u + math.cos(h) * v
        dx, dy = gx - a, gy - b
        x = math.cos(c) * dx + math.sin(c) * dy
        y = -math.sin(c) * dx + math.cos(c) * dy
        sum_x += x
        sum_y += y
        sum_xx += x * x
        sum_xy += x * y
        sum_yy += y * y
    mx, my = sum_x / n, sum_y / n
    k = n / (n - 1)
    return mx, my, (sum_xx / n - mx * mx) * k, (sum_xy / n - mx * my) * k, (sum_yy / n - my * my) * k


def axes(cxx, cxy, cyy):
    m, r = (cxx + cyy) / 2, math.hypot((cxx - cyy) / 2, cxy)
    return math.sqrt(max(0.0, m + r)), math.sqrt(max(0.0, m - r))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--samples", type=int, default=20000)
    ap.add_argument("--random", type=int, default=15, help="rows drawn at random besides the fixed ones")
    ap.add_argument("--seed", type=int, default=7)
    a = ap.parse_args()
    try:
        with open(a.csv, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != COLUMNS:
                print(f"check_ellipses: {a.csv}: columns {reader.fieldnames} are not {COLUMNS}", file=sys.stderr)
                return 2
            rows = [{k: (v if k == "case" else float(v)) for k, v in r.items()} for r in reader]
    except (OSError, ValueError) as e:
        print(f"check_ellipses: {a.csv}: {e}", file=sys.stderr)
        return 2
    if not rows:
        print(f"check_ellipses: {a.csv}: no rows", file=sys.stderr)
        return 2
    times = sorted({r["t_s"] for r in rows})
    chosen_t = {times[0], times[len(times) // 2], times[-1]}
    objects = sorted({r["object"] for r in rows})
    chosen_o = {objects[0], objects[len(objects) // 2], objects[-1]}
    rng = random.Random(a.seed)
    picked = [r for r in rows if r["t_s"] in chosen_t and r["object"] in chosen_o]
    picked += rng.sample(rows, min(a.random, len(rows)))
    worst_mean = worst_axis = 0.0
    failures = 0
    for r in picked:
        mx, my, cxx, cxy, cyy = monte_carlo(r, a.samples, rng)
        tol_x = 0.02 + 4 * math.sqrt(cxx / a.samples)
        tol_y = 0.02 + 4 * math.sqrt(cyy / a.samples)
        ex, ey = abs(r["mean_x"] - mx), abs(r["mean_y"] - my)
        big, small = axes(r["cov_xx"], r["cov_xy"], r["cov_yy"])
        mbig, msmall = axes(cxx, cxy, cyy)
        eb, es = abs(big / mbig - 1), abs(small / msmall - 1)
        worst_mean = max(worst_mean, ex / tol_x, ey / tol_y)
        worst_axis = max(worst_axis, eb, es)
        if ex > tol_x or ey > tol_y or eb > 0.05 or es > 0.05:
            failures += 1
            print(f"DISAGREE t={r['t_s']} object={int(r['object'])} sigma_r=({r['sigma_r_pos']}, {r['sigma_r_heading_deg']}): "
                  f"mean ({r['mean_x']:.4f}, {r['mean_y']:.4f}) vs MC ({mx:.4f}, {my:.4f}) tol ({tol_x:.4f}, {tol_y:.4f}); "
                  f"axes ({big:.4f}, {small:.4f}) vs MC ({mbig:.4f}, {msmall:.4f})")
    print(f"check_ellipses: {a.csv}: {len(picked)} rows, {a.samples} samples each: {failures} disagree; "
          f"worst mean error {worst_mean:.2f} of its tolerance, worst axis error {100 * worst_axis:.2f} %")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
