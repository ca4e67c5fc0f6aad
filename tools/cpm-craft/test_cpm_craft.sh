#!/usr/bin/env bash
# cpm-craft as a user runs it, with cpm-dump reading back what it made.
# Usage: test_cpm_craft.sh CPM_CRAFT CPM_DUMP INTEROP_DIR PHYSICAL_DOC
set -u
craft=$1 dump=$2 vectors=$3 doc=$4
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

# Other encoders' CPMs: JER from cpm-dump gives back the same bytes.
for f in "$vectors"/*.uper; do
  n=$(basename "$f")
  "$dump" --format jer "$f" 2>/dev/null | "$craft" --from jer - --format uper >"$tmp/out.uper" 2>/dev/null
  check "$n: jer -> uper is byte-identical" cmp -s "$f" "$tmp/out.uper"
done
v2=$vectors/tshark-checked-v2-vehicle.uper
"$dump" --format uper --cpm-containers-length with-extension-bit "$v2" >"$tmp/with.uper"
"$dump" --format jer "$tmp/with.uper" | "$craft" --from jer - --format uper --cpm-containers-length with-extension-bit >"$tmp/with2.uper"
check "v2 with-extension-bit form on request" cmp -s "$tmp/with.uper" "$tmp/with2.uper"

# JSON Lines -> hex (one line per CPM) and pcap; cpm-dump reads the pcap back.
for f in "$vectors"/erlang-*.uper "$vectors"/tshark-*.uper; do "$dump" --format jer "$f"; done >"$tmp/four.jsonl"
check "4 JSON lines -> 4 hex lines" test "$("$craft" --from jer "$tmp/four.jsonl" --format hex | wc -l)" = 4
"$craft" --from jer "$tmp/four.jsonl" --format pcap --output "$tmp/four.pcap"
check "pcap written" test -s "$tmp/four.pcap"
"$dump" --format hex "$tmp/four.pcap" >"$tmp/four.hex"
for f in "$vectors"/erlang-*.uper "$vectors"/tshark-*.uper; do tohex "$f"; echo; done >"$tmp/four.expected"
check "the pcap carries the same CPMs" cmp -s "$tmp/four.hex" "$tmp/four.expected"
"$dump" --format jer "$tmp/four.pcap" >"$tmp/four.cap.jsonl"
check "frames at 10 Hz when no time is given" grep -q '"frame":2,"time":"0.100000000"' "$tmp/four.cap.jsonl"
check "GN source from the station id" grep -q '"gnSource":"0.5.0.02:00:00:00:30:39"' "$tmp/four.cap.jsonl"
# cpm-dump's capture lines keep time and GN source through cpm-craft.
sed 's/"time":"0.100000000"/"time":"1700000000.123456789"/' "$tmp/four.cap.jsonl" >"$tmp/timed.jsonl"
"$craft" --from jer "$tmp/timed.jsonl" --format pcap --output "$tmp/timed.pcap"
"$dump" --format jer "$tmp/timed.pcap" >"$tmp/timed.out"
check "capture time and GN source survive dump -> craft -> dump" cmp -s "$tmp/timed.jsonl" "$tmp/timed.out"
check "uper of two CPMs is refused (exit 2)" test "$(status "$craft" --from jer "$tmp/four.jsonl" --format uper)" = 2

# Errors: exit 1, the line and field named, no output file, an existing file untouched.
plain=$vectors/vanetza_cpm_v1_plain.uper
"$dump" --format jer "$plain" 2>/dev/null >"$tmp/plain.jsonl"
echo "keep" >"$tmp/existing"
sed 's/"stationID":1337/"stationID":-1/' "$tmp/plain.jsonl" >"$tmp/bad.jsonl"
cat "$tmp/four.jsonl" "$tmp/bad.jsonl" >"$tmp/mixed.jsonl"
"$craft" --from jer "$tmp/mixed.jsonl" --format pcap --output "$tmp/existing" 2>"$tmp/err"; rc=$?
check "out-of-range value exits 1" test "$rc" = 1
check "the error names line and field" grep -q "line 5: error: header.stationID: value -1 outside (0..4294967295)" "$tmp/err"
check "a failed run leaves the existing output alone" test "$(cat "$tmp/existing")" = keep
check "and no temporary file behind" test "$(ls "$tmp" | grep -c 'existing.tmp')" = 0
printf '{"header": \n' >"$tmp/broken.jsonl"
"$craft" --from jer "$tmp/broken.jsonl" --format hex 2>"$tmp/err"; rc=$?
check "malformed JSON exits 1" test "$rc" = 1
check "malformed JSON names the line" grep -q "line 1: malformed JSON" "$tmp/err"
"$craft" --from jer "$tmp/plain.jsonl" --format uper --output "$tmp/p.uper" 2>"$tmp/err"; rc=$?
check "a semantic finding is encoded anyway (exit 0)" test "$rc" = 0
check "with the warning printed" grep -q "warning: header.messageID" "$tmp/err"
check "and the bytes are the original" cmp -s "$plain" "$tmp/p.uper"
"$craft" --from jer "$tmp/plain.jsonl" --format uper --strict --output "$tmp/s.uper" 2>/dev/null; rc=$?
check "--strict refuses it (exit 1)" test "$rc" = 1
check "--strict writes nothing" test ! -e "$tmp/s.uper"
check "--help exits 0" test "$(status "$craft" --help)" = 0
check "missing --from exits 2" test "$(status "$craft" "$tmp/plain.jsonl")" = 2
check "missing input file exits 2" test "$(status "$craft" --from jer "$tmp/none.json")" = 2

# physical: the documented examples become CPMs of both versions.
awk '/^```json/{n++; f=1; next} /^```/{f=0} f{print > ("'"$tmp"'/phys" n ".json")}' "$doc"
for n in 1 2; do
  "$craft" --from physical "$tmp/phys$n.json" --format uper --strict --output "$tmp/phys$n.uper"
  check "physical example $n encodes without warning" test -s "$tmp/phys$n.uper"
  check "physical example $n decodes strictly" test "$(status "$dump" --strict "$tmp/phys$n.uper")" = 0
done
check "example 1 is v1" grep -q '"protocolVersion":1' <("$dump" --format jer "$tmp/phys1.uper")
check "example 2 is v2" grep -q '"protocolVersion":2' <("$dump" --format jer "$tmp/phys2.uper")
sed 's/"version": 1,/"version": 1, "bogus": 3,/' "$tmp/phys1.json" >"$tmp/physbad.json"
"$craft" --from physical "$tmp/physbad.json" --format hex 2>"$tmp/err"; rc=$?
check "an unknown physical member exits 1" test "$rc" = 1
check "and is named" grep -q "bogus" "$tmp/err"
echo "$pass passed, $fail failed"
test "$fail" = 0
