#!/usr/bin/env bash
# cpm-craft --from cpm --to-version: v1 <-> v2 translation as a user runs it. A capture gives a
# capture frame for frame (times, GeoNetworking and BTP bytes kept), a bare CPM a bare CPM; a field
# that would be lost gives exit 1 with its path and no output unless --lossy; bad usage exit 2.
# Usage: test_cpm_craft_translate.sh CPM_CRAFT CPM_DUMP EXAMPLES_DIR INTEROP_DIR
set -u
craft=$1 dump=$2 examples=$3 vectors=$4
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

v1=$examples/rsu_lidar_v1_8_objects.uper
v2=$examples/rsu_lidar_v2_8_objects.uper
t=643852800000  # the examples' TimestampIts (ms)

# A bare v1 CPM to v2 and back: the same values (the dump without its first line, the file name).
check "v1 -> v2: exit 0" test "$(status "$craft" --from cpm "$v1" --to-version 2 --timestamp-ms $t -o "$tmp/a2.uper")" = 0
check "v1 -> v2: a v2 CPM" grep -q "CPM v2" <("$dump" "$tmp/a2.uper" --format text)
check "v2 -> v1: exit 0" test "$(status "$craft" --from cpm "$tmp/a2.uper" --to-version 1 --timestamp-ms $t -o "$tmp/a1.uper")" = 0
"$dump" "$v1" --format text | tail -n +2 | grep -v "confidence: \|stationaryHorizontalOpeningAngleEnd" >"$tmp/v1.txt"
"$dump" "$tmp/a1.uper" --format text | tail -n +2 | grep -v "confidence: \|stationaryHorizontalOpeningAngleEnd" >"$tmp/a1.txt"
check "v1 -> v2 -> v1: the same values" cmp -s "$tmp/v1.txt" "$tmp/a1.txt"
# Hex in, hex out.
"$craft" --from cpm "$v1" --to-version 2 --timestamp-ms $t --format hex -o "$tmp/a2.hex"
check "hex out: the same CPM" test "$(tohex "$tmp/a2.uper")" = "$(tr -d '\n' <"$tmp/a2.hex")"
"$craft" --from cpm "$tmp/a2.hex" --to-version 1 --timestamp-ms $t -o "$tmp/h1.uper"
check "hex in: the same CPM" cmp -s "$tmp/a1.uper" "$tmp/h1.uper"

# A field v1 lacks: exit 1, its path on stderr, nothing written; --lossy writes it.
rc=$(status "$craft" --from cpm "$v2" --to-version 1 -o "$tmp/l1.uper")
"$craft" --from cpm "$v2" --to-version 1 -o "$tmp/l1.uper" 2>"$tmp/err"
check "v2 -> v1 losing fields: exit 1" test "$rc" = 1
check "v2 -> v1 losing fields: the path" grep -q "payload.managementContainer.referenceTime: dropped" "$tmp/err"
check "v2 -> v1 losing fields: the subprofile" grep -q "perceivedObjects\[3\].classification\[0\]: dropped: class.vru/pedestrian/ordinary-pedestrian" "$tmp/err"
check "v2 -> v1 losing fields: nothing written" test ! -e "$tmp/l1.uper"
check "v2 -> v1 losing fields: no temporaries" no_temporaries "$tmp"
check "--lossy: exit 0" test "$(status "$craft" --from cpm "$v2" --to-version 1 --lossy -o "$tmp/l1.uper")" = 0
check "--lossy: a v1 CPM" grep -q "CPM v1" <("$dump" "$tmp/l1.uper" --format text)
"$craft" --from cpm "$v2" --to-version 1 --lossy -o "$tmp/l1.uper" 2>"$tmp/err"
check "--lossy: the losses still reported" grep -q "referenceTime: dropped: .*(--lossy)" "$tmp/err"

# v1 carries its time mod 65.536 s only: v1 -> v2 of a bare CPM needs the time.
rc=$(status "$craft" --from cpm "$v1" --to-version 2 -o "$tmp/n2.uper")
"$craft" --from cpm "$v1" --to-version 2 -o "$tmp/n2.uper" 2>"$tmp/err"
check "v1 -> v2 without a time: exit 1" test "$rc" = 1
check "v1 -> v2 without a time: names the field and the option" grep -q "cpm.generationDeltaTime.*--timestamp-ms" "$tmp/err"
check "v1 -> v2 without a time: one line" test "$(wc -l <"$tmp/err")" = 1

# Another encoder's v1 CPM (a vehicle's: its objects are rotated into East/North, its speed has no
# v2 field): exit 1 naming the speed; --lossy gives a v2 CPM that decodes.
ov=$vectors/erlang-checked-v1-2objects.uper
"$craft" --from cpm "$ov" --to-version 2 --timestamp-ms $t -o "$tmp/o2.uper" 2>"$tmp/err"
check "interop v1 vehicle: the speed reported" grep -q "originatingVehicleContainer.speed.speedValue: dropped" "$tmp/err"
check "interop v1 vehicle --lossy" test "$(status "$craft" --from cpm "$ov" --to-version 2 --timestamp-ms $t --lossy -o "$tmp/o2.uper")" = 0
check "interop v1 vehicle --lossy: decodes" test "$(status "$dump" "$tmp/o2.uper")" = 0
# Its circular sensor area (not radial) becomes a v2 circular shape and comes back the same.
check "interop v1 vehicle: the circular area as a v2 shape" grep -q "perceptionRegionShape: circular" <("$dump" "$tmp/o2.uper" --format text)
check "interop v1 vehicle: no sensor field lost" test -z "$(grep sensorInformationContainer "$tmp/err")"
"$craft" --from cpm "$tmp/o2.uper" --to-version 1 --lossy -o "$tmp/o1.uper" 2>/dev/null
sensors() { "$dump" "$1" --format text | sed -n '/sensorInformationContainer/,/perceivedObjectContainer/p'; }
check "interop v1 vehicle -> v2 -> v1: the same sensors" cmp -s <(sensors "$ov") <(sensors "$tmp/o1.uper")

# A capture: frame for frame, with the frames' times, GN source and BTP port kept.
"$dump" "$v1" --format jer >"$tmp/one.json"
python3 - "$tmp/one.json" "$tmp/three.jsonl" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
with open(sys.argv[2], "w") as f:
    for k in range(3):
        f.write(json.dumps({"time": "1700000000.%d00000000" % (k + 1), "cpm": j, "gnSource": "0.15.0.02:00:00:01:86:a2"}) + "\n")
EOF
"$craft" --from jer "$tmp/three.jsonl" --format pcap -o "$tmp/three.pcap"
check "capture v1 -> v2: exit 0" test "$(status "$craft" --from cpm "$tmp/three.pcap" --to-version 2 -o "$tmp/three2.pcap")" = 0
"$dump" "$tmp/three.pcap" --format text | grep "^# " | sed 's/: CPM v.*//' >"$tmp/h1.txt"
"$dump" "$tmp/three2.pcap" --format text | grep "^# " | sed 's/: CPM v.*//' | sed "s|three2|three|" >"$tmp/h2.txt"
check "capture: the same frames, times, GN source and port" cmp -s "$tmp/h1.txt" "$tmp/h2.txt"
check "capture: 3 frames" test "$(wc -l <"$tmp/h2.txt")" = 3
check "capture: v2 CPMs" test "$("$dump" "$tmp/three2.pcap" --format text | grep -c "^# .*CPM v2")" = 3
# Every byte before the CPM is kept except the GN payload length (Ethernet 14 + basic 4 + common 8 + SHB 28 + BTP 4).
python3 - "$tmp/three.pcap" "$tmp/three2.pcap" <<'EOF' >"$tmp/bytes"
import struct, sys
def frames(p):
    d = open(p, "rb").read(); i = 24; out = []
    while i < len(d):
        ts, tu, cap, orig = struct.unpack("<IIII", d[i:i+16]); out.append((ts, tu, d[i+16:i+16+cap])); i += 16 + cap
    return out
a, b = frames(sys.argv[1]), frames(sys.argv[2])
same = len(a) == len(b) and all(x[0] == y[0] and x[1] == y[1] and x[2][:22] == y[2][:22] and x[2][24:58] == y[2][24:58]
                                for x, y in zip(a, b))
print("same" if same else "differ")
EOF
check "capture: the frames' bytes before the CPM kept" grep -q "^same$" "$tmp/bytes"
check "capture v2 -> v1: exit 0" test "$(status "$craft" --from cpm "$tmp/three2.pcap" --to-version 1 -o "$tmp/three1.pcap")" = 0
"$dump" "$tmp/three1.pcap" --format text | grep -v "^# \|confidence: \|stationaryHorizontalOpeningAngleEnd" >"$tmp/c1.txt"
"$dump" "$tmp/three.pcap" --format text | grep -v "^# \|confidence: \|stationaryHorizontalOpeningAngleEnd" >"$tmp/c0.txt"
check "capture v1 -> v2 -> v1: the same CPMs" cmp -s "$tmp/c0.txt" "$tmp/c1.txt"
check "capture: --format uper refused" test "$(status "$craft" --from cpm "$tmp/three.pcap" --to-version 2 --format uper -o "$tmp/x")" = 2

# Usage.
fault "--from cpm without --to-version" "--to-version" "$craft" --from cpm "$v1"
fault "--to-version with --from jer" "--from cpm" "$craft" --from jer "$tmp/one.json" --to-version 2
check "--to-version 3: exit 2" test "$(status "$craft" --from cpm "$v1" --to-version 3)" = 2
cp "$v1" "$tmp/v1.uper"  # fault() refuses messages that name the source tree
fault "--format pcap for a bare CPM" "a capture" "$craft" --from cpm "$tmp/v1.uper" --to-version 2 --timestamp-ms $t --format pcap -o "$tmp/p.pcap"
mkdir "$tmp/dir"
fault "input a directory" "$tmp/dir: is a directory" "$craft" --from cpm "$tmp/dir" --to-version 2
fault "output /dev/full" "No space left" "$craft" --from cpm "$v1" --to-version 2 --timestamp-ms $t --format hex -o /dev/full
: >"$tmp/empty"
check "empty input: exit 1" test "$(status "$craft" --from cpm "$tmp/empty" --to-version 2)" = 1
printf 'not a cpm at all' >"$tmp/junk"
check "junk input: exit 1" test "$(status "$craft" --from cpm "$tmp/junk" --to-version 2 --timestamp-ms $t --format hex)" = 1

echo "cpm-craft translate: $pass passed, $fail failed"
test "$fail" = 0
