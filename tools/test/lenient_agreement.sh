#!/usr/bin/env bash
# cpm-dump --lenient against Wireshark (issue 12): CPMs of a faulty sender (values, sizes and
# ENUMERATED indexes outside their constraints where the bits hold them, cpm-random-corpus
# --violations) in a capture of bare CPMs (LINKTYPE_USER0); every such CPM must make cpm-dump
# exit 1 and list violations, and the values it prints leniently must be tshark's for every field
# tshark shows (tshark_agree.py). v1: tshark 4.0; v2: tshark 4.4, which reads CDD 4.x.
# Usage: lenient_agreement.sh TSHARK VERSION CPM_DUMP RANDOM_CORPUS WORK_DIR   (77: tshark missing)
set -euo pipefail
tshark=$1 version=$2 dump=$3 corpus=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -x "$tshark" ]; then
  echo "lenient agreement: $tshark not found; skipped (scripts/setup-tshark44.sh installs tshark 4.4 for v2)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/cpms"
cdd=(); [ "$version" = 2 ] && cdd=(--cdd 2.4.1)
# v1 has three non-extensible ENUMERATED types with codes beyond their root (DriveDirection,
# YawRateConfidence, VehicleLengthConfidenceIndication): at 0.1 such indexes come up, and the
# check below requires one. The CPM v2 types of CDD 4.x have none (their VRU sub-profiles are
# INTEGERs there).
rate=0.03 want_enumerated=0; [ "$version" = 1 ] && rate=0.1 want_enumerated=1
"$corpus" --version "$version" "${cdd[@]}" --count 80 --seed 21 --violations "$rate" --no-extension-values \
  --cpm-message-id --out "$work/all" >/dev/null
# tshark 4.4 misreads a PolygonalShape's vertex count in any CPM (wireshark_flaws.py): leave those out.
kept=0
for f in "$work"/all/*.uper; do
  "$dump" --lenient "${cdd[@]}" "$f" >"$work/one.json" 2>/dev/null || true
  if ! grep -q '"polygon' "$work/one.json"; then
    cp "$f" "$work/cpms/"
    kept=$((kept + 1))
  fi
done
[ "$kept" -ge 20 ] || { echo "lenient agreement: only $kept CPMs without polygons"; exit 1; }
# A pcap of LINKTYPE_USER0 frames, one bare CPM each.
python3 "$(dirname "$0")/user0_pcap.py" "$work/faulty.pcap" "$work"/cpms/*.uper
set +e
"$dump" "${cdd[@]}" "$work/faulty.pcap" >"$work/strict.jsonl" 2>/dev/null; strict_rc=$?
"$dump" --lenient "${cdd[@]}" "$work/faulty.pcap" >"$work/lenient.jsonl" 2>"$work/violations.txt"; rc=$?
set -e
[ "$strict_rc" = 1 ] && [ ! -s "$work/strict.jsonl" ] || { echo "lenient agreement: without --lenient, exit $strict_rc and output"; exit 1; }
[ "$rc" = 1 ] || { echo "lenient agreement: cpm-dump --lenient exited $rc, expected 1"; exit 1; }
# Every frame printed whole (no stop), each with its violations, each violation also on stderr.
python3 - "$work/lenient.jsonl" "$work/violations.txt" "$kept" "$want_enumerated" <<'PY'
import collections, json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
err = open(sys.argv[2]).read()
assert len(lines) == int(sys.argv[3]), f"{len(lines)} lines for {sys.argv[3]} CPMs"
kinds = collections.Counter()
for n, l in enumerate(lines, 1):
    v = l["cpm"].get("_violations", [])
    assert v, f"line {n}: no violation listed"
    assert "_stopped" not in l["cpm"], f"line {n}: reading stopped: {l['cpm']['_stopped']}"
    for x in v:
        assert x["path"] and isinstance(x["bit"], int) and x["rule"], x
        assert f": {x['path']}: {x['message']} " in err, f"line {n}: not on stderr: {x}"
        kinds["enumerated" if x["rule"].startswith("ENUMERATED") else "size" if x["rule"].startswith("SIZE") else "value"] += 1
print("lenient agreement: %d CPMs, violations: %s" % (len(lines), dict(kinds)))
assert kinds["enumerated"] >= int(sys.argv[4]), "no ENUMERATED index beyond its root came up"
PY
python3 "$here/tshark_agree.py" --tshark "$tshark" --pcap "$work/faulty.pcap" --jer "$work/lenient.jsonl" --min-fields 1000
