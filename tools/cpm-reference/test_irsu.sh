#!/usr/bin/env bash
# cpm-reference irsu as a user runs it: the paper's car-park test, its accuracy recomputed from
# truth.csv and tracks.csv (check_irsu.py), its capture judged by cpm-conform and decoded by
# cpm-dump frame for frame; the crossing and detection-range scenarios; the failure modes.
# Usage: test_irsu.sh CPM_REFERENCE CPM_CONFORM CPM_DUMP CHECK_IRSU_PY SCENARIOS_DIR
set -u
ref=$1 conform=$2 dump=$3 checker=$4 scenarios=$5
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

frames() {  # frames PCAP: the number of records of a classic pcap file
  python3 -c '
import struct, sys
d = open(sys.argv[1], "rb").read()
o, n = 24, 0
while o + 16 <= len(d):
    o += 16 + struct.unpack_from("<I", d, o + 8)[0]
    n += 1
print(n)' "$1"
}

run() {  # run NAME SCENARIO VERSION [ARGS...]: one run into $tmp/NAME
  local name=$1 sc=$2 v=$3; shift 3
  "$ref" irsu --scenario "$scenarios/$sc.json" --cpm-version "$v" --output "$tmp/$name" "$@" \
    >"$tmp/$name.files" 2>"$tmp/$name.err"
  check "$name: exit 0" test $? = 0
  check "$name: the summary on stderr" grep -q "position RMSE" "$tmp/$name.err"
  check "$name: no temporary left" test -z "$(ls -A "$tmp/$name" | grep '^\.')"
  for f in cpm.pcap truth.csv detections.csv tracks.csv metrics.json; do
    check "$name: $f written and listed" test -s "$tmp/$name/$f" -a -n "$(grep "/$f\$" "$tmp/$name.files")"
  done
  check "$name: truth.csv header" test "$(head -1 "$tmp/$name/truth.csv")" = "t,id,class,x,y"
  check "$name: tracks.csv header" test "$(head -1 "$tmp/$name/tracks.csv")" = "t,label,class,x,y,cov_xx,cov_xy,cov_yy"
  "$conform" "$tmp/$name/cpm.pcap" >"$tmp/$name.conform" 2>&1
  check "$name: cpm-conform exit 0 (no FAIL)" test $? = 0
  local n
  n=$(frames "$tmp/$name/cpm.pcap")
  "$dump" --format jer "$tmp/$name/cpm.pcap" >"$tmp/$name.jer" 2>"$tmp/$name.dump.err"
  check "$name: cpm-dump decodes it (exit 0)" test $? = 0
  check "$name: cpm-dump: one CPM per frame ($n)" test "$(wc -l <"$tmp/$name.jer")" = "$n"
  check "$name: every CPM sent is in the capture" test "$n" = "$(python3 -c "import json;print(json.load(open('$tmp/$name/metrics.json'))['cpms'])")"
  check "$name: CPM version $v on the wire" test "$(grep -c "\"protocolVersion\":$v" "$tmp/$name.jer")" = "$n"
}

# The paper's car-park test, both versions, with the figures for v2.
run fig8-v2 carpark-figure-eight 2
check "fig8-v2: RMSE below 0.4 m, recomputed from truth.csv and tracks.csv, agrees with metrics.json" \
  python3 "$checker" "$tmp/fig8-v2" --max-rmse 0.4 --metrics
for f in fig-camera fig-birdseye fig-error-vs-distance; do
  check "fig8-v2: $f.png drawn" test -s "$tmp/fig8-v2/$f.png"
  check "fig8-v2: $f.gp kept" test -s "$tmp/fig8-v2/$f.gp"
done
python3 - "$tmp/fig8-v2/metrics.json" <<'PY' >"$tmp/fig8.metrics" 2>&1
import json, sys
m = json.load(open(sys.argv[1]))
bands = [b for b in m["bands"] if b["samples"]]
assert bands and all(b["from_m"] >= 0 for b in bands), bands
assert all(b["samples"] - b["missed"] > 0 for b in bands if b["from_m"] >= 5 and b["to_m"] <= 22), bands
assert 0.5 < m["mean_nees"] < 5, m["mean_nees"]   # near 2 for a consistent covariance
assert m["missed"] <= 0.05 * m["samples"], (m["missed"], m["samples"])
print("ok")
PY
check "fig8-v2: metrics.json has the bands, a plausible NEES, few missed samples" grep -qx ok "$tmp/fig8.metrics"
run fig8-v1 carpark-figure-eight 1 --no-figures
check "fig8-v1: RMSE below 0.4 m" python3 "$checker" "$tmp/fig8-v1" --max-rmse 0.4
check "fig8-v1: --no-figures draws none" test -z "$(ls "$tmp/fig8-v1" | grep png)"

# Two pedestrians cross: their labels survive and the classes stay apart.
run crossing carpark-two-pedestrians-car 1 --no-figures
python3 - "$tmp/crossing/metrics.json" <<'PY' >"$tmp/crossing.metrics" 2>&1
import json, sys
m = json.load(open(sys.argv[1]))
peds = [u for u in m["road_users"] if u["class"] == "pedestrian"]
assert len(peds) == 2 and all(u["label_switches"] == 0 and len(u["labels"]) == 1 for u in peds), peds
assert peds[0]["labels"] != peds[1]["labels"], peds
car = [u for u in m["road_users"] if u["class"] == "car"][0]
assert car["tracked_steps"] > 0 and not set(car["labels"]) & set(peds[0]["labels"] + peds[1]["labels"]), car
print("ok")
PY
check "crossing: each pedestrian keeps one label of its own, the car is tracked as a car" grep -qx ok "$tmp/crossing.metrics"

# Detection range per class against the paper's (about 20 m and 40 m).
run range carpark-detection-range 2 --no-figures
python3 - "$tmp/range/metrics.json" <<'PY' >"$tmp/range.metrics" 2>&1
import json, sys
r = json.load(open(sys.argv[1]))["detection_range_m"]
assert 15 <= r["pedestrian"] <= 28, r
assert 32 <= r["car"] <= 55, r
print("ok")
PY
check "range: pedestrian first tracked at 15 .. 28 m, car at 32 .. 55 m" grep -qx ok "$tmp/range.metrics"

# Failure modes: exit 2, one line naming the problem, nothing written.
printf '{"name": "x", "duration_s": 5, "road_users": [{"name": "a", "kind": "truck", "size_m": [1, 1, 1], "trajectory": {"figure_eight": {"centre_m": [1, 0], "radius_m": 1, "speed_mps": 1}}}]}' >"$tmp/bad.json"
fault "a scenario with an unknown class names the member" "road_users[0].kind" \
  "$ref" irsu --scenario "$tmp/bad.json" --output "$tmp/bad-out"
check "a bad scenario: no output directory made" test ! -e "$tmp/bad-out"
printf '{"name": ' >"$tmp/truncated.json"
fault "a truncated scenario file" "scenario" "$ref" irsu --scenario "$tmp/truncated.json" --output "$tmp/bad-out"
fault "a directory as the scenario" "is a directory" "$ref" irsu --scenario "$tmp" --output "$tmp/bad-out"
fault "a missing scenario file" "No such file" "$ref" irsu --scenario "$tmp/none.json" --output "$tmp/bad-out"
: >"$tmp/empty.json"
fault "an empty scenario file" "empty.json" "$ref" irsu --scenario "$tmp/empty.json" --output "$tmp/bad-out"
printf 'keep me\n' >"$tmp/file"
fault "--output an existing file" "$tmp/file" "$ref" irsu --scenario "$scenarios/carpark-figure-eight.json" --output "$tmp/file"
check "--output an existing file: untouched" test "$(cat "$tmp/file")" = "keep me"
fault "--output where no file may grow" "$tmp/limited" "${limit_fsize[@]}" \
  "$ref" irsu --scenario "$scenarios/carpark-two-pedestrians-car.json" --no-figures --output "$tmp/limited"
check "--output where no file may grow: no files left" test -z "$(ls -A "$tmp/limited" 2>/dev/null)"
fault "a gnuplot that is not there" "gnuplot" "$ref" irsu --scenario "$scenarios/carpark-two-pedestrians-car.json" \
  --gnuplot /nonexistent/gnuplot --output "$tmp/nognuplot"
check "a gnuplot that is not there: no files left" test -z "$(ls -A "$tmp/nognuplot" 2>/dev/null)"
fault "--cpm-version 3" "cpm-version" "$ref" irsu --scenario "$scenarios/carpark-figure-eight.json" --cpm-version 3 --output "$tmp/v3"

echo "$pass passed, $fail failed"
test "$fail" = 0
