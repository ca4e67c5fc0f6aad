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
"$corpus" --version "$version" --count 60 --seed 11 --no-extension-values --cpm-message-id --out "$work/random" >/dev/null
"$bench" "$version" 128 1 "$work/128.pcap"
{
  for f in "${vectors[@]}" "$work"/random/*.uper; do "$dump" --format jer "$f"; done
  "$dump" --format jer "$work/128.pcap"
} >"$work/in.jsonl" 2>"$work/warnings.txt"  # random CPMs break semantic rules (warnings)
n=$(wc -l <"$work/in.jsonl")
expected=$(( ${#vectors[@]} + 60 + 1 ))
[ "$n" = "$expected" ] || { echo "agreement: cpm-dump printed $n lines, expected $expected"; exit 1; }
# v2: tshark 4.4 reads a few TS 103 324 V2.1.1 constructs differently (its CDD is TS 102 894-2
# V2.2.1, and it drops a SIZE constraint on a referenced type); wireshark_flaws.py takes them out
# (or replaces them) and says how many it changed. v1 goes to tshark as it is.
craft_in=$work/in.jsonl
if [ "$version" = 2 ]; then
  craft_in=$work/in-for-tshark44.jsonl
  python3 "$here/wireshark_flaws.py" "$work/in.jsonl" "$craft_in"
fi
"$craft" --from jer "$craft_in" --format pcap --output "$work/all.pcap" 2>>"$work/warnings.txt"
"$dump" --format jer "$work/all.pcap" >"$work/all.jsonl" 2>>"$work/warnings.txt"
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
python3 "$here/tshark_agree.py" --tshark "$tshark" --pcap "$work/all.pcap" --jer "$work/all.jsonl" --min-fields 1000
# The same frames as secured packets (TS 103 097 signed data): tshark and cpm-dump look inside alike.
python3 "$here/sign_frames.py" "$work/all.pcap" "$work/signed.pcap"
"$dump" --format jer "$work/signed.pcap" >"$work/signed.jsonl" 2>>"$work/warnings.txt"
python3 "$here/tshark_agree.py" --tshark "$tshark" --pcap "$work/signed.pcap" --jer "$work/signed.jsonl" --min-fields 1000
