#!/bin/sh
# run_cdd4_vectors.sh - checks a CPM decoder (cpm-dump) against CPM v2 vectors that
# Erlang/OTP builds and encodes in the CDD 4.x dialect (make_cdd4_vectors.escript),
# plus the "mirror" CDD 3.1 vectors that also read completely as 4.x.
#
# usage: run_cdd4_vectors.sh CPM_DUMP OUT_DIR ASN_DIR WORK_DIR [CDD]
#   CPM_DUMP  the decoder: run as `CPM_DUMP --format jer|uper [--cdd E]
#             --cpm-containers-length FORM FILE`; fake_cpm_dump.py (next to this
#             script) stands in for it until cpm-dump has --cdd
#   OUT_DIR   emptied, then filled with the vectors (NAME.uper, NAME.jer.json,
#             NAME.as-E.jer.json, MANIFEST.tsv; see make_cdd4_vectors.escript)
#   ASN_DIR   the ETSI modules (etsi-asn1 root, or a build tree's copy with v2/ and
#             cdd-v2.x.1/); WORK_DIR: cache of the compiled Erlang modules
#   CDD       the 4.x edition to write (2.4.1, default, or 2.2.1)
# Environment (all optional):
#   ESCRIPT, PYTHON          interpreters (escript, python3)
#   CDD4_GENERATOR_ARGS      more arguments for the generator (e.g. --cdd-dir DIR, --seed N)
#   CDD4_RUNS                the decoder runs per vector (default "2.4.1 default 2.1.1"):
#                            an edition E runs CPM_DUMP --cdd E; "default" runs it
#                            without --cdd
#   CPM_DUMP_DEFAULT_CDD     what the decoder does without --cdd: detect (default) or
#                            an edition (2.1.1, 2.2.1, 2.4.1) it then always uses
#   CDD4_REQUIRE_DIALECT_MEMBER=1  the JER must have a top-level member naming the dialect
#   CPM_CRAFT                cpm-craft: also check that `CPM_CRAFT --from jer NAME.jer.json
#                            --cdd E` writes NAME.uper, Erlang's own bytes
#   CPM_DUMP_CDD4            the --cdd value CPM_DUMP takes for the 4.x dialect (2.4.1:
#                            cpm-dump names 4.x by its latest edition and has no 2.2.1;
#                            V2.2.1 and V2.4.1 give the same bits); CDD4_RUNS and the
#                            vectors' own 2.2.1/2.4.1 are passed as this value
#
# Per vector and run, the expected result follows from MANIFEST.tsv:
#   - asked for the vector's own dialect: its JER must equal NAME.jer.json;
#   - asked for the other dialect: if the bytes read completely there too (other =
#     same or different), the JER must equal NAME.as-E.jer.json; if they do not
#     decode there (error), CPM_DUMP must exit 1; if they decode but only to values
#     that do not re-encode to these bytes (lossy), the result is reported, not judged;
#   - detect: the JER must equal one of the complete readings (own, or the other
#     dialect's for an ambiguous vector), and a dialect member, if present, must name
#     the dialect of the reading given.
# The JSON comparison (jer_compare.py) normalises only what X.697/JSON leave open
# (layout, member order, hex digit case, bits after a BIT STRING's length, the
# top-level wrapper); see its header.
# Then `CPM_DUMP --format uper` (with --cdd of the vector's own edition, and without
# --cdd unless the default dialect cannot read it) must give back the same bytes.
# Last line: "N passed, M failed"; exit 0 when M = 0 and N > 0, else 1 (2: usage).
set -u
if [ $# -lt 4 ]; then
  echo "usage: $0 CPM_DUMP OUT_DIR ASN_DIR WORK_DIR [CDD]" >&2
  exit 2
fi
dump=$1 out=$2 asn_dir=$3 work_dir=$4 cdd4=${5:-2.4.1}
here=$(cd "$(dirname "$0")" && pwd)
escript=${ESCRIPT:-escript}
python=${PYTHON:-python3}
runs=${CDD4_RUNS:-"2.4.1 default 2.1.1"}
default_cdd=${CPM_DUMP_DEFAULT_CDD:-detect}
require=""
[ "${CDD4_REQUIRE_DIALECT_MEMBER:-0}" = 1 ] && require="--require-dialect-member"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
dialect() { case $1 in 2.1.1) echo 3.1 ;; *) echo 4.x ;; esac; }
dump_cdd() { case $1 in 2.1.1) echo 2.1.1 ;; *) echo "${CPM_DUMP_CDD4:-2.4.1}" ;; esac; }

rm -rf "$out" && mkdir -p "$out" || exit 1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
# shellcheck disable=SC2086
echo "run_cdd4_vectors.sh: make_cdd4_vectors.escript --asn-dir $asn_dir --cdd $cdd4 --out $out ${CDD4_GENERATOR_ARGS:-}"
# shellcheck disable=SC2086
if "$escript" "$here/make_cdd4_vectors.escript" --asn-dir "$asn_dir" --cdd "$cdd4" --out "$out" \
     --work-dir "$work_dir" ${CDD4_GENERATOR_ARGS:-}; then
  ok
else
  bad "the generator (with its cpm_oracle.escript check) failed"
fi
if [ ! -s "$out/MANIFEST.tsv" ]; then
  echo "run_cdd4_vectors.sh: no $out/MANIFEST.tsv" >&2
  echo "$pass passed, $((fail + 1)) failed"
  exit 1
fi

# One decoder run in JER and its comparison. $1 NAME, $2 own edition, $3 form,
# $4 other class, $5 other edition, $6 run (edition or "default").
jer_check() {
  name=$1 own=$2 form=$3 class=$4 other=$5 run=$6
  file=$out/$name.uper
  if [ "$run" = default ]; then
    set -- ; policy=$default_cdd; what="(no --cdd)"
  else
    set -- --cdd "$(dump_cdd "$run")"; policy=$run; what="--cdd $(dump_cdd "$run")"
  fi
  "$dump" --format jer "$@" --cpm-containers-length "$form" "$file" >"$tmp/out.json" 2>"$tmp/err"
  rc=$?
  alt=$out/$name.as-$other.jer.json
  if [ "$policy" = detect ]; then
    if [ $rc -ne 0 ]; then
      bad "$name $what: exit $rc: $(head -c 300 "$tmp/err")"
      return
    fi
    if [ -f "$alt" ]; then
      set -- "$out/$name.jer.json" "$tmp/out.json" "$alt"
    else
      set -- "$out/$name.jer.json" "$tmp/out.json"
    fi
  elif [ "$(dialect "$policy")" = "$(dialect "$own")" ]; then
    if [ $rc -ne 0 ]; then
      bad "$name $what: exit $rc: $(head -c 300 "$tmp/err")"
      return
    fi
    set -- "$out/$name.jer.json" "$tmp/out.json"
  else
    case $class in
      same|different)
        if [ $rc -ne 0 ]; then
          bad "$name $what: exit $rc, but the bytes read completely as CDD $(dialect "$policy"): $(head -c 300 "$tmp/err")"
          return
        fi
        # The CDD 3.1 reading of a 4.x vector is the expected one here.
        set -- "$alt" "$tmp/out.json" ;;
      error)
        if [ $rc -eq 1 ]; then ok; else bad "$name $what: exit $rc, expected 1 (does not decode as CDD $(dialect "$policy"))"; fi
        return ;;
      *)
        echo "note: $name $what: the bytes decode as CDD $(dialect "$policy") only to values that do not re-encode to them (lossy); exit $rc, not judged"
        return ;;
    esac
  fi
  exp_cdd=$own
  [ "$1" = "$alt" ] && exp_cdd=$other
  if "$python" "$here/jer_compare.py" $require --expect-cdd "$exp_cdd" --label "$name $what" "$@" >"$tmp/cmp"; then
    ok
  else
    bad "$(cat "$tmp/cmp")"
  fi
}

uper_check() {
  name=$1 form=$2
  shift 2
  "$dump" --format uper "$@" --cpm-containers-length "$form" "$out/$name.uper" >"$tmp/out.uper" 2>"$tmp/err"
  rc=$?
  if [ $rc -eq 0 ] && cmp -s "$out/$name.uper" "$tmp/out.uper"; then
    ok
  else
    bad "$name --format uper $*: exit $rc, $(wc -c <"$tmp/out.uper") bytes, not the same bytes as the input $(head -c 200 "$tmp/err")"
  fi
}

# The other direction (CPM_CRAFT set): cpm-craft, given Erlang's JER of a vector and its
# dialect, writes Erlang's bytes, so Erlang decodes them to the values the JER holds.
craft_check() {  # craft_check NAME OWN FORM
  local name=$1 own=$2 form=$3 rc
  [ -n "${CPM_CRAFT:-}" ] || return 0
  "$CPM_CRAFT" --from jer "$out/$name.jer.json" --cdd "$(dump_cdd "$own")" --cpm-containers-length "$form" \
    --format uper --output "$tmp/craft.uper" 2>"$tmp/err"
  rc=$?
  if [ $rc -eq 0 ] && cmp -s "$out/$name.uper" "$tmp/craft.uper"; then
    ok
  else
    bad "$name: cpm-craft --from jer --cdd $(dump_cdd "$own"): exit $rc, not Erlang's bytes $(head -c 200 "$tmp/err")"
  fi
}

tab=$(printf '\t')
n=0
while IFS=$tab read -r name own form _ambiguous other_col _rest; do
  [ "$name" = name ] && continue
  n=$((n + 1))
  class=${other_col%@*} other=${other_col#*@}
  for run in $runs; do
    jer_check "$name" "$own" "$form" "$class" "$other" "$run"
  done
  uper_check "$name" "$form" --cdd "$(dump_cdd "$own")"
  craft_check "$name" "$own" "$form"
  case $default_cdd in
    detect) uper_check "$name" "$form" ;;
    *) if [ "$(dialect "$default_cdd")" = "$(dialect "$own")" ] || [ "$class" = same ] || [ "$class" = different ]; then
         uper_check "$name" "$form"
       fi ;;
  esac
done <"$out/MANIFEST.tsv"
echo "run_cdd4_vectors.sh: $n vectors, decoder $dump, runs: $runs, default dialect: $default_cdd"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
