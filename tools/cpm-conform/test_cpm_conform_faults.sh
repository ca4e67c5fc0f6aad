#!/usr/bin/env bash
# cpm-conform given bad captures and outputs, as a stranger might: every one answered with exit
# status 2 and one line on stderr naming the file (no abort, no hang, no core dump); a closed pipe
# on stdout ends it quietly with exit status 2.
# Usage: test_cpm_conform_faults.sh CPM_CONFORM CPM_BENCH_CAPTURE
set -u
conform=$1 bench=$2
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

"$bench" 2 4 10 "$tmp/ten.pcap"
mkdir "$tmp/dir"
mkfifo "$tmp/fifo"

# Captures.
fault "a directory" "$tmp/dir" "$conform" "$tmp/dir"
fault "a directory after a good capture" "$tmp/dir" "$conform" "$tmp/ten.pcap" "$tmp/dir"
# Unreadable even for root (the tests run as root, for whom chmod 000 changes nothing): open(2)
# of /proc/self/mem succeeds, read(2) at offset 0 fails with EIO (address 0 is never mapped).
fault "an unreadable file" "/proc/self/mem" "$conform" /proc/self/mem
fault "a nonexistent file" "$tmp/nonexistent.pcap: cannot open" "$conform" "$tmp/nonexistent.pcap"
# A FIFO that nobody writes to: refused after a few seconds, not waited on forever.
fault "a FIFO with no writer" "$tmp/fifo" "$conform" "$tmp/fifo"
fault "an endless device" "/dev/zero" "$conform" /dev/zero
"$conform" "$tmp/ten.pcap" >"$tmp/ten.txt"
cat "$tmp/ten.pcap" >"$tmp/fifo" &
timeout 20 "$conform" "$tmp/fifo" >"$tmp/fifo.txt" 2>"$tmp/err"
check "a fed FIFO: exit 0" test $? = 0
check "a fed FIFO: the same verdicts" test "$(grep -c ' PASS ' "$tmp/fifo.txt")" = "$(grep -c ' PASS ' "$tmp/ten.txt")"
kill $! 2>/dev/null; wait $! 2>/dev/null

# Standard output: full, limited in size, a closed pipe; the report and the catalogue (--list).
fault_out=/dev/full
fault "stdout /dev/full, text report" "standard output: No space left on device" "$conform" "$tmp/ten.pcap"
fault "stdout /dev/full, json report" "standard output: No space left on device" "$conform" --format json "$tmp/ten.pcap"
for f in text json markdown; do
  fault "stdout /dev/full, --list --format $f" "standard output: No space left on device" "$conform" --list --format "$f"
done
fault_out=$tmp/limited.out
fault "stdout a file that may not grow" "standard output: File too large" "${limit_fsize[@]}" "$conform" "$tmp/ten.pcap"
fault_out=/dev/null
rc=$(closed_pipe "$tmp/pipe.err" "$conform" "$tmp/ten.pcap")
quiet_stop "stdout a closed pipe, report" "$rc" "$tmp/pipe.err"
rc=$(closed_pipe "$tmp/pipe.err" "$conform" --list)
quiet_stop "stdout a closed pipe, --list" "$rc" "$tmp/pipe.err"
timeout 60 "$conform" --list --format markdown 2>"$tmp/pipe.err" | head -1 >/dev/null
rc=${PIPESTATUS[0]}
check "--list | head -1: no message" test ! -s "$tmp/pipe.err"
check "--list | head -1: exit 0 (all written before head left) or 2" test "$rc" = 0 -o "$rc" = 2

echo "$pass passed, $fail failed"
test "$fail" = 0
