#!/usr/bin/env bash
# Do cpm-dump, cpm-craft and cpm-conform of two build trees print the same bytes? For a move or
# refactoring that must not change behaviour (issue 13): build the commit before it in OLD, the
# change in NEW, then run this. It runs every tool of both trees on the same inputs (the bundled
# examples, the interop vectors of ../shared/interop, benchmark captures that OLD's generators
# write, the CDD 4.x vectors of OLD's Erlang test, the physical examples of docs/physical-input.md
# with one change each) and compares standard output, standard error, exit status and written files.
# Usage: scripts/compare-outputs.sh OLD_BUILD NEW_BUILD [WORK_DIR]
#   exit 0: the same everywhere; 1: a difference (listed); 2: usage or a missing program.
set -uo pipefail
if [ $# -lt 2 ] || [ "$1" = -h ] || [ "$1" = --help ]; then
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
  [ $# -ge 1 ] && { [ "$1" = -h ] || [ "$1" = --help ]; } && exit 0
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
old=$(cd "$1" 2>/dev/null && pwd) || { echo "compare-outputs: $1: no such build tree" >&2; exit 2; }
new=$(cd "$2" 2>/dev/null && pwd) || { echo "compare-outputs: $2: no such build tree" >&2; exit 2; }
work=${3:-$(mktemp -d)}
interop=${CPM_INTEROP_DIR:-$root/../shared/interop}
for b in "$old" "$new"; do
  for t in tools/cpm-dump/cpm-dump tools/cpm-craft/cpm-craft tools/cpm-conform/cpm-conform; do
    [ -x "$b/$t" ] || { echo "compare-outputs: $b/$t not built" >&2; exit 2; }
  done
done
rm -rf "$work/inputs" "$work/old" "$work/new" && mkdir -p "$work/inputs" "$work/old" "$work/new" || exit 2

# Inputs: files, plus captures made once (by OLD's generators) so that both trees read the same bytes.
inputs=("$root"/examples/*.uper)
[ -d "$interop" ] && inputs+=("$interop"/*.uper)
# The CDD 4.x vectors Erlang wrote for erlang_cdd4_cpm_dump, when OLD ran that test.
while IFS= read -r f; do inputs+=("$f"); done < <(find "$old/codec/test/erlang" -name '*.uper' 2>/dev/null | sort | head -60)
"$old/tools/bench/cpm-bench-capture" 1 8 200 "$work/inputs/bench-v1.pcap" >/dev/null 2>&1 &&
  inputs+=("$work/inputs/bench-v1.pcap")
"$old/tools/bench/cpm-bench-capture" 2 8 200 "$work/inputs/bench-v2.pcap" >/dev/null 2>&1 &&
  inputs+=("$work/inputs/bench-v2.pcap")
captures=()
for v in 1 2; do
  make_conform=$old/tools/bench/cpm-bench-conform-capture
  [ -x "$make_conform" ] || make_conform=$old/conformance/cpm-bench-conform-capture  # before it moved
  "$make_conform" "$v" 2 20 "$work/inputs/conform-v$v.pcap" >/dev/null 2>&1 &&
    captures+=("$work/inputs/conform-v$v.pcap")
done
# Physical documents for cpm-craft --from physical: the two examples of docs/physical-input.md and
# each with one change (a member removed, a value of another type or range, an unknown member).
mkdir -p "$work/inputs/physical"
python3 - "$root/docs/physical-input.md" "$work/inputs/physical" <<'PY' || exit 2
import copy, json, os, re, sys
blocks = [json.loads(b) for b in re.findall(r"```json\n(.*?)```", open(sys.argv[1]).read(), re.S)]
docs = []
def paths(v, p=()):
    if p:
        yield p
    for k, x in (v.items() if isinstance(v, dict) else enumerate(v) if isinstance(v, list) else []):
        yield from paths(x, p + (k,))
def edited(j, p, fn):
    j = copy.deepcopy(j)
    o = j
    for k in p[:-1]:
        o = o[k]
    fn(o, p[-1])
    return j
def put(v):
    return lambda o, k: o.__setitem__(k, v)
for base in blocks:
    docs.append(base)
    for p in paths(base):
        docs.append(edited(base, p, lambda o, k: o.__delitem__(k)))
        for v in (None, "x", -1, 1.5, 300, 1e308, 18446744073709551615, [], {}):
            docs.append(edited(base, p, put(v)))
        if isinstance(p[-1], str):
            docs.append(edited(base, p, lambda o, k: o.__setitem__(k + "x", 1)))
for i, d in enumerate(docs):
    with open(os.path.join(sys.argv[2], "p%05d.json" % i), "w") as f:
        json.dump(d, f)
PY
physical=("$work"/inputs/physical/*.json)

# run SIDE NAME PROGRAM ARGS...: stdout, stderr and the exit status of one command, in SIDE's folder.
run() {
  local side=$1 name=$2
  shift 2
  (cd "$work/$side" && "$@" >"$name.out" 2>"$name.err"; echo $? >"$name.rc")
}
n=0
for side in old new; do
  b=${!side}
  dump=$b/tools/cpm-dump/cpm-dump craft=$b/tools/cpm-craft/cpm-craft conform=$b/tools/cpm-conform/cpm-conform
  i=0
  for f in "${inputs[@]}"; do
    i=$((i + 1))
    for fmt in jer text xer hex; do run "$side" "dump-$i-$fmt" "$dump" --format "$fmt" "$f"; done
    run "$side" "dump-$i-lenient" "$dump" --lenient "$f"
    run "$side" "dump-$i-uper" "$dump" --format uper "$f"
    for cdd in 2.1.1 2.4.1; do run "$side" "dump-$i-cdd$cdd" "$dump" --cdd "$cdd" "$f"; done
    # cpm-craft back from the JER: bytes and a capture.
    run "$side" "craft-$i-uper" "$craft" --from jer "dump-$i-jer.out" --format uper --output "craft-$i.uper"
    run "$side" "craft-$i-pcap" "$craft" --from jer "dump-$i-jer.out" --format pcap --output "craft-$i.pcap"
  done
  for f in "${captures[@]}"; do
    i=$((i + 1))
    run "$side" "conform-$i" "$conform" "$f"
    run "$side" "conform-$i-json" "$conform" --format json "$f"
    run "$side" "dump-$i-jer" "$dump" "$f"
  done
  for f in "${physical[@]}"; do
    i=$((i + 1))
    run "$side" "physical-$i" "$craft" --from physical "$f" --format hex
  done
  run "$side" "physical-pcap" "$craft" --from physical "${physical[0]}" --format pcap --output physical.pcap
  n=$i
done
if diff -r "$work/old" "$work/new" >"$work/diff.txt"; then
  echo "compare-outputs: the same: $(find "$work/new" -type f | wc -l) outputs of $n inputs ($work)"
  exit 0
fi
echo "compare-outputs: DIFFERENT ($work/diff.txt):"
grep -m20 -E '^(diff|Only in|Binary files)' "$work/diff.txt" || true
exit 1
