#!/usr/bin/env bash
# scripts/test-consumer.sh BUILD WORK: installs BUILD into WORK/stage, builds
# examples/consumer against that prefix alone (find_package(cpm)) and runs it on
# the bundled examples. The ctest test package_consumer runs this.
# Exit 0 when every check holds, 1 when one fails, 2 on usage errors.
set -euo pipefail
usage() { echo "usage: scripts/test-consumer.sh BUILD WORK" >&2; exit 2; }
[[ ${1:-} == -h || ${1:-} == --help ]] && { echo "usage: scripts/test-consumer.sh BUILD WORK"; exit 0; }
[[ $# -eq 2 ]] || usage
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" 2>/dev/null && pwd) || { echo "test-consumer: no such build tree: $1" >&2; exit 2; }
[[ -f $build/CMakeCache.txt ]] || { echo "test-consumer: not a build tree: $1" >&2; exit 2; }
work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/stage" > "$work/install.log"
# The installed package must stand alone: no path into the source or build tree.
if grep -rlF -e "$here" -e "$build" "$work/stage/lib/cmake/cpm"; then
  fail "the installed package names the source or build tree"
fi
[[ -f $work/stage/include/cpm/v2/model.hpp ]] || fail "the generated model headers are not installed"
cmake -S "$here/examples/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/stage" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log" >&2; fail "the consumer does not build"; }
consumer=$work/consumer/cpm-consumer

for v in 1 2; do
  out=$("$consumer" "$here/examples/rsu_lidar_v${v}_8_objects.uper")
  # Not `echo "$out" | head -2`: bash writes each line on its own, and under pipefail a line written
  # after head has left fails the script (SIGPIPE, no message): CI saw it once.
  head -2 <<< "$out"
  [[ $(head -1 <<< "$out") == "CPM v$v from station 100042: 8 perceived objects" ]] || fail "v$v: $out"
  [[ $(grep -c '^  object .* at x .* m, y .* m' <<< "$out") == 8 ]] || fail "v$v: not 8 placed objects"
done
# A damaged CPM: the codec's error with its field path, exit 1.
head -c 20 "$here/examples/rsu_lidar_v2_8_objects.uper" > "$work/truncated.uper"
set +e
err=$("$consumer" "$work/truncated.uper" 2>&1 >/dev/null); rc=$?
set -e
[[ $rc == 1 ]] || fail "truncated CPM: exit $rc, expected 1"
[[ $err == "cpm-consumer: "*": "* ]] || fail "truncated CPM: $err"
echo "$err"
echo "PASS: find_package(cpm) from $work/stage, cpm::codec decodes v1 and v2"
