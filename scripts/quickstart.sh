#!/usr/bin/env bash
# First quick-start command: install the Debian packages, build, and decode the
# bundled example CPMs with cpm-dump.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$here/build" -j"$(nproc)" --target cpm-dump
for f in "$here"/examples/*.uper; do
  "$here/build/tools/cpm-dump/cpm-dump" "$f"
done
echo "quickstart: decoded $(ls "$here"/examples/*.uper | wc -l) example CPMs with build/tools/cpm-dump/cpm-dump"
