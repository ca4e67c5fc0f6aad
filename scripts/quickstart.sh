#!/usr/bin/env bash
# First quick-start command: install the Debian packages, build, and decode the
# bundled example CPMs with cpm-dump, judge a generated RSU capture with cpm-conform, and run
# the paper's transformation study and the reference IRSU's car-park run with cpm-reference.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$here/build" -j"$(nproc)" --target cpm-dump cpm-craft cpm-conform cpm-bench-conform-capture cpm-reference
dump=$here/build/tools/cpm-dump/cpm-dump craft=$here/build/tools/cpm-craft/cpm-craft
examples=("$here"/examples/*.uper)
# One example as a readable tree with physical units, then all of them as JER lines...
"$dump" --format text "${examples[0]}"
"$dump" --format jer "${examples[@]}" >"$here/build/examples.jsonl"
# ...made into a capture of radio frames (Ethernet + GeoNetworking SHB + BTP-B) and read back.
"$craft" --from jer "$here/build/examples.jsonl" --format pcap --output "$here/build/examples.pcap"
"$dump" --format jer "$here/build/examples.pcap" | cut -c1-160
# 30 s of an RSU running the reference generation service at 10 Hz, judged by cpm-conform.
"$here/build/tools/bench/cpm-bench-conform-capture" 2 1 30 "$here/build/rsu-30s.pcap" >/dev/null
"$here/build/tools/cpm-conform/cpm-conform" "$here/build/rsu-30s.pcap"
# The paper's transformation study (test 1, V2I beside V2V) through real CPMs: ellipses.csv, summary.json, figures.
"$here/build/tools/cpm-reference/cpm-reference" transform-study --test 1 --case v2i --output "$here/build/transform-study" >/dev/null
# The reference IRSU on the paper's car-park test: lidar + cameras, detector, tracker, CPMs at 10 Hz.
"$here/build/tools/cpm-reference/cpm-reference" irsu --scenario "$here/reference/scene/scenarios/carpark-figure-eight.json" \
  --output "$here/build/irsu-carpark" >/dev/null
"$here/build/tools/cpm-conform/cpm-conform" "$here/build/irsu-carpark/cpm.pcap" >/dev/null
# The reference CAV stops before a crossing for a runner the IRSU's CPMs show it.
"$here/build/tools/cpm-reference/cpm-reference" scenario lab-crossing --output "$here/build/lab-crossing" >/dev/null
"$here/build/tools/cpm-conform/cpm-conform" "$here/build/lab-crossing/cpm.pcap" >/dev/null
echo "quickstart: ${#examples[@]} example CPMs decoded, written to build/examples.pcap (open it in Wireshark) and read back;"
echo "quickstart: build/rsu-30s.pcap judged by cpm-conform (exit 0: no FAIL)"
echo "quickstart: build/transform-study/ holds the transformation study (ellipses.csv, summary.json, fig-*.png)"
echo "quickstart: build/irsu-carpark/ holds the reference IRSU's run (cpm.pcap, passed by cpm-conform; tracks.csv, metrics.json, fig-*.png)"
echo "quickstart: build/lab-crossing/ holds the reference CAV's lab-crossing (trajectories.csv, cav_tracks.csv, metrics.json, fig-*.png)"
