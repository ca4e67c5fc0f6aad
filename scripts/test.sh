#!/usr/bin/env bash
# Second quick-start command (and what CI runs): install the packages, build
# everything, run the whole test suite.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
# Debian 13's tshark 4.4 (unpacked, not installed) for the CPM v2 Wireshark agreement test.
"$here/scripts/setup-tshark44.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$here/build" -j"$(nproc)"
cd "$here/build"
ctest --output-on-failure -j"$(nproc)"
# The same tests built with AddressSanitizer + UndefinedBehaviorSanitizer (GCC). exitcode=86: a
# sanitizer report fails a test even where the test expects a tool to exit non-zero. The
# end-to-end runs against other implementations (Erlang, tshark) and the reference scenarios
# ran above; here the parsers of untrusted input, the unit and property tests and the CLI tests.
# The reference pipeline (estimation, tracking, cpm-reference: Eigen-heavy, no untrusted input
# of its own) is not built again. -O1 -g1: compiles in about half the time of -O2 -g; line
# numbers stay in the reports. The asn1c libraries (the test oracle, never instrumented) and the
# generated model are the first build's (CPM_ASN1_REUSE_BUILD), not made again.
cmake -S "$here" -B "$here/build-asan" -DCMAKE_BUILD_TYPE=None -DCMAKE_C_FLAGS="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="-O1 -g1" -DCPM_SANITIZE=ON -DCPM_BUILD_BENCHMARKS=OFF -DCPM_BUILD_REFERENCE=OFF \
  -DCPM_ASN1_REUSE_BUILD="$here/build"
cmake --build "$here/build-asan" -j"$(nproc)"
(cd "$here/build-asan" &&
  ASAN_OPTIONS=exitcode=86:detect_leaks=1:abort_on_error=0 \
  UBSAN_OPTIONS=exitcode=86:halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j"$(nproc)" -LE 'erlang|tshark|scenario|package')
# Fuzzing (docs/fuzzing.md): the ClusterFuzzLite build (.clusterfuzzlite/build.sh, as its
# comment shows, with the local clang-14 and fuzz.sh's flags: -O1 -gline-tables-only -DNDEBUG,
# ASan + UBSan, libFuzzer), so a broken ClusterFuzzLite build fails CI here; then every target
# it put into $OUT for 60 s, one per core at a time (fuzz.sh runs those binaries instead of
# building its own).
cfl_flags="-O1 -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -fsanitize=fuzzer-no-link"
CC=clang-14 CXX=clang++-14 CFLAGS="$cfl_flags" CXXFLAGS="$cfl_flags" LIB_FUZZING_ENGINE=-fsanitize=fuzzer \
  SRC="$here" WORK="$here/build-cfl" OUT="$here/build-cfl/out" CPM_ASN1_REUSE_BUILD="$here/build" \
  "$here/.clusterfuzzlite/build.sh"
CPM_FUZZ_BIN="$here/build-cfl/out" CPM_FUZZ_BUILD="$here/build-fuzz" "$here/scripts/fuzz.sh" "${CPM_FUZZ_SECONDS:-60}"
