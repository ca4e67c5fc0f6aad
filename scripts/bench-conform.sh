#!/usr/bin/env bash
# cpm-conform on one hour of 10 RSUs at 10 Hz (360,000 frames, CPM v2 and v1; docs/benchmarks.md).
# Wall time: best of RUNS runs on one core (cpm-conform is single-threaded); memory: the peak RSS
# (/usr/bin/time -v), also on a capture a tenth as long, to show it does not grow with the frames;
# the instruction count (callgrind, stable on a loaded machine) on 6 minutes.
# Also the heap allocations per frame of the judge (cpm-bench-capture-allocs; the decode's own are
# counted beside it).
# Usage: scripts/bench-conform.sh [BUILD_DIR] (a Release build; default build-release)
# JOBS: parallel build jobs (default: the number of cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-release}
runs=${RUNS:-3}
[ -f "$build/CMakeCache.txt" ] ||
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCPM_BUILD_TESTS=OFF -DCPM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"${JOBS:-$(nproc)}" --target cpm-conform cpm-bench-conform-capture cpm-bench-capture-allocs >/dev/null
conform=$build/tools/cpm-conform/cpm-conform
make=$build/tools/bench/cpm-bench-conform-capture
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
measure() {  # best wall time (s) and its peak RSS (KiB) over $runs runs
  local best="" rss=""
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %M" -o "$tmp/t" taskset -c 0 "$@" >/dev/null 2>"$tmp/err" || [ $? = 1 ] || { cat "$tmp/err" >&2; exit 1; }
    read -r s k <"$tmp/t"
    if [ -z "$best" ] || awk "BEGIN{exit !($s < $best)}"; then best=$s; rss=$k; fi
  done
  echo "$best $rss"
}
for v in 2 1; do
  "$make" $v 10 3600 "$tmp/hour.pcap" >/dev/null
  "$make" $v 10 360 "$tmp/six.pcap" >/dev/null
  frames=$("$conform" --format json "$tmp/hour.pcap" | python3 -c "import json,sys; print(json.load(sys.stdin)['capture']['cpm_frames'])")
  fails=$("$conform" "$tmp/hour.pcap" | grep -c ' FAIL ' || true)
  read -r s k < <(measure "$conform" "$tmp/hour.pcap")
  read -r s6 k6 < <(measure "$conform" "$tmp/six.pcap")
  ir=$(valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$conform" "$tmp/six.pcap" 2>&1 >/dev/null |
       sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
  echo "CPM v$v, 10 stations x 10 Hz x 1 h: $frames CPM frames, $(($(stat -c %s "$tmp/hour.pcap") / 1048576)) MiB, $fails FAIL lines"
  echo "  cpm-conform, 1 h:     ${s} s, $((k / 1024)) MiB peak RSS ($(awk "BEGIN{printf \"%.0f\", $frames / $s}") frames/s)"
  echo "  cpm-conform, 6 min:   ${s6} s, $((k6 / 1024)) MiB peak RSS; $ir instructions ($((ir / (frames / 10))) per frame)"
  "$build/tools/bench/cpm-bench-capture-allocs" "$tmp/six.pcap" | grep -E '^ +(decode|judge)' | sed 's/^ */  allocations per frame, /'
done
