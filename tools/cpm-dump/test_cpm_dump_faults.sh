#!/usr/bin/env bash
# cpm-dump given bad inputs and outputs, as a stranger might: every one answered with exit status
# 2 and one line on stderr naming the file (no abort, no hang, no core dump); a closed pipe on
# stdout (cpm-dump ... | head) ends it quietly with exit status 2.
# Usage: test_cpm_dump_faults.sh CPM_DUMP CPM_BENCH_CAPTURE INTEROP_DIR
set -u
dump=$1 bench=$2 vectors=$3
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

good=$vectors/erlang-checked-v1-2objects.uper  # decodes without a warning
"$bench" 1 8 10000 "$tmp/10k.pcap"
"$bench" 2 4 10 "$tmp/ten.pcap"
mkdir "$tmp/dir"
mkfifo "$tmp/fifo"

# Inputs.
fault "a directory" "$tmp/dir: is a directory" "$dump" "$tmp/dir"
fault "a directory as a capture-looking name" "$tmp/dir" "$dump" --format jer "$tmp/dir"
# Unreadable even for root (the tests run as root, for whom chmod 000 changes nothing): open(2)
# of /proc/self/mem succeeds, read(2) at offset 0 fails with EIO (address 0 is never mapped).
fault "an unreadable file" "/proc/self/mem: read error" "$dump" /proc/self/mem
fault "a nonexistent file" "$tmp/nonexistent.uper: cannot open" "$dump" "$tmp/nonexistent.uper"
# A FIFO that nobody writes to: refused after a few seconds, not waited on forever.
fault "a FIFO with no writer" "$tmp/fifo" "$dump" "$tmp/fifo"
fault "an endless device" "/dev/zero: larger than" "$dump" /dev/zero
"$dump" --format hex "$good" "$tmp/dir" "$vectors/tshark-checked-v2-vehicle.uper" >"$tmp/two.hex" 2>/dev/null
check "a directory among good files: exit 2" test $? = 2
check "and the good files still printed" test "$(wc -l <"$tmp/two.hex")" = 2

# A FIFO that a writer feeds reads like a pipe (a bare message, and a capture).
"$dump" --format hex "$good" >"$tmp/good.hex"
cat "$good" >"$tmp/fifo" &
timeout 20 "$dump" --format hex "$tmp/fifo" >"$tmp/fifo.hex" 2>"$tmp/err"
check "a fed FIFO: exit 0" test $? = 0
check "a fed FIFO: the message" cmp -s "$tmp/good.hex" "$tmp/fifo.hex"
kill $! 2>/dev/null; wait $! 2>/dev/null
"$dump" --format jer "$tmp/ten.pcap" >"$tmp/ten.jsonl"
cat "$tmp/ten.pcap" >"$tmp/fifo" &
timeout 20 "$dump" --format jer "$tmp/fifo" >"$tmp/fifo.jsonl" 2>"$tmp/err"
check "a fed FIFO with a capture: exit 0" test $? = 0
check "a fed FIFO with a capture: its frames" cmp -s "$tmp/ten.jsonl" "$tmp/fifo.jsonl"
kill $! 2>/dev/null; wait $! 2>/dev/null
# A writer that comes a moment after cpm-dump opened the FIFO.
{ sleep 1; cat "$tmp/ten.pcap" >"$tmp/fifo"; } &
timeout 20 "$dump" --format jer "$tmp/fifo" >"$tmp/fifo.jsonl" 2>"$tmp/err"
check "a FIFO whose writer comes late: exit 0" test $? = 0
check "a FIFO whose writer comes late: its frames" cmp -s "$tmp/ten.jsonl" "$tmp/fifo.jsonl"
kill $! 2>/dev/null; wait $! 2>/dev/null

# Outputs: stdout full, or limited in size: the error at the write or the final flush.
fault_out=/dev/full
fault "stdout /dev/full, text" "standard output: No space left on device" "$dump" --format text "$good"
fault "stdout /dev/full, jer of a capture" "standard output: No space left on device" "$dump" --format jer "$tmp/10k.pcap"
fault "stdout /dev/full, uper" "standard output: No space left on device" "$dump" --format uper "$good"
fault_out=$tmp/limited.out
fault "stdout a file that may not grow" "standard output: File too large" "${limit_fsize[@]}" "$dump" --format jer "$tmp/10k.pcap"
fault_out=/dev/null

# A closed pipe: cpm-dump big-input | head -1 stops at once, without a message.
timeout 60 "$dump" --format jer "$tmp/10k.pcap" 2>"$tmp/pipe.err" | head -1 >"$tmp/head.out"
quiet_stop "| head -1, jer" "${PIPESTATUS[0]}" "$tmp/pipe.err"
check "| head -1 got the first line" grep -q '^{"frame":1,' "$tmp/head.out"
timeout 60 "$dump" --format text "$tmp/10k.pcap" 2>"$tmp/pipe.err" | head -1 >/dev/null
quiet_stop "| head -1, text" "${PIPESTATUS[0]}" "$tmp/pipe.err"
rc=$(closed_pipe "$tmp/pipe.err" "$dump" --format hex "$good")
quiet_stop "a pipe closed before the first write" "$rc" "$tmp/pipe.err"

echo "$pass passed, $fail failed"
test "$fail" = 0
