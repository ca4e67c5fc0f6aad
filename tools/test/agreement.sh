#!/usr/bin/env bash
# Wireshark agreement: CPMs made by other encoders (the interop vectors), random
# CPMs of the project's generator and a 128-object CPM go through
#   cpm-dump --format jer  ->  cpm-craft --from jer --format pcap  ->  tshark
# and tshark must show no malformed frame and, for every numeric field it
# shows, the value cpm-dump printed (tshark_agree.py).
# Usage: agreement.sh TSHARK VERSION CPM_DUMP CPM_CRAFT RANDOM_CORPUS BENCH_CAPTURE INTEROP_DIR WORK_DIR
# Exit 77 (skipped) when TSHARK is not there.
set -euo pipefail
tshark=$1 version=$2 dump=$3 craft=$4 corpus=$5 bench=$6 interop=$7 work=$8
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -x "$tshark" ]; then
  echo "agreement: $tshark not found; skipped (scripts/setup-tshark44.sh installs tshark 4.4 for v2)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
# Vectors of other encoders with messageID cpm(14) (tshark dissects no further otherwise).
if [ "$version" = 1 ]; then
  vectors=("$interop/erlang-checked-v1-2objects.uper" "$interop/tshark-checked-v1-empty.uper")
else
  vectors=("$interop/erlang-checked-v2-3containers.uper" "$interop/tshark-checked-v2-vehicle.uper")
fi
if [ "$version" = 1 ]; then
  "$corpus" --version 1 --count 60 --seed 11 --no-extension-values --cpm-message-id --out "$work/random" >/dev/null
  "$bench" 1 128 1 "$work/128.pcap"
  {
    for f in "${vectors[@]}" "$work"/random/*.uper; do "$dump" --format jer "$f"; done
    "$dump" --format jer "$work/128.pcap"
  } >"$work/in.jsonl" 2>"$work/warnings.txt"  # random CPMs break semantic rules (warnings)
else
  # v2 in the CDD 4.x dialect, the one tshark 4.4 reads (its CDD is TS 102 894-2 V2.2.1): random
  # CPMs with 4.x values, encoded in 4.x; the vectors (dialect-neutral) and the 128-object CPM
  # (CDD 3.1 bits) are read in their own dialect and written again in 4.x by cpm-craft.
  "$corpus" --version 2 --cdd 2.4.1 --count 60 --seed 11 --no-extension-values --cpm-message-id \
    --out "$work/random" >/dev/null
  "$bench" 2 128 1 "$work/128.pcap"
  {
    for f in "${vectors[@]}"; do "$dump" --format jer "$f"; done
    for f in "$work"/random/*.uper; do "$dump" --cdd 2.4.1 --format jer "$f"; done
    "$dump" --format jer "$work/128.pcap"
  } >"$work/in-any.jsonl" 2>"$work/warnings.txt"
  "$craft" --cdd 2.4.1 --from jer "$work/in-any.jsonl" --format pcap --output "$work/in4.pcap" 2>>"$work/warnings.txt"
  "$dump" --cdd 2.4.1 --format jer "$work/in4.pcap" >"$work/in.jsonl" 2>>"$work/warnings.txt"
  # Rewriting in 4.x changed none of the random CPMs (already 4.x), and every line is read as 4.x.
  python3 - "$work/in-any.jsonl" "$work/in.jsonl" ${#vectors[@]} <<'PY'
import json, sys
a = [json.loads(l) for l in open(sys.argv[1])]
b = [json.loads(l) for l in open(sys.argv[2])]
k = int(sys.argv[3])
assert len(a) == len(b), (len(a), len(b))
for i in range(k, len(a) - 1):
    assert a[i] == b[i]["cpm"], f"line {i + 1}: the 4.x rewrite changed a 4.x CPM"
assert all(x.get("cdd") == "4.x" for x in b), "a line not read in CDD 4.x"
PY
fi
n=$(wc -l <"$work/in.jsonl")
expected=$(( ${#vectors[@]} + 60 + 1 ))
[ "$n" = "$expected" ] || { echo "agreement: cpm-dump printed $n lines, expected $expected"; exit 1; }
# v2: tshark 4.4 misreads the vertex count of a PolygonalShape (asn2wrs ignores the SIZE(3..16,...)
# applied to SequenceOfCartesianPosition3d); wireshark_flaws.py replaces those shapes and says how
# many it changed. v1 goes to tshark as it is.
craft_in=$work/in.jsonl
if [ "$version" = 2 ]; then
  craft_in=$work/in-for-tshark44.jsonl
  python3 "$here/wireshark_flaws.py" "$work/in.jsonl" "$craft_in"
fi
# v2: the polygon flaw is still there (else wireshark_flaws.py's edit must go): a PerceptionRegion
# with n = 3..16 vertices, in 4.x, is shown with n-2 (asn2wrs reads the count with SIZE(1..16)).
if [ "$version" = 2 ]; then
  python3 - "$work/in.jsonl" "$work/polygons.jsonl" <<'PY'
import json, sys
base = json.loads(open(sys.argv[1]).readlines()[1])["cpm"]   # tshark-checked-v2-vehicle
with open(sys.argv[2], "w") as out:
    for n in range(3, 17):
        m = json.loads(json.dumps(base))
        region = {"measurementDeltaTime": 0, "perceptionRegionConfidence": 50, "shadowingApplies": False,
                  "perceptionRegionShape": {"polygonal": {"polygon": [
                      {"xCoordinate": 100 * (i + 1), "yCoordinate": -50 * (i + 1)} for i in range(n)]}}}
        m["payload"]["cpmContainers"].insert(1, {"containerId": 4, "containerData": [region]})
        out.write(json.dumps(m) + "\n")
PY
  "$craft" --cdd 2.4.1 --from jer "$work/polygons.jsonl" --format pcap --output "$work/polygons.pcap"
  shown=$(WIRESHARK_CONFIG_DIR=${WIRESHARK_CONFIG_DIR:-$work} "$tshark" -n -r "$work/polygons.pcap" \
            -T fields -e its.polygon 2>/dev/null | tr '\n' ' ')
  [ "$shown" = "1 2 3 4 5 6 7 8 9 10 11 12 13 14 " ] || {
    echo "agreement: tshark shows polygons of 3..16 vertices with counts '$shown', not n-2 as in 4.4.19:"
    echo "agreement: if it now reads them right, drop the polygon edit of wireshark_flaws.py"; exit 1; }
  echo "agreement: tshark still shows a polygon of n = 3..16 vertices with n-2 (wireshark_flaws.py)"
fi
# v2: the constructs CDD 3.1 and 4.x encode differently must be among the fields compared.
require=()
if [ "$version" = 2 ]; then
  for id in pedestrian motorcyclist animal bicyclistAndLightVruVehicle lowerTriangularCorrelationMatrices matrix "matrix[][]"; do
    require+=(--require "$id")
  done
fi
"$craft" --from jer "$craft_in" --format pcap --output "$work/all.pcap" 2>>"$work/warnings.txt"
dump_cdd=()
[ "$version" = 2 ] && dump_cdd=(--cdd 2.4.1)   # JER in 4.x names and value forms, as tshark 4.4 shows them
"$dump" "${dump_cdd[@]}" --format jer "$work/all.pcap" >"$work/all.jsonl" 2>>"$work/warnings.txt"
# The capture gives back exactly the messages that went in.
python3 - "$craft_in" "$work/all.jsonl" <<'PY'
import json, sys
a = [json.loads(l) for l in open(sys.argv[1])]
b = [json.loads(l) for l in open(sys.argv[2])]
a = [x if "header" in x else x["cpm"] for x in a]  # bare JER, or a capture line
assert len(a) == len(b), (len(a), len(b))
for i, (x, y) in enumerate(zip(a, b)):
    assert x == y["cpm"], f"frame {i + 1}: the capture holds another CPM"
print(f"agreement: {len(b)} CPMs through cpm-craft's pcap unchanged")
PY
python3 "$here/tshark_agree.py" --tshark "$tshark" --pcap "$work/all.pcap" --jer "$work/all.jsonl" --min-fields 1000 "${require[@]}"
# The same frames as secured packets (TS 103 097 signed data): tshark and cpm-dump look inside alike.
python3 "$here/sign_frames.py" "$work/all.pcap" "$work/signed.pcap"
"$dump" "${dump_cdd[@]}" --format jer "$work/signed.pcap" >"$work/signed.jsonl" 2>>"$work/warnings.txt"
python3 "$here/tshark_agree.py" --tshark "$tshark" --pcap "$work/signed.pcap" --jer "$work/signed.jsonl" --min-fields 1000 "${require[@]}"
