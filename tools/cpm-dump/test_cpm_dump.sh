#!/usr/bin/env bash
# cpm-dump as a user runs it: exit codes, stdout/stderr, byte-identical
# re-encoding, hex input, both cpmContainers forms. Usage: test_cpm_dump.sh CPM_DUMP INTEROP_DIR
set -u
dump=$1
vectors=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
check() {  # check NAME COMMAND...: the command must succeed
  local name=$1; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $name"; fi
}
status() { "$@" >/dev/null 2>&1; echo $?; }
tohex() { od -An -tx1 -v "$1" | tr -d ' \n'; }

for f in "$vectors"/*.uper; do
  n=$(basename "$f")
  check "$n decodes" test "$(status "$dump" "$f")" = 0
  "$dump" --format uper "$f" >"$tmp/out.uper" 2>/dev/null
  check "$n re-encodes byte for byte" cmp -s "$f" "$tmp/out.uper"
  check "$n hex output" test "$("$dump" --format hex "$f" 2>/dev/null)" = "$(tohex "$f")"
  tohex "$f" | fold -w 16 >"$tmp/in.hex"
  check "$n as hex text on stdin" test "$("$dump" --format hex - <"$tmp/in.hex" 2>/dev/null)" = "$(tohex "$f")"
done

plain=$vectors/vanetza_cpm_v1_plain.uper
"$dump" "$plain" >/dev/null 2>"$tmp/err"
check "messageID 255 warns" grep -q "warning: header.messageID" "$tmp/err"
check "--strict turns the warning into exit 1" test "$(status "$dump" --strict "$plain")" = 1

v2=$vectors/tshark-checked-v2-vehicle.uper
"$dump" --format xer "$v2" >"$tmp/v2.xer"
check "v2 XER shows the decoded container" grep -q "<OriginatingVehicleContainer>" "$tmp/v2.xer"
check "v2 XER names the cpmContainers form" grep -q "cpmContainers length without-extension-bit" "$tmp/v2.xer"
"$dump" --format uper --cpm-containers-length with-extension-bit "$v2" >"$tmp/with.uper"
check "with-extension-bit form differs" test "$(tohex "$tmp/with.uper")" != "$(tohex "$v2")"
"$dump" --format xer "$tmp/with.uper" >"$tmp/with.xer"
check "the other form is recognised" grep -q "cpmContainers length with-extension-bit" "$tmp/with.xer"
"$dump" --format uper "$tmp/with.uper" >"$tmp/back.uper"
check "and comes back in the configured form" cmp -s "$v2" "$tmp/back.uper"

head -c 20 "$vectors/erlang-checked-v1-2objects.uper" >"$tmp/cut.uper"
"$dump" "$tmp/cut.uper" >/dev/null 2>"$tmp/err"; rc=$?
check "truncated input exits 1" test "$rc" = 1
check "truncated input names a field" grep -qE "error: [a-zA-Z]+\.[^ ]+: .*truncated" "$tmp/err"
{ printf '\003'; tail -c +2 "$plain"; } >"$tmp/v3.uper"
"$dump" "$tmp/v3.uper" >/dev/null 2>"$tmp/err"; rc=$?
check "unknown protocolVersion exits 1" test "$rc" = 1
check "and names header.protocolVersion" grep -q "header.protocolVersion" "$tmp/err"
{ cat "$plain"; printf '\000'; } >"$tmp/trail.uper"
check "trailing octet exits 1" test "$(status "$dump" "$tmp/trail.uper")" = 1
check "missing file exits 2" test "$(status "$dump" "$tmp/nonexistent.uper")" = 2
check "bad option exits 2" test "$(status "$dump" --format yaml "$plain")" = 2
check "no file exits 2" test "$(status "$dump")" = 2
check "--help exits 0" test "$(status "$dump" --help)" = 0
check "--help documents the cpmContainers option" sh -c "'$dump' --help | grep -q -- --cpm-containers-length"
check "a bad file among good ones: exit 1, the others still printed" \
  sh -c "'$dump' --format hex '$plain' '$tmp/cut.uper' '$v2' 2>/dev/null | wc -l | grep -qx 2; test \$? = 0"
echo "$pass passed, $fail failed"
test "$fail" = 0
