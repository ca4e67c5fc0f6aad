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

# The fault tests (test_*_faults.sh): a tool given a bad input or output must answer within 20 s
# with exit status 2 and one line on stderr that names the culprit; never an abort, a core dump,
# a hang, an uncaught exception or a path of the build.
ulimit -c 0  # a tool that aborts anyway leaves no core file behind
src_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
fault_out=/dev/null  # where the command's stdout goes (/dev/full for the write-error cases)
fault_info='^$'      # stderr lines that are not errors (cpm-reference's summary line)
fault_err() {  # the stderr lines of the last fault run, without the fault_info ones
  grep -Ev "$fault_info" "$tmp/fault.err"
}
fault() {  # fault NAME WORD COMMAND...: exit status 2, one error line on stderr containing WORD
  local name=$1 word=$2 rc errs; shift 2
  # stderr through a pipe: a file size limit (ulimit -f) on the command must not hit its messages.
  timeout 20 "$@" </dev/null 2>&1 >"$fault_out" | cat >"$tmp/fault.err"
  rc=${PIPESTATUS[0]}
  errs=$(fault_err)
  if [ "$rc" = 2 ] && [ "$(fault_err | wc -l)" = 1 ] && [[ $errs == *"$word"* ]] &&
     [[ $errs != *"$src_root/"* ]] && [[ $errs != *"what()"* ]]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $name: exit $rc (want 2 and one error line naming \"$word\"); stderr: $(head -c 400 "$tmp/fault.err")"
  fi
}
limit_fsize=(bash -c 'ulimit -f 0; exec "$@"' limit_fsize)  # "${limit_fsize[@]}" COMMAND...: no file may grow
closed_pipe() {  # closed_pipe STDERR-FILE COMMAND...: run with stdout a pipe whose reader has gone; prints the exit status
  # Python's subprocess gives the child SIGPIPE's default disposition, as a shell does; a death
  # by a signal is printed as the shell would (128 + signal).
  python3 -c '
import os, subprocess, sys
r, w = os.pipe()
os.close(r)
try:
    p = subprocess.run(sys.argv[2:], stdin=subprocess.DEVNULL, stdout=w, stderr=open(sys.argv[1], "wb"), timeout=60)
    print(p.returncode if p.returncode >= 0 else 128 - p.returncode)
except subprocess.TimeoutExpired:
    print("timeout")
' "$@"
}
quiet_stop() {  # quiet_stop NAME STATUS STDERR-FILE: a closed pipe: exit status 2, no error message
  local name=$1 rc=$2 f=$3
  if [ "$rc" = 2 ] && [ -z "$(grep -Ev "$fault_info" "$f")" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $name: exit $rc (want 2, quietly); stderr: $(head -c 400 "$f")"
  fi
}
no_temporaries() {  # no_temporaries DIR: no temporary (.tmp-XXXXXX) file of an atomic output is left
  test -z "$(find "$1" -maxdepth 1 -name '*.tmp-*' -print -quit)"
}
