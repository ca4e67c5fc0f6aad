#!/usr/bin/env bash
# cpm-craft given bad inputs and outputs, as a stranger might: every one answered with exit status
# 2 and one line on stderr naming the file (no abort, no hang, no core dump), no partial or
# temporary output file left, an existing output untouched and a device never replaced; a closed
# pipe on stdout ends it quietly with exit status 2.
# Usage: test_cpm_craft_faults.sh CPM_CRAFT CPM_DUMP INTEROP_DIR
set -u
craft=$1 dump=$2 vectors=$3
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

good=$vectors/erlang-checked-v1-2objects.uper  # encodes without a warning
"$dump" --format jer "$good" >"$tmp/one.jer"
"$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/one.pcap"
mkdir "$tmp/dir" "$tmp/out"
mkfifo "$tmp/fifo"

# Inputs.
fault "input a directory" "$tmp/dir: is a directory" "$craft" --from jer "$tmp/dir" --format uper
fault "input a directory, physical" "$tmp/dir: is a directory" "$craft" --from physical "$tmp/dir" --format hex
# Unreadable even for root (the tests run as root, for whom chmod 000 changes nothing): open(2)
# of /proc/self/mem succeeds, read(2) at offset 0 fails with EIO (address 0 is never mapped).
fault "input unreadable" "/proc/self/mem: read error" "$craft" --from jer /proc/self/mem --format uper
fault "input nonexistent" "$tmp/nonexistent.jer: cannot open" "$craft" --from jer "$tmp/nonexistent.jer" --format uper
# A FIFO that nobody writes to: refused after a few seconds, not waited on forever.
fault "input a FIFO with no writer" "$tmp/fifo" "$craft" --from jer "$tmp/fifo" --format uper
cat "$tmp/one.jer" >"$tmp/fifo" &
timeout 20 "$craft" --from jer "$tmp/fifo" --format uper >"$tmp/fifo.uper" 2>"$tmp/err"
check "input a fed FIFO: exit 0" test $? = 0
check "input a fed FIFO: the message" cmp -s "$good" "$tmp/fifo.uper"
kill $! 2>/dev/null; wait $! 2>/dev/null

# --output: a directory, a missing folder, a device that is full, a file that may not grow, a
# FIFO nobody reads. /dev/full is reached through a link in $tmp, so that a tool that renames
# over its --output replaces the link, not /dev/full.
ln -s /dev/full "$tmp/out/full"
fault "--output a directory" "$tmp/dir: is a directory" "$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/dir"
check "--output a directory: nothing left beside it" no_temporaries "$tmp"
fault "--output in a missing folder" "$tmp/nodir/x.pcap" "$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/nodir/x.pcap"
check "--output in a missing folder: not created" test ! -e "$tmp/nodir"
fault "--output /dev/full" "$tmp/out/full: write error: No space left on device" \
  "$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/out/full"
check "--output /dev/full: the link still points to it" test "$(readlink "$tmp/out/full")" = /dev/full
check "--output /dev/full: still the device" test -c /dev/full
check "--output /dev/full: no temporary file left" no_temporaries "$tmp/out"
printf 'keep me\n' >"$tmp/out/existing.pcap"
fault "--output a file that may not grow" "$tmp/out/existing.pcap: write error: File too large" \
  "${limit_fsize[@]}" "$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/out/existing.pcap"
check "--output a file that may not grow: no temporary file left" no_temporaries "$tmp/out"
check "--output a file that may not grow: the existing file untouched" test "$(cat "$tmp/out/existing.pcap")" = "keep me"
fault "--output a FIFO with no reader" "$tmp/fifo" "$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/fifo"
check "--output a FIFO with no reader: still a FIFO" test -p "$tmp/fifo"
timeout 20 cat "$tmp/fifo" >"$tmp/from-fifo.pcap" &
timeout 20 "$craft" --from jer "$tmp/one.jer" --format pcap --output "$tmp/fifo" 2>"$tmp/err"
check "--output a FIFO with a reader: exit 0" test $? = 0
wait $!
check "--output a FIFO with a reader: it gets the capture" cmp -s "$tmp/one.pcap" "$tmp/from-fifo.pcap"
check "--output a FIFO with a reader: still a FIFO" test -p "$tmp/fifo"

# Standard output.
fault_out=/dev/full
fault "stdout /dev/full, hex" "standard output: No space left on device" "$craft" --from jer "$tmp/one.jer" --format hex
fault "stdout /dev/full, pcap" "standard output: No space left on device" "$craft" --from jer "$tmp/one.jer" --format pcap
fault_out=/dev/null
rc=$(closed_pipe "$tmp/pipe.err" "$craft" --from jer "$tmp/one.jer" --format hex)
quiet_stop "stdout a closed pipe" "$rc" "$tmp/pipe.err"

echo "$pass passed, $fail failed"
test "$fail" = 0
