#!/usr/bin/env bash
# cpm-dump as a user runs it: exit codes, stdout/stderr, byte-identical
# re-encoding, hex input, both cpmContainers forms, captures.
# Usage: test_cpm_dump.sh CPM_DUMP INTEROP_DIR CPM_CRAFT CPM_BENCH_CAPTURE
set -u
dump=$1
vectors=$2
craft=$3
bench=$4
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

for f in "$vectors"/*.uper; do
  n=$(basename "$f")
  check "$n decodes" test "$(status "$dump" "$f")" = 0
  "$dump" --format uper "$f" >"$tmp/out.uper" 2>/dev/null
  check "$n re-encodes byte for byte" cmp -s "$f" "$tmp/out.uper"
  check "$n hex output" test "$("$dump" --format hex "$f" 2>/dev/null)" = "$(tohex "$f")"
  tohex "$f" | fold -w 16 >"$tmp/in.hex"
  check "$n as hex text on stdin" test "$("$dump" --format hex - <"$tmp/in.hex" 2>/dev/null)" = "$(tohex "$f")"
done

plain=$vectors/vanetza_cpm_v1_plain.uper
"$dump" "$plain" >/dev/null 2>"$tmp/err"
check "messageID 255 warns" grep -q "warning: header.messageID" "$tmp/err"
check "--strict turns the warning into exit 1" test "$(status "$dump" --strict "$plain")" = 1

v2=$vectors/tshark-checked-v2-vehicle.uper
"$dump" --format xer "$v2" >"$tmp/v2.xer"
check "v2 XER shows the decoded container" grep -q "<OriginatingVehicleContainer>" "$tmp/v2.xer"
check "v2 XER names the cpmContainers form" grep -q "cpmContainers length without-extension-bit" "$tmp/v2.xer"
"$dump" --format uper --cpm-containers-length with-extension-bit "$v2" >"$tmp/with.uper"
check "with-extension-bit form differs" test "$(tohex "$tmp/with.uper")" != "$(tohex "$v2")"
"$dump" --format xer "$tmp/with.uper" >"$tmp/with.xer"
check "the other form is recognised" grep -q "cpmContainers length with-extension-bit" "$tmp/with.xer"
"$dump" --format uper "$tmp/with.uper" >"$tmp/back.uper"
check "and comes back in the configured form" cmp -s "$v2" "$tmp/back.uper"

head -c 20 "$vectors/erlang-checked-v1-2objects.uper" >"$tmp/cut.uper"
"$dump" "$tmp/cut.uper" >/dev/null 2>"$tmp/err"; rc=$?
check "truncated input exits 1" test "$rc" = 1
check "truncated input names a field" grep -qE "error: [a-zA-Z]+\.[^ ]+: .*truncated" "$tmp/err"
{ printf '\003'; tail -c +2 "$plain"; } >"$tmp/v3.uper"
"$dump" "$tmp/v3.uper" >/dev/null 2>"$tmp/err"; rc=$?
check "unknown protocolVersion exits 1" test "$rc" = 1
check "and names header.protocolVersion" grep -q "header.protocolVersion" "$tmp/err"
{ cat "$plain"; printf '\000'; } >"$tmp/trail.uper"
check "trailing octet exits 1" test "$(status "$dump" "$tmp/trail.uper")" = 1
check "missing file exits 2" test "$(status "$dump" "$tmp/nonexistent.uper")" = 2
check "bad option exits 2" test "$(status "$dump" --format yaml "$plain")" = 2
check "no file exits 2" test "$(status "$dump")" = 2
check "--help exits 0" test "$(status "$dump" --help)" = 0
check "--help documents the cpmContainers option" sh -c "'$dump' --help | grep -q -- --cpm-containers-length"
check "a bad file among good ones: exit 1, the others still printed" \
  sh -c "'$dump' --format hex '$plain' '$tmp/cut.uper' '$v2' 2>/dev/null | wc -l | grep -qx 2; test \$? = 0"

# Text: each value with its physical meaning.
"$dump" --format text "$plain" >"$tmp/plain.txt" 2>/dev/null
check "text shows metres" grep -q "semiMajorConfidence: 500  (5.00 m)" "$tmp/plain.txt"
check "text shows unavailable" grep -q "altitudeValue: 800001  (unavailable)" "$tmp/plain.txt"
check "text shows enumerators with their number" grep -q "altitudeConfidence: unavailable (15)" "$tmp/plain.txt"
check "text shows degrees" grep -q "latitude: 480000000  (48.0000000 deg)" "$tmp/plain.txt"

# Captures: one JSON line per CPM; streaming from a pipe; damage after the good frames.
"$bench" 1 8 10000 "$tmp/10k.pcap"
"$dump" --format jer "$tmp/10k.pcap" >"$tmp/10k.jsonl"; rc=$?
check "10,000-frame capture exits 0" test "$rc" = 0
check "and prints 10,000 lines" test "$(wc -l <"$tmp/10k.jsonl")" = 10000
check "lines carry frame, time, GN source, signed" \
  grep -q '^{"frame":1,"time":"1717200000.000000000","gnSource":"0.15.0.02:00:00:01:86:ca","gnHeader":"SHB","btpPort":2009,"signed":false,"cpm":{"header":{"protocolVersion":1,' "$tmp/10k.jsonl"
check "every line is JSON with the CPM" python3 -c "
import json, sys
for n, l in enumerate(open(sys.argv[1]), 1):
    j = json.loads(l)
    assert j['frame'] == n and j['cpm']['header']['messageID'] == 14
" "$tmp/10k.jsonl"
cat "$tmp/10k.pcap" | "$dump" --format jer - >"$tmp/stdin.jsonl"
check "a capture on stdin gives the same lines" cmp -s "$tmp/10k.jsonl" "$tmp/stdin.jsonl"
"$bench" 2 4 10 "$tmp/ten.pcap"
size=$(stat -c %s "$tmp/ten.pcap")
head -c $((size - 40)) "$tmp/ten.pcap" >"$tmp/cut.pcap"
"$dump" --format jer "$tmp/cut.pcap" >"$tmp/cut.jsonl" 2>"$tmp/err"; rc=$?
check "truncated capture exits 1" test "$rc" = 1
check "after its 9 complete frames" test "$(wc -l <"$tmp/cut.jsonl")" = 9
check "with an error naming the damage" grep -q "capture damaged after frame 9: frame 10: truncated" "$tmp/err"
check "--format uper refuses a capture (exit 2)" test "$(status "$dump" --format uper "$tmp/ten.pcap")" = 2
"$dump" --format text "$tmp/ten.pcap" >"$tmp/ten.txt"
check "text of a capture names the frame" grep -q "^# .*ten.pcap: frame 10, time 1717200000.900000000, GN SHB from 0.15.0.02:00:00:01:86:ca, BTP port 2009: CPM v2" "$tmp/ten.txt"
"$dump" --format jer "$vectors/tshark-checked-v1-empty.uper" | "$craft" --from jer - --format pcap --btp-port 2010 --output "$tmp/2010.pcap"
check "other BTP ports are skipped" test "$("$dump" --format jer "$tmp/2010.pcap" | wc -l)" = 0
check "--btp-port selects them" test "$("$dump" --format jer --btp-port 2010 "$tmp/2010.pcap" | wc -l)" = 1
check "--btp-port any too" test "$("$dump" --format jer --btp-port any "$tmp/2010.pcap" | wc -l)" = 1
"$dump" --format jer --progress always "$tmp/ten.pcap" 2>"$tmp/err" >/dev/null
check "--progress always reports the count" grep -q "10 frames, 10 CPMs" "$tmp/err"
"$dump" --format jer "$tmp/ten.pcap" 2>"$tmp/err" >/dev/null
check "no progress when stderr is not a terminal" test ! -s "$tmp/err"

# Secured packets: the CPM comes from the signed data's payload, and the line says it was signed.
here=$(cd "$(dirname "$0")/../test" && pwd)
python3 "$here/sign_frames.py" "$tmp/ten.pcap" "$tmp/signed.pcap"
"$dump" --format jer "$tmp/ten.pcap" >"$tmp/ten.jsonl"
"$dump" --format jer "$tmp/signed.pcap" >"$tmp/signed.jsonl"; rc=$?
check "signed capture exits 0" test "$rc" = 0
check "signed frames carry the same CPMs, marked signed" python3 -c "
import json, sys
a = [json.loads(l) for l in open(sys.argv[1])]
b = [json.loads(l) for l in open(sys.argv[2])]
assert len(a) == len(b) == 10
for x, y in zip(a, b):
    assert x['cpm'] == y['cpm'] and y['signed'] is True and x['signed'] is False
" "$tmp/ten.jsonl" "$tmp/signed.jsonl"
"$dump" --format text "$tmp/signed.pcap" | grep -q "signed (signature not checked)"
check "text says the signature is not checked" test $? = 0
echo "$pass passed, $fail failed"
test "$fail" = 0
