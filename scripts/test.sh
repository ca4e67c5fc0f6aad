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
# Fuzzing (docs/fuzzing.md): every libFuzzer target for 60 s with ASan + UBSan.
"$here/scripts/fuzz.sh" "${CPM_FUZZ_SECONDS:-60}"
