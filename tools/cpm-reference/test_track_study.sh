#!/usr/bin/env bash
# cpm-reference track-study as a user runs it: the Vo & Ma scenario for several seeds, OSPA
# recomputed independently from truth.csv and estimates.csv (check_ospa.py), the crossing
# scenario's labels, and the failure modes.
# Usage: test_track_study.sh CPM_REFERENCE CHECK_OSPA_PY
set -u
ref=$1 checker=$2
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

for seed in 1 2 3; do
  out=$tmp/vo-ma-$seed
  "$ref" track-study --scenario vo-ma-2006 --seed "$seed" --output "$out" >"$tmp/files.txt" 2>"$tmp/err.txt"
  check "seed $seed: exit 0" test $? = 0
  check "seed $seed: truth.csv header" test "$(head -1 "$out/truth.csv")" = "t,id,x,y"
  check "seed $seed: estimates.csv header" test "$(head -1 "$out/estimates.csv")" = "t,label,x,y"
  check "seed $seed: 100 scans" test "$(tail -n +2 "$out/truth.csv" | cut -d, -f1 | sort -u | wc -l)" = 100
  check "seed $seed: three true targets" test "$(tail -n +2 "$out/truth.csv" | cut -d, -f2 | sort -u | wc -l)" = 3
  check "seed $seed: the independent OSPA equals the tool's, step by step" \
    python3 "$checker" "$out" --compare "$out/ospa.csv"
  python3 "$checker" "$out" >"$tmp/ospa.txt"
  # docs/tracking.md: mean OSPA 16.9 .. 22.0 m over seeds 1..10; a broken filter is far above.
  check "seed $seed: mean OSPA below 30 m" \
    awk '{for (i = 1; i <= NF; ++i) if ($i == "OSPA") v = $(i + 1)} END {exit !(v > 0 && v < 30)}' "$tmp/ospa.txt"
  check "seed $seed: mean |cardinality error| below 0.5" \
    awk '{for (i = 1; i <= NF; ++i) if ($i == "error|") v = $(i + 1)} END {exit !(v >= 0 && v < 0.5)}' "$tmp/ospa.txt"
  check "seed $seed: stderr has the summary" grep -q "mean OSPA" "$tmp/err.txt"
  check "seed $seed: no temporary left" test -z "$(ls -A "$out" | grep '^\.')"
done
"$ref" track-study --scenario vo-ma-2006 --seed 1 --output "$tmp/again" 2>/dev/null >/dev/null
check "same seed, same files" cmp -s "$tmp/vo-ma-1/estimates.csv" "$tmp/again/estimates.csv"
"$ref" track-study --scenario vo-ma-2006 --seed 2 --output "$tmp/other" 2>/dev/null >/dev/null
check "another seed, other files" bash -c "! cmp -s '$tmp/vo-ma-1/truth.csv' '$tmp/other/truth.csv'"
# A wrong estimate set must move the independent OSPA (the checker can fail).
awk -F, 'BEGIN {OFS = ","} NR > 1 && $1 == "50" {$3 = $3 + 40} {print}' "$tmp/vo-ma-1/estimates.csv" >"$tmp/bad.csv"
mkdir -p "$tmp/bad" && cp "$tmp/vo-ma-1/truth.csv" "$tmp/bad/" && mv "$tmp/bad.csv" "$tmp/bad/estimates.csv"
check "checker: a moved estimate disagrees with ospa.csv" \
  test "$(status python3 "$checker" "$tmp/bad" --compare "$tmp/vo-ma-1/ospa.csv")" = 1

# Crossing: no label is ever given to both targets, and each keeps the label it had before the
# crossing. A label is a target's when the assignment of targets to estimates (within 20 m, least
# total distance) pairs them; while the two are within 30 m of each other which is which is not
# defined, so those steps are left out. (Over seeds 1..40, 37 pass; seeds 36 and 40 swap, seed 6
# hands one target a clutter track's label just before the crossing: docs/tracking.md.)
for seed in 1 2 3 4 5; do
  "$ref" track-study --scenario crossing --seed $seed --output "$tmp/cross$seed" 2>/dev/null >/dev/null
  check "crossing seed $seed: exit 0" test $? = 0
  check "crossing seed $seed: labels do not swap" python3 - "$tmp/cross$seed" <<'PY'
import csv, itertools, math, sys
from collections import defaultdict
d = sys.argv[1]
truth, est = defaultdict(dict), defaultdict(list)
for r in csv.DictReader(open(f"{d}/truth.csv")):
    truth[float(r["t"])][r["id"]] = (float(r["x"]), float(r["y"]))
for r in csv.DictReader(open(f"{d}/estimates.csv")):
    est[float(r["t"])].append((r["label"], (float(r["x"]), float(r["y"]))))
owners = defaultdict(set)         # label -> the truths it was assigned to
before, after = {}, {}            # truth -> its label just before / just after the crossing
crossed = False
for t in sorted(truth)[5:]:       # after the births have settled
    pts = truth[t]
    if len(pts) == 2 and math.dist(*pts.values()) < 30:
        crossed = True            # where they meet, which is which is not defined
        continue
    ids, cand = list(pts), est[t]
    best = None                   # the assignment of truths to estimates (within 20 m) of least total distance
    for perm in itertools.permutations(range(len(cand)), min(len(ids), len(cand))):
        pairs = [(i, cand[j]) for i, j in zip(ids, perm) if math.dist(pts[i], cand[j][1]) < 20]
        cost = sum(math.dist(pts[i], e[1]) for i, e in pairs) - 1000 * len(pairs)
        if best is None or cost < best[0]:
            best = (cost, pairs)
    for i, (label, _) in (best[1] if best else []):
        owners[label].add(i)
        if crossed:
            after.setdefault(i, label)
        else:
            before[i] = label
swapped = {l: sorted(o) for l, o in owners.items() if len(o) > 1}
print("before", before, "after", after, "labels on both targets", swapped)
sys.exit(0 if crossed and not swapped and len(before) == 2 and before == after else 1)
PY
done

# Failure modes.
check "unknown scenario: exit 2" test "$(status "$ref" track-study --scenario nope --output "$tmp/x")" = 2
check "unknown scenario: no output" test ! -e "$tmp/x"
check "--output missing: exit 2" test "$(status "$ref" track-study --scenario vo-ma-2006)" = 2
check "--help: exit 0" test "$(status "$ref" track-study --help)" = 0
touch "$tmp/file"
check "output under a file: exit 2" test "$(status "$ref" track-study --output "$tmp/file/sub")" = 2

echo "$pass passed, $fail failed"
test "$fail" = 0
