#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build: the fuzz_* targets into $OUT, each with its
# seed corpus (fuzz_<t>_seed_corpus.zip) and dictionary (fuzz_<t>.dict).
# Uses $CC/$CXX/$CFLAGS/$CXXFLAGS/$LIB_FUZZING_ENGINE as the builder sets them.
# The ETSI ASN.1 modules: CPM_ETSI_ASN1_DIR if set, else the build fetches the
# pinned files (sha256-checked) from CPM_ETSI_ASN1_MIRROR / the ETSI forge.
# Locally: CC=clang-14 CXX=clang++-14 CFLAGS="-fsanitize=address,fuzzer-no-link" \
#   CXXFLAGS="-fsanitize=address,fuzzer-no-link" LIB_FUZZING_ENGINE=-fsanitize=fuzzer \
#   OUT=/tmp/out .clusterfuzzlite/build.sh
src=${SRC:-$(cd "$(dirname "$0")/.." && pwd)}
[ -d "$src/cpm" ] && src=$src/cpm
build=${WORK:-/tmp}/cpm-cfl-build
extra=()
[ -n "${CPM_ETSI_ASN1_DIR:-}" ] && extra+=(-DCPM_ETSI_ASN1_DIR="$CPM_ETSI_ASN1_DIR")
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCPM_FUZZ=ON -DCPM_BUILD_TESTS=OFF \
  -DCPM_BUILD_BENCHMARKS=OFF -DCPM_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" -DCPM_FUZZ_FLAGS="" "${extra[@]}"
cmake --build "$build" -j"$(nproc)"
mkdir -p "$OUT"
for bin in "$build"/fuzz/fuzz_*; do
  t=$(basename "$bin")
  cp "$bin" "$OUT/"
  name=${t#fuzz_}
  if [ -d "$src/fuzz/corpus/$name" ]; then
    (cd "$src/fuzz/corpus/$name" && zip -q -r "$OUT/${t}_seed_corpus.zip" .)
  fi
  case $name in
    jer) cp "$src/fuzz/dict/jer.dict" "$OUT/$t.dict" ;;
  esac
done
