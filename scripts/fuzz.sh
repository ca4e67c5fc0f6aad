#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 + ASan + UBSan (CPM_FUZZ=ON) and
# runs each for SECONDS (default 60) on a copy of its seed corpus, with the
# resource caps of docs/fuzzing.md. A crash, leak, timeout or memory blow-up
# fails the run; the input is kept under BUILD/fuzz-artifacts/ and belongs in
# fuzz/regressions/<target>/ once the defect is fixed (ctest replays it).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (BUILD: $CPM_FUZZ_BUILD or build-fuzz)
# Exit status: 0 every target ran clean, 1 a target failed (its line says how), 2 a bad setting.
# CPM_ASN1_REUSE_BUILD=DIR: take the generated model from that build tree of these
# sources (built first) instead of generating it again (scripts/test.sh does).
# CPM_FUZZ_BIN=DIR: run the fuzz_<target> binaries already built there instead of
# building them (scripts/test.sh: the $OUT of .clusterfuzzlite/build.sh, built with
# the same flags); BUILD then only holds the working corpora, logs and artifacts.
# CPM_FUZZ_JOBS: parallel build jobs (default: nproc).
# CPM_FUZZ_PARALLEL: targets run at once, each a process on its own core (default: nproc).
# fuzz/fuzz_<target>.options ([libfuzzer] key = value, as ClusterFuzzLite reads them
# from $OUT) are passed as -key=value.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
build=${CPM_FUZZ_BUILD:-$root/build-fuzz}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(decode decode_v1 decode_v2 jer capture physical roundtrip differential); fi
# Targets run side by side, CPM_FUZZ_PARALLEL at a time (default: nproc): each is one process
# on one core for its SECONDS, as alone; the table below comes out in the targets' order.
parallel=${CPM_FUZZ_PARALLEL:-$(nproc)}
if ! [[ $parallel =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: CPM_FUZZ_PARALLEL must be a whole number of at least 1, not '$parallel'" >&2
  exit 2
fi
declare -A seen=()  # a target named twice runs once (two would share a corpus and a log)
unique=()
for t in "${targets[@]}"; do
  [ -n "${seen[$t]:-}" ] || unique+=("$t")
  seen[$t]=1
done
targets=("${unique[@]}")
# -O1 -gline-tables-only: OSS-Fuzz's flags (stack traces keep their lines), quicker to build
# than -O2 -g; -DNDEBUG as in the release build the targets stand for.
bin=${CPM_FUZZ_BIN:-}
if [ -z "$bin" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_C_FLAGS="-O1 -gline-tables-only -DNDEBUG" -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only -DNDEBUG" \
    -DCPM_FUZZ=ON -DCPM_BUILD_TESTS=OFF -DCPM_BUILD_BENCHMARKS=OFF \
    -DCPM_ASN1_REUSE_BUILD="${CPM_ASN1_REUSE_BUILD:-}" >/dev/null
  cmake --build "$build" -j"${CPM_FUZZ_JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}"
  bin=$build/fuzz
fi
mkdir -p "$build/fuzz-artifacts"
run_target() {  # target: runs it, writes its table line (and its findings) to its .result file
  local t=$1 work=$build/fuzz-corpus/$1 log=$build/fuzz-$1.log rc line
  local dict=() opts=()
  mkdir -p "$work"
  case $t in
    jer) dict=(-dict="$root/fuzz/dict/jer.dict") ;;
  esac
  [ ${#dict[@]} -gt 0 ] && [ ! -f "${dict[0]#-dict=}" ] && dict=()
  if [ -f "$root/fuzz/fuzz_$t.options" ]; then
    while IFS= read -r line; do
      [[ $line =~ ^[[:space:]]*([a-z_]+)[[:space:]]*=[[:space:]]*([^[:space:]#]+) ]] &&
        opts+=("-${BASH_REMATCH[1]}=${BASH_REMATCH[2]}")
    done < <(sed -n '/^\[libfuzzer\]/,/^\[/p' "$root/fuzz/fuzz_$t.options")
  fi
  set +e
  # Leaks are findings too (detect_leaks); -timeout: one input may take at most 5 s,
  # -rss_limit_mb / -malloc_limit_mb: the memory bounds of docs/fuzzing.md.
  # (In the background and waited for, so that a TERM from the script stops the fuzzer too.)
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$bin/fuzz_$t" -max_total_time="$seconds" -max_len=2048 -timeout=5 -rss_limit_mb=1024 \
    -malloc_limit_mb=64 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" "${dict[@]}" \
    "${opts[@]}" "$work" "$root/fuzz/corpus/$t" >"$log" 2>&1 &
  local fuzzer=$!
  trap 'kill "$fuzzer" 2>/dev/null; exit 143' TERM INT
  wait "$fuzzer"
  rc=$?
  set -e
  local execs rate rss result
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  if [ "$rc" = 0 ]; then result=ok; else result="FAILED (exit $rc, see $log)"; fi
  {
    printf '%-12s %12s %10s %8s %s\n' "$t" "${execs:-?}" "${rate:-?}" "${rss:-?}" "$result"
    if [ "$rc" != 0 ]; then grep -m8 -E "ERROR|fuzz finding|SUMMARY|Test unit written" "$log" || true; fi
  } >"$build/fuzz-$t.result"
  return "$rc"
}
# A script stopped (Ctrl-C, a CI timeout's TERM) stops its fuzzers too.
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
echo "fuzz.sh: ${#targets[@]} target(s), $seconds s each, $parallel at a time"
running=0
for t in "${targets[@]}"; do
  rm -f "$build/fuzz-$t.result"
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  run_target "$t" &
  running=$((running + 1))
done
wait || true
printf '%-12s %12s %10s %8s %s\n' target executions exec/s "rss MiB" result
status=0
for t in "${targets[@]}"; do
  if [ -f "$build/fuzz-$t.result" ]; then
    cat "$build/fuzz-$t.result"
    read -r first <"$build/fuzz-$t.result"
    [[ $first == *" ok" ]] || status=1
  else
    printf '%-12s %12s %10s %8s %s\n' "$t" "?" "?" "?" "FAILED (no result)"
    status=1
  fi
done
exit $status
