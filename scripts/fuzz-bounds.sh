#!/usr/bin/env bash
# The resource bounds of docs/fuzzing.md, measured over every input we have for each target: the
# seed corpus, the regressions and the working corpus the fuzz runs grew (BUILD_FUZZ/fuzz-corpus).
#  1. the ordinary build's replay with --measure (glibc malloc counted, no sanitizer overhead):
#     the peak heap of one input, its largest single allocation and its CPU time, with the inputs;
#  2. the libFuzzer target under ASan running the same inputs once (-runs=0) with
#     -malloc_limit_mb=1: any single allocation above 1 MiB would be reported as a failure.
# Usage: scripts/fuzz-bounds.sh [BUILD] [BUILD_FUZZ]   (defaults: build, build-fuzz)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
fuzz=${2:-$root/build-fuzz}
for t in decode decode_v1 decode_v2 jer capture physical roundtrip differential; do
  dirs=()
  for d in "$root/fuzz/corpus/$t" "$root/fuzz/regressions/$t" "$fuzz/fuzz-corpus/$t"; do
    [ -d "$d" ] && dirs+=("$d")
  done
  echo "== $t: $(cat <(for d in "${dirs[@]}"; do ls "$d"; done) | wc -l) inputs"
  "$build/fuzz/fuzz_${t}_replay" --measure "${dirs[@]}" | sed 's/^/  /'
  bin=$fuzz/fuzz/fuzz_$t
  [ -x "$bin" ] || bin=$root/build-cfl/out/fuzz_$t  # (scripts/test.sh's ClusterFuzzLite build)
  if [ -x "$bin" ]; then
    if ASAN_OPTIONS=detect_leaks=1 "$bin" -runs=0 -malloc_limit_mb=1 -rss_limit_mb=2048 -timeout=5 \
        "${dirs[@]}" >"$fuzz/bounds-$t.log" 2>&1; then
      echo "  libFuzzer -runs=0 -malloc_limit_mb=1: no allocation above 1 MiB, peak RSS $(sed -n 's/.*rss: \([0-9]*Mb\).*/\1/p' "$fuzz/bounds-$t.log" | tail -1) (ASan)"
    else
      echo "  libFuzzer -malloc_limit_mb=1: FAILED, see $fuzz/bounds-$t.log"; grep -m3 -E "ERROR|malloc" "$fuzz/bounds-$t.log" || true
    fi
  fi
done
