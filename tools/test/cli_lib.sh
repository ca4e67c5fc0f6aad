# Shared by the CLI test scripts (source it): a temporary folder, and check/status/tohex.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
check() {  # check NAME COMMAND...: the command must succeed
  local name=$1; shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $name"; fi
}
status() { "$@" >/dev/null 2>&1; echo $?; }
tohex() { od -An -tx1 -v "$1" | tr -d ' \n'; }
