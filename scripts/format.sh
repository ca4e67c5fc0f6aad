#!/usr/bin/env bash
# scripts/format.sh [--check] [CLANG_FORMAT]: formats every C and C++ source of the tree with
# .clang-format (clang-format-14 by default); --check changes nothing and lists the files
# that differ (the ctest test 'format'). Exit 0 formatted / nothing to change, 1 files
# differ (--check), 2 usage or no clang-format.
set -euo pipefail
check=0
if [[ ${1:-} == -h || ${1:-} == --help ]]; then sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0; fi
if [[ ${1:-} == --check ]]; then check=1; shift; fi
cf=${1:-clang-format-14}
command -v "$cf" >/dev/null || { echo "format: $cf not found (Debian: clang-format-14)" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mapfile -t files < <(find asn1 codec conformance reference fuzz tools examples \
  \( -name 'build*' -o -name corpus -o -name regressions \) -prune -o \
  -type f \( -name '*.c' -o -name '*.h' -o -name '*.cpp' -o -name '*.hpp' \) -print | sort)
if [[ $check == 0 ]]; then
  "$cf" -i --style=file "${files[@]}"
  echo "format: ${#files[@]} files formatted"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$cf" --style=file "$f" | cmp -s - "$f" || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  printf 'not formatted: %s\n' "${bad[@]}"
  echo "format: ${#bad[@]} of ${#files[@]} files differ from .clang-format (run scripts/format.sh)"
  exit 1
fi
echo "format: ${#files[@]} files follow .clang-format"
