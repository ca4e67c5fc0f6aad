#!/usr/bin/env bash
# cpm-reference transform-study as a user runs it: the paper's four studies (tests 1, 2 x V2I, V2V)
# through CPMs of both versions, each ellipses.csv checked against an independent Monte Carlo
# (check_ellipses.py), the claims of summary.json, the figures, and the failure modes.
# Usage: test_transform_study.sh CPM_REFERENCE CHECK_ELLIPSES_PY TEST CASE CPM_VERSION   (one study)
#        test_transform_study.sh CPM_REFERENCE CHECK_ELLIPSES_PY errors                  (the failure modes)
# (one CTest each, so that they run side by side)
set -u
ref=$1 checker=$2
shift 2
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

header="test,case,t_s,object,px,py,sx,sy,stheta_deg,rx,ry,rtheta_deg,sigma_p_pos,sigma_p_heading_deg,sigma_s_pos,sigma_s_heading_deg,sigma_r_pos,sigma_r_heading_deg,mean_x,mean_y,cov_xx,cov_xy,cov_yy"
claim() {  # claim SUMMARY PYTHON-EXPRESSION-over-s
  python3 -c "import json, sys; s = json.load(open('$1')); sys.exit(0 if ($2) else 1)"
}
is_png() { test "$(head -c 8 "$1" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a; }

if [ "$1" != errors ]; then
  out=$tmp/test$1-$2-v$3
  "$ref" transform-study --test "$1" --case "$2" --cpm-version "$3" --output "$out" >"$tmp/files.txt" 2>"$tmp/err.txt"
  check "test $1 $2 v$3: exit 0" test $? = 0
  check "test $1 $2 v$3: exact columns" test "$(head -1 "$out/ellipses.csv")" = "$header"
  # 501 CPMs (0 .. 50 s at 10 Hz) x 5 sigma settings x 20 objects
  check "test $1 $2 v$3: 50100 rows" test "$(($(wc -l <"$out/ellipses.csv") - 1))" = 50100
  check "test $1 $2 v$3: only its own rows" test "$(cut -d, -f1,2 "$out/ellipses.csv" | sort -u | grep -vc '^test')" = 1
  check "test $1 $2 v$3: independent Monte Carlo agrees" python3 "$checker" "$out/ellipses.csv" --samples 10000
  check "test $1 $2 v$3: sigmas as decoded (DE bounds, not the inputs)" \
    awk -F, -v t="$1" 'NR > 1 && ($13 != 0.5 || $14 < 6.02 || $14 > 6.021) {bad = 1} END {exit bad}' "$out/ellipses.csv"
  check "test $1 $2 v$3: heading bloats more than position" claim "$out/summary.json" \
    "s['claims']['heading_bloats_more_than_position']['holds'] and s['claims']['heading_bloats_more_than_position']['test1_growth'] > 2"
  check "test $1 $2 v$3: V2I smaller than V2V" claim "$out/summary.json" \
    "s['claims']['v2i_smaller_than_v2v']['fraction_of_rows_v2i_area_smaller'] == 1.0"
  check "test $1 $2 v$3: growth with distance" claim "$out/summary.json" "s['claims']['growth_with_distance']['holds']"
  check "test $1 $2 v$3: UT closer to Monte Carlo than the linearisation" claim "$out/summary.json" \
    "s['beyond_the_paper']['methods_vs_monte_carlo']['unscented']['max_kl_monte_carlo_to_method'] < s['beyond_the_paper']['methods_vs_monte_carlo']['linearised']['max_kl_monte_carlo_to_method']"
  check "test $1 $2 v$3: the Gaussian's breakdown is located" claim "$out/summary.json" \
    "s['beyond_the_paper']['gaussian_validity']['gaussian_shape_breaks_down_at_sigma_heading_deg'] is not None"
  check "test $1 $2 v$3: CPMs really sent" claim "$out/summary.json" \
    "s['study']['cpms_encoded_and_decoded'] == 2505 and s['study']['cpm_version'] == $3"
  check "test $1 $2 v$3: figures are PNG" is_png "$out/fig-test$1-ellipses.png"
  check "test $1 $2 v$3: figure by receiver position" is_png "$out/fig-test$1-ellipses-by-position.png"
  check "test $1 $2 v$3: banana figure" is_png "$out/fig-banana.png"
  check "test $1 $2 v$3: stdout lists the files" grep -q "summary.json" "$tmp/files.txt"
  check "test $1 $2 v$3: no temporary left" test -z "$(ls -A "$out" | grep '^\.')"
  if [ "$1 $2" = "1 v2v" ]; then
    # V2V sensing sigmas come through the CPM: 0.25 m -> SemiAxisLength 0.62 m -> 0.2533 m.
    check "v2v: the sensing CAV's sigma_pos as decoded" \
      awk -F, 'NR > 1 && ($15 < 0.2532 || $15 > 0.2534) {bad = 1} END {exit bad}' "$out/ellipses.csv"
  fi
  # A tampered result must be caught by the checker (it can fail).
  awk -F, 'BEGIN {OFS = ","} NR > 1 && $3 == "0.0" && $4 == 20 {$21 = $21 * 1.2} {print}' "$out/ellipses.csv" >"$tmp/bad.csv"
  check "checker: a 20 % wrong covariance disagrees" test "$(status python3 "$checker" "$tmp/bad.csv" --samples 5000 --random 0)" = 1
  echo "$pass passed, $fail failed"
  test "$fail" = 0
  exit
fi

# Failure modes: usage errors exit 2; a study that cannot finish leaves no files.
check "--test 3: exit 2" test "$(status "$ref" transform-study --test 3 --case v2i --output "$tmp/x")" = 2
check "--case v2x: exit 2" test "$(status "$ref" transform-study --test 1 --case v2x --output "$tmp/x")" = 2
check "no subcommand: exit 2" test "$(status "$ref")" = 2
check "--help: exit 0" test "$(status "$ref" transform-study --help)" = 0
"$ref" transform-study --test 1 --case v2i --output "$tmp/nogp" --gnuplot /nonexistent/gnuplot 2>"$tmp/err.txt"
check "gnuplot missing: exit 2" test $? = 2
check "gnuplot missing: says so" grep -q "gnuplot failed" "$tmp/err.txt"
check "gnuplot missing: no partial output" test -z "$(ls -A "$tmp/nogp")"
check "--no-figures: exit 0 without gnuplot" \
  test "$(status "$ref" transform-study --test 1 --case v2i --duration 1 --no-figures --gnuplot /nonexistent --output "$tmp/nofig")" = 0
check "--no-figures: csv and summary only" test "$(ls "$tmp/nofig" | tr '\n' ' ')" = "ellipses.csv summary.json "
touch "$tmp/file"
check "output is a file: exit 2" test "$(status "$ref" transform-study --test 1 --case v2i --duration 1 --output "$tmp/file/sub")" = 2

echo "$pass passed, $fail failed"
test "$fail" = 0
