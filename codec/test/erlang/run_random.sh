#!/bin/sh
# Used by cpm_add_erlang_random_test (CMakeLists.txt): writes random CPMs with the
# project's generator, then cross-checks every one with the Erlang oracle.
# usage: run_random.sh GENERATOR VERSION(1|2) FORM OUT_DIR ESCRIPT ORACLE ASN_DIR WORK_DIR [COUNT [SEED]]
set -u
if [ $# -lt 8 ]; then
  echo "usage: $0 GENERATOR VERSION FORM OUT_DIR ESCRIPT ORACLE ASN_DIR WORK_DIR [COUNT [SEED]]" >&2
  exit 2
fi
gen=$1 version=$2 form=$3 out=$4 escript=$5 oracle=$6 asn_dir=$7 work_dir=$8
count=${9:-300} seed=${10:-7}

rm -rf "$out" && mkdir -p "$out" || exit 1
echo "run_random.sh: $gen --version $version --count $count --seed $seed --cpm-containers-length $form --out $out"
"$gen" --version "$version" --count "$count" --seed "$seed" \
       --cpm-containers-length "$form" --out "$out" || {
  echo "run_random.sh: the generator failed (exit $?)" >&2
  exit 1
}
set -- "$out"/*.uper
if [ ! -e "$1" ]; then
  echo "run_random.sh: the generator wrote no $out/*.uper" >&2
  exit 1
fi
exec "$escript" "$oracle" --asn-dir "$asn_dir" --version "v$version" --work-dir "$work_dir" \
     --cpm-containers-length "$form" "$@"
