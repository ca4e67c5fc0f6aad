#!/usr/bin/env bash
# cpm-reference transform-study and track-study given --output DIRs that cannot be, as a stranger
# might: every one answered with exit status 2 and one line on stderr naming it (no abort, no
# core dump), no partial output left; stdout full is an error too, a closed pipe a quiet exit 2.
# Usage: test_reference_faults.sh CPM_REFERENCE
set -u
ref=$1
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

# Both studies, kept short (their results are tested by test_transform_study.sh, test_track_study.sh).
studies=("transform-study --test 1 --case v2i --duration 0.5 --samples 100 --no-figures" "track-study --scenario crossing")
printf 'keep me\n' >"$tmp/file"
for s in "${studies[@]}"; do
  read -r -a study <<<"$s"
  n=${study[0]}
  fault "$n: --output an existing file" "$tmp/file" "$ref" "${study[@]}" --output "$tmp/file"
  check "$n: --output an existing file: untouched" test "$(cat "$tmp/file")" = "keep me"
  fault "$n: --output a device" "/dev/full" "$ref" "${study[@]}" --output /dev/full
  check "$n: --output a device: still the device" test -c /dev/full
  fault "$n: --output under a device" "/dev/full/sub" "$ref" "${study[@]}" --output /dev/full/sub
  # A missing parent is created (mkdir -p), unless it cannot be: /proc takes no new directories.
  fault "$n: --output under a parent that cannot be made" "/proc/self/nonexistent/sub" \
    "$ref" "${study[@]}" --output /proc/self/nonexistent/sub
  fault "$n: --output a directory that takes no files" "/proc/self" "$ref" "${study[@]}" --output /proc/self
  "$ref" "${study[@]}" --output "$tmp/$n/new/parents" >/dev/null 2>&1
  check "$n: --output under missing parents: made (exit 0)" test $? = 0
  fault "$n: --output where no file may grow" "$tmp/$n-limited" "${limit_fsize[@]}" "$ref" "${study[@]}" --output "$tmp/$n-limited"
  check "$n: --output where no file may grow: no files left" test -z "$(ls -A "$tmp/$n-limited" 2>/dev/null)"

  # Standard output (the list of files written); the summary line on stderr is not an error.
  fault_info="^cpm-reference $n: "
  fault_out=/dev/full
  fault "$n: stdout /dev/full" "standard output: No space left on device" "$ref" "${study[@]}" --output "$tmp/$n-full"
  fault_out=/dev/null
  rc=$(closed_pipe "$tmp/pipe.err" "$ref" "${study[@]}" --output "$tmp/$n-pipe")
  quiet_stop "$n: stdout a closed pipe" "$rc" "$tmp/pipe.err"
  fault_info='^$'
done

echo "$pass passed, $fail failed"
test "$fail" = 0
