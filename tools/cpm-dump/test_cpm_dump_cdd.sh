#!/usr/bin/env bash
# The two CDD dialects of CPM v2 at the command line (issue 12): what cpm-dump reports and
# refuses, and what cpm-craft writes, for CPMs whose dialect-dependent fields decide.
# Usage: test_cpm_dump_cdd.sh CPM_DUMP CPM_CRAFT
set -u
dump=$1
craft=$2
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

# One v2 CPM with one perceived object of the given classification (JER, the form of either dialect).
cpm() {
  printf '{"header":{"protocolVersion":2,"messageId":14,"stationId":4242},"payload":{"managementContainer":{"referenceTime":600000000000,"referencePosition":{"latitude":481234567,"longitude":115678901,"positionConfidenceEllipse":{"semiMajorConfidence":100,"semiMinorConfidence":50,"semiMajorOrientation":900},"altitude":{"altitudeValue":50000,"altitudeConfidence":"alt-001-00"}}},"cpmContainers":[{"containerId":5,"containerData":{"numberOfPerceivedObjects":1,"perceivedObjects":[{"objectId":7,"measurementDeltaTime":-20,"position":{"xCoordinate":{"value":1234,"confidence":10},"yCoordinate":{"value":-5678,"confidence":20}},"classification":[{"objectClass":{"vruSubClass":%s},"confidence":%s}]}]}}]}}\n' "$1" "$2"
}

# A 4.x pedestrian (the numeric form is 4.x's): cpm-craft's auto dialect follows the JER.
cpm '{"pedestrian":1}' 100 >"$tmp/ped.json"
"$craft" --from jer "$tmp/ped.json" --output "$tmp/ped.uper"
check "cpm-craft writes a 4.x pedestrian in 4.x (auto)" test "$("$craft" --from jer "$tmp/ped.json" --cdd 2.4.1 --format hex)" = "$(tohex "$tmp/ped.uper")"
"$dump" --format text "$tmp/ped.uper" >"$tmp/ped.txt" 2>"$tmp/err"
check "cpm-dump reads it as 4.x" grep -q "CDD 4.x" "$tmp/ped.txt"
check "without a warning" test ! -s "$tmp/err"
check "JER in 4.x form" grep -q '"pedestrian":1' <("$dump" "$tmp/ped.uper")
"$dump" --format uper "$tmp/ped.uper" >"$tmp/ped.back"
check "re-encodes byte for byte (in 4.x)" cmp -s "$tmp/ped.uper" "$tmp/ped.back"
"$dump" --cdd 2.1.1 "$tmp/ped.uper" >/dev/null 2>"$tmp/err"; rc=$?
check "--cdd 2.1.1 refuses it with exit 1" test "$rc" = 1
check "naming the field" grep -q "perceivedObjects\[0\].classification\[0\]" "$tmp/err"

# The same pedestrian named as CDD 3.1 does: written in 3.1, read as 3.1.
cpm '{"pedestrian":"ordinary-pedestrian"}' 100 >"$tmp/ped3.json"
"$craft" --from jer "$tmp/ped3.json" --output "$tmp/ped3.uper"
check "3.1 and 4.x bytes differ" test "$(tohex "$tmp/ped3.uper")" != "$(tohex "$tmp/ped.uper")"
check "the 3.1 pedestrian in 3.1 names" grep -q '"pedestrian":"ordinary-pedestrian"' <("$dump" --cdd 2.1.1 "$tmp/ped3.uper" 2>/dev/null)
check "cpm-craft --cdd 2.4.1 writes the 3.1-named JER in 4.x" test "$("$craft" --from jer "$tmp/ped3.json" --cdd 2.4.1 --format hex)" = "$(tohex "$tmp/ped.uper")"

# A 4.x motorcycle with confidence 101 decodes completely in 3.1 too, as a moped with confidence 51.
cpm '{"motorcyclist":2}' 101 >"$tmp/moto.json"
"$craft" --from jer "$tmp/moto.json" --output "$tmp/moto.uper"
"$dump" "$tmp/moto.uper" >"$tmp/moto.jer" 2>"$tmp/err"; rc=$?
check "ambiguous: exit 0 with a warning" test "$rc" = 0
check "the warning names the field" grep -q "classification\[0\].objectClass.vruSubClass.motorcyclist: .*ambiguous-dialect" "$tmp/err"
check "and both readings" grep -q "reads moped.*reads 2 (motorcycle)" "$tmp/err"
check "one warning line" test "$(wc -l <"$tmp/err")" = 1
check "--strict makes it exit 1" test "$(status "$dump" --strict "$tmp/moto.uper")" = 1
"$dump" --cdd 2.4.1 --strict "$tmp/moto.uper" >"$tmp/moto4.jer" 2>"$tmp/err"; rc=$?
check "--cdd 2.4.1 reads it without a warning" test "$rc" = 0 -a ! -s "$tmp/err"
check "as the motorcycle with confidence 101" grep -q '"motorcyclist":2}},"confidence":101' "$tmp/moto4.jer"
"$dump" --cdd 2.4.1 --format uper "$tmp/moto.uper" >"$tmp/moto.back"
check "and re-encodes it byte for byte" cmp -s "$tmp/moto.uper" "$tmp/moto.back"

# The mirror case: a 3.1 moped with confidence 50 reads in 4.x as a motorcycle with confidence 99.
cpm '{"motorcyclist":"moped"}' 50 >"$tmp/moped.json"
"$craft" --from jer "$tmp/moped.json" --output "$tmp/moped.uper"
"$dump" "$tmp/moped.uper" >/dev/null 2>"$tmp/err"
check "the 3.1 mirror is ambiguous too" grep -q "ambiguous-dialect" "$tmp/err"
check "--cdd 2.1.1 reads the 3.1 one without a warning" test "$(status "$dump" --strict --cdd 2.1.1 "$tmp/moped.uper")" = 0

# A code only 4.x has, asked for in 3.1: an error naming the field, nothing written.
cpm '{"bicyclistAndLightVruVehicle":"roadbike"}' 80 >"$tmp/road.json"
"$craft" --from jer "$tmp/road.json" --cdd 2.1.1 --output "$tmp/road.uper" 2>"$tmp/err"; rc=$?
check "cpm-craft --cdd 2.1.1 refuses roadbike (exit 1)" test "$rc" = 1
check "naming the field" grep -q "vruSubClass.bicyclistAndLightVruVehicle: value 9 (roadbike) exists only in CDD 4.x" "$tmp/err"
check "and writes nothing" test ! -e "$tmp/road.uper"

# Captures: every JER line carries the dialect; cpm-craft rebuilds the capture in it.
cat "$tmp/ped.json" "$tmp/ped3.json" >"$tmp/two.jsonl"
"$craft" --from jer "$tmp/two.jsonl" --cdd 2.4.1 --format pcap --output "$tmp/two.pcap"
"$dump" "$tmp/two.pcap" >"$tmp/two.jsonl.out" 2>/dev/null
check "capture lines say \"cdd\":\"4.x\"" test "$(grep -c '"cdd":"4.x"' "$tmp/two.jsonl.out")" = 2
"$craft" --from jer "$tmp/two.jsonl.out" --format pcap --output "$tmp/again.pcap"
check "cpm-dump | cpm-craft keeps the dialect" test "$("$dump" --format hex "$tmp/again.pcap")" = "$("$dump" --format hex "$tmp/two.pcap")"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
