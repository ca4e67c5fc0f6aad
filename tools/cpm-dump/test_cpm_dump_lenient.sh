#!/usr/bin/env bash
# cpm-dump --lenient (issue 12): CPMs with out-of-range values printed whole, every violation
# listed with path, bit and rule; exit 1; re-encoding refused; truncation shown up to the stop.
# Usage: test_cpm_dump_lenient.sh CPM_DUMP RANDOM_CORPUS
set -u
dump=$1
corpus=$2
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

"$corpus" --version 2 --count 6 --seed 4 --violations 0.03 --out "$tmp/bad" >/dev/null
"$corpus" --version 2 --count 1 --seed 4 --out "$tmp/good" >/dev/null
bad=$tmp/bad/0000.uper
good=$tmp/good/0000.uper

check "without --lenient: exit 1" test "$(status "$dump" "$bad")" = 1
check "without --lenient: nothing printed" test -z "$("$dump" "$bad" 2>/dev/null)"
"$dump" --lenient "$bad" >"$tmp/l.json" 2>"$tmp/l.err"; rc=$?
check "--lenient: exit 1" test "$rc" = 1
check "--lenient: valid JSON with _violations, not stopped" python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
v = d["_violations"]
assert v and "_stopped" not in d and "payload" in d
assert all(x["path"] and isinstance(x["bit"], int) and x["rule"] and x["message"] for x in v)' "$tmp/l.json"
n=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["_violations"]))' "$tmp/l.json")
check "each violation on stderr with its bit" test "$(grep -c 'constraint-violation, bit [0-9]' "$tmp/l.err")" = "$n"
"$dump" --lenient --format text "$bad" >"$tmp/l.txt" 2>/dev/null
check "text: each violation marked inline" test "$(grep -c '<-- VIOLATION: ' "$tmp/l.txt")" = "$n"
check "text: the header says so" grep -q "read leniently: $n violation" "$tmp/l.txt"
check "--format hex refuses it: exit 1" test "$(status "$dump" --lenient --format hex "$bad")" = 1
check "--format hex writes nothing" test -z "$("$dump" --lenient --format hex "$bad" 2>/dev/null)"
check "--format uper refuses it" test -z "$("$dump" --lenient --format uper "$bad" 2>/dev/null)"
check "--format xer: usage error" test "$(status "$dump" --lenient --format xer "$bad")" = 2
for f in "$tmp"/bad/*.uper; do
  check "$(basename "$f"): exit 1 and whole" test "$("$dump" --lenient "$f" 2>/dev/null | python3 -c '
import json, sys; d = json.load(sys.stdin); print(int(bool(d["_violations"]) and "_stopped" not in d))')" = 1
done

# A valid CPM reads as without --lenient.
check "valid: exit 0" test "$(status "$dump" --lenient "$good")" = 0
check "valid: the same JER" test "$("$dump" --lenient "$good" 2>/dev/null)" = "$("$dump" "$good" 2>/dev/null)"
check "valid: hex re-encodes" test "$("$dump" --lenient --format hex "$good" 2>/dev/null)" = "$("$dump" --format hex "$good" 2>/dev/null)"

# Truncated: what was read, up to the stop.
head -c 30 "$good" >"$tmp/cut.uper"
"$dump" --lenient "$tmp/cut.uper" >"$tmp/cut.json" 2>"$tmp/cut.err"; rc=$?
check "truncated: exit 1" test "$rc" = 1
check "truncated: JSON with _stopped and the header read" python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["_stopped"]["path"] and isinstance(d["_stopped"]["bit"], int) and "header" in d' "$tmp/cut.json"
check "truncated: the stop on stderr" grep -q "reading stopped: error: .*\[truncated" "$tmp/cut.err"
"$dump" --lenient --format text "$tmp/cut.uper" >"$tmp/cut.txt" 2>/dev/null
check "truncated: text marks the stop last" test "$(grep -n '<--' "$tmp/cut.txt" | tail -1 | grep -c 'reading stopped here')" = 1

# A capture: one JER line per frame, each with its violations.
python3 "$(dirname "$0")/../test/user0_pcap.py" "$tmp/bad.pcap" "$tmp"/bad/*.uper
"$dump" --lenient "$tmp/bad.pcap" >"$tmp/cap.jsonl" 2>/dev/null; rc=$?
check "capture: exit 1" test "$rc" = 1
check "capture: every frame with its violations" python3 -c '
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert len(lines) == 6 and all(l["cpm"]["_violations"] and l["frame"] for l in lines)' "$tmp/cap.jsonl"

echo "cpm-dump --lenient: $pass passed, $fail failed"
[ "$fail" = 0 ]
