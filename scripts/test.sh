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
# Fuzzing (docs/fuzzing.md): every libFuzzer target for 60 s with ASan + UBSan.
CPM_ASN1_REUSE_BUILD="$here/build" "$here/scripts/fuzz.sh" "${CPM_FUZZ_SECONDS:-60}"
