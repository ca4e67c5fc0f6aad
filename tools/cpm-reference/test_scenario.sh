#!/usr/bin/env bash
# cpm-reference scenario as a user runs it: the four bundled CAV scenarios, each judged from its
# trajectories.csv, cav_tracks.csv and scene.json alone (check_scenario.py) on several seeds, its
# capture judged by cpm-conform and decoded by cpm-dump; --list; the failure modes.
# Usage: test_scenario.sh CPM_REFERENCE CPM_CONFORM CPM_DUMP CHECK_SCENARIO_PY SCENARIOS_DIR
set -u
ref=$1 conform=$2 dump=$3 checker=$4 scenarios=$5
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"
fault_info='^cpm-reference scenario: '

run() {  # run NAME SCENARIO SEED [ARGS...]: one run into $tmp/NAME
  local name=$1 sc=$2 seed=$3; shift 3
  "$ref" scenario "$sc" --seed "$seed" --output "$tmp/$name" "$@" >"$tmp/$name.files" 2>"$tmp/$name.err"
  check "$name: exit 0" test $? = 0
  check "$name: the summary on stderr" grep -q "^cpm-reference scenario: $sc, seed $seed: " "$tmp/$name.err"
  check "$name: no temporary left" test -z "$(ls -A "$tmp/$name" | grep '^\.')"
  for f in trajectories.csv cav_tracks.csv scene.json metrics.json cpm.pcap; do
    check "$name: $f written and listed" test -s "$tmp/$name/$f" -a -n "$(grep "/$f\$" "$tmp/$name.files")"
  done
  check "$name: trajectories.csv header" test "$(head -1 "$tmp/$name/trajectories.csv")" = "t,actor,x,y,heading_deg,speed"
  check "$name: cav_tracks.csv header" \
    test "$(head -1 "$tmp/$name/cav_tracks.csv")" = "t,label,class,x,y,cov_xx,cov_xy,cov_yy"
  python3 "$checker" "$sc" "$tmp/$name" >"$tmp/$name.check" 2>&1
  check "$name: the scenario's checks, from the CSVs and scene.json ($(grep -c '^ok' "$tmp/$name.check") ok)" test $? = 0
  grep '^FAIL' "$tmp/$name.check" >&2
}

for sc in urban-corner straight-road lab-crossing lab-crossing-no-v2x; do
  run "$sc" "$sc" 0
  for f in fig-birdseye fig-speed; do check "$sc: $f.png drawn" test -s "$tmp/$sc/$f.png"; done
  "$conform" "$tmp/$sc/cpm.pcap" >"$tmp/$sc.conform" 2>&1
  check "$sc: cpm-conform exit 0 (no FAIL) on its capture" test $? = 0
  "$dump" --format jer "$tmp/$sc/cpm.pcap" >"$tmp/$sc.jer" 2>"$tmp/$sc.dump.err"
  check "$sc: cpm-dump decodes its capture (exit 0)" test $? = 0
  check "$sc: every CPM on the air is in the capture" test "$(wc -l <"$tmp/$sc.jer")" = \
    "$(python3 -c "import json;print(json.load(open('$tmp/$sc/metrics.json'))['v2x']['cpms_on_air'])")"
  # Another draw of every noise, the same outcome.
  for seed in 1 2; do run "$sc-$seed" "$sc" "$seed" --no-figures; done
done
check "a seed changes the noise" test "$(md5sum <"$tmp/straight-road/cav_tracks.csv")" != \
  "$(md5sum <"$tmp/straight-road-1/cav_tracks.csv")"
for sc in lab-crossing straight-road; do check "$sc: the cost map drawn" test -s "$tmp/$sc/fig-costmap.png"; done
check "lab-crossing-no-v2x: no CPM received" \
  python3 -c "import json,sys; m=json.load(open('$tmp/lab-crossing-no-v2x/metrics.json')); sys.exit(m['v2x']['enabled'])"
check "lab-crossing-no-v2x: the CAV tracks nothing" test "$(wc -l <"$tmp/lab-crossing-no-v2x/cav_tracks.csv")" = 1

"$ref" scenario --list >"$tmp/list" 2>"$tmp/list.err"
check "--list: exit 0" test $? = 0
check "--list: the four scenarios with their summaries" \
  test "$(cut -d' ' -f1 "$tmp/list" | tr '\n' ' ')" = "lab-crossing lab-crossing-no-v2x straight-road urban-corner "
check "--list: a scenario file by path runs too" "$ref" scenario "$scenarios/urban-corner.json" --no-figures \
  --output "$tmp/by-path"

# Failure modes: exit 2, one line naming the problem, nothing written.
fault "an unknown scenario name" "not bundled" "$ref" scenario nowhere --output "$tmp/bad-out"
check "an unknown scenario: no output directory made" test ! -e "$tmp/bad-out"
python3 - "$scenarios/lab-crossing.json" "$tmp/bad.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["map"] = sys.argv[1].replace(".json", ".osm")
d["cav"]["route"] = [101, 7]
json.dump(d, open(sys.argv[2], "w"))
PY
fault "a route through a lanelet the map does not have names the member" "cav.route[1]" \
  "$ref" scenario "$tmp/bad.json" --output "$tmp/bad-out"
printf '{"name": ' >"$tmp/truncated.json"
fault "a truncated scenario file" "not JSON" "$ref" scenario "$tmp/truncated.json" --output "$tmp/bad-out"
fault "a directory as the scenario" "cannot read" "$ref" scenario "$tmp/" --output "$tmp/bad-out"
fault "a missing scenario file" "cannot read" "$ref" scenario "$tmp/none.json" --output "$tmp/bad-out"
fault "no --output" "--output" "$ref" scenario lab-crossing
fault "no NAME" "NAME" "$ref" scenario --output "$tmp/bad-out"
printf 'keep me\n' >"$tmp/file"
fault "--output an existing file" "$tmp/file" "$ref" scenario lab-crossing --output "$tmp/file"
check "--output an existing file: untouched" test "$(cat "$tmp/file")" = "keep me"
fault "--output where no file may grow" "$tmp/limited" "${limit_fsize[@]}" \
  "$ref" scenario urban-corner --no-figures --output "$tmp/limited"
check "--output where no file may grow: no files left" test -z "$(ls -A "$tmp/limited" 2>/dev/null)"
fault "a gnuplot that is not there" "gnuplot" "$ref" scenario urban-corner --gnuplot /nonexistent/gnuplot \
  --output "$tmp/nognuplot"
check "a gnuplot that is not there: no files left" test -z "$(ls -A "$tmp/nognuplot" 2>/dev/null)"
fault "--seed not a number" "seed" "$ref" scenario lab-crossing --seed x --output "$tmp/bad-out"

echo "$pass passed, $fail failed"
test "$fail" = 0
