#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build: the fuzz_* targets into $OUT, each with its
# seed corpus (fuzz_<t>_seed_corpus.zip), dictionary (fuzz_<t>.dict) and libFuzzer
# options (fuzz_<t>.options).
# Uses $CC/$CXX/$CFLAGS/$CXXFLAGS/$LIB_FUZZING_ENGINE as the builder sets them
# (-DNDEBUG added: the targets stand for the release build; no CMake build type, so
# the builder's optimisation and debug flags are the ones used).
# The ETSI ASN.1 modules: CPM_ETSI_ASN1_DIR if set, else the build fetches the
# pinned files (sha256-checked) from CPM_ETSI_ASN1_MIRROR / the ETSI forge.
# CPM_ASN1_REUSE_BUILD=DIR: the asn1c libraries and generated model of that build
# tree (scripts/test.sh); CPM_FUZZ_JOBS: parallel jobs (default: nproc).
# Locally (what scripts/test.sh runs, with scripts/fuzz.sh's sanitizers and flags):
#   CC=clang-14 CXX=clang++-14 \
#   CFLAGS="-O1 -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -fsanitize=fuzzer-no-link" \
#   CXXFLAGS="$CFLAGS" LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=/tmp/out .clusterfuzzlite/build.sh
src=${SRC:-$(cd "$(dirname "$0")/.." && pwd)}
[ -d "$src/cpm" ] && src=$src/cpm
build=${WORK:-/tmp}/cpm-cfl-build
extra=()
[ -n "${CPM_ETSI_ASN1_DIR:-}" ] && extra+=(-DCPM_ETSI_ASN1_DIR="$CPM_ETSI_ASN1_DIR")
[ -n "${CPM_ASN1_REUSE_BUILD:-}" ] && extra+=(-DCPM_ASN1_REUSE_BUILD="$CPM_ASN1_REUSE_BUILD")
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_C_FLAGS="$CFLAGS -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$CXXFLAGS -DNDEBUG" -DCPM_FUZZ=ON -DCPM_BUILD_TESTS=OFF -DCPM_BUILD_BENCHMARKS=OFF \
  -DCPM_BUILD_REFERENCE=OFF -DCPM_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" -DCPM_FUZZ_FLAGS="" "${extra[@]}"
cmake --build "$build" -j"${CPM_FUZZ_JOBS:-$(nproc)}" --target cpm_fuzz_targets
mkdir -p "$OUT"
for bin in "$build"/fuzz/fuzz_*; do
  [ -x "$bin" ] && [ -f "$bin" ] || continue
  t=$(basename "$bin")
  cp "$bin" "$OUT/"
  name=${t#fuzz_}
  if [ -d "$src/fuzz/corpus/$name" ]; then
    rm -f "$OUT/${t}_seed_corpus.zip"
    (cd "$src/fuzz/corpus/$name" && zip -q -r "$OUT/${t}_seed_corpus.zip" .)
  fi
  [ -f "$src/fuzz/$t.options" ] && cp "$src/fuzz/$t.options" "$OUT/$t.options"
  case $name in
    jer) cp "$src/fuzz/dict/jer.dict" "$OUT/$t.dict" ;;
  esac
done
