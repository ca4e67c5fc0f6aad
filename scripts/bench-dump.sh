#!/usr/bin/env bash
# cpm-dump against tshark on the same capture (docs/benchmarks.md):
# 10,000 frames of CPM v1 with 8 perceived objects, Ethernet + GN SHB + BTP-B.
# Wall time is the best of RUNS runs, memory the peak RSS (/usr/bin/time -v);
# the instruction count of cpm-dump (callgrind) is the figure that does not
# depend on the machine's load. Also checks that memory stays flat on a
# capture ten times longer, and counts the heap allocations per frame of the capture path
# (cpm-bench-capture-allocs) and of the whole cpm-dump run (valgrind: 1,000 frames against 2,000).
# Usage: scripts/bench-dump.sh [BUILD_DIR] (a Release build; default build-release)
# JOBS: parallel build jobs when the programs are missing (default: the number of cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-release}
runs=${RUNS:-3}
jobs=${JOBS:-$(nproc)}
if [ ! -x "$build/tools/cpm-dump/cpm-dump" ] || [ ! -x "$build/tools/bench/cpm-bench-capture" ] ||
   [ ! -x "$build/tools/bench/cpm-bench-capture-allocs" ]; then
  [ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCPM_BUILD_TESTS=OFF >/dev/null
  cmake --build "$build" -j"$jobs" --target cpm-dump cpm-bench-capture cpm-bench-capture-allocs
fi
dump=$build/tools/cpm-dump/cpm-dump
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/tools/bench/cpm-bench-capture" 1 8 10000 "$tmp/10k.pcap"
"$build/tools/bench/cpm-bench-capture" 1 8 100000 "$tmp/100k.pcap"
"$build/tools/bench/cpm-bench-capture" 1 8 1000 "$tmp/1k.pcap"
"$build/tools/bench/cpm-bench-capture" 1 8 2000 "$tmp/2k.pcap"

# measure NAME COMMAND...: best wall time (s) and its peak RSS (KiB) over $runs runs
measure() {
  local best="" rss=""
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %M" -o "$tmp/t" "$@" >/dev/null 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
    read -r s k <"$tmp/t"
    if [ -z "$best" ] || awk "BEGIN{exit !($s < $best)}"; then best=$s; rss=$k; fi
  done
  echo "$best $rss"
}
lines=$("$dump" --format jer "$tmp/10k.pcap" | wc -l)
read -r dump_s dump_k < <(measure "$dump" --format jer "$tmp/10k.pcap")
read -r dump100_s dump100_k < <(measure "$dump" --format jer "$tmp/100k.pcap")
read -r tshark_s tshark_k < <(measure tshark -r "$tmp/10k.pcap" -T json)
ir=$(valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$dump" --format jer "$tmp/10k.pcap" 2>&1 >/dev/null |
     sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
echo "capture: 10,000 frames, CPM v1, 8 objects, $(stat -c %s "$tmp/10k.pcap") bytes; cpm-dump printed $lines lines"
echo "tshark $(tshark -v 2>/dev/null | head -1 | sed 's/.*(Wireshark) //;s/ .*//') -T json:           ${tshark_s} s, $((tshark_k / 1024)) MiB"
echo "cpm-dump --format jer:        ${dump_s} s, $((dump_k / 1024)) MiB, $ir instructions ($((ir / 10000)) per frame)"
echo "cpm-dump, 100,000 frames:     ${dump100_s} s, $((dump100_k / 1024)) MiB"
awk "BEGIN{printf \"speed-up: %.1fx\n\", $tshark_s / $dump_s}"
# allocations: by stage (the first 100 frames size the reused storage and are not counted), and
# cpm-dump's own total over 1,000 more frames
"$build/tools/bench/cpm-bench-capture-allocs" "$tmp/10k.pcap" | grep -v judge
heap() { valgrind --tool=memcheck "$dump" --format jer "$1" 2>&1 >/dev/null | sed -n 's/.*total heap usage: \([0-9,]*\) allocs.*/\1/p' | tr -d ,; }
a1=$(heap "$tmp/1k.pcap")
a2=$(heap "$tmp/2k.pcap")
echo "cpm-dump --format jer, heap allocations: $a1 (1,000 frames), $a2 (2,000 frames): $(awk "BEGIN{printf \"%.2f\", ($a2 - $a1) / 1000}") per frame"
