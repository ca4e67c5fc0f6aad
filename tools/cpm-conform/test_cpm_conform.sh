#!/usr/bin/env bash
# cpm-conform as a user runs it, on captures made with cpm-dump / cpm-craft from CPMs that other
# encoders wrote (../shared/interop) and from the fuzz corpus' malformed captures.
# Usage: test_cpm_conform.sh CPM_CONFORM CPM_CRAFT CPM_DUMP INTEROP_DIR CAPTURE_CORPUS_DIR DOCS_CONFORMANCE_MD
set -u
conform=$1 craft=$2 dump=$3 vectors=$4 corpus=$5 doc=$6
# shellcheck source=../test/cli_lib.sh
. "$(dirname "$0")/../test/cli_lib.sh"

t0=1767225600  # 2026-01-01T00:00:00Z
# capture OUT VECTOR TIME...: the vector's CPM (re-encoded byte-identically from its JER) at each
# capture time, as Ethernet + GeoNetworking SHB + BTP-B frames.
capture() {
  local out=$1 vec=$2 jer
  shift 2
  jer=$("$dump" --format jer "$vec")
  for t in "$@"; do printf '{"time":%s,"cpm":%s}\n' "$t" "$jer"; done >"$tmp/lines.jsonl"
  "$craft" --from jer --format pcap --output "$out" "$tmp/lines.jsonl" 2>/dev/null
}
v2=$vectors/erlang-checked-v2-3containers.uper
v1=$vectors/erlang-checked-v1-2objects.uper

# A full CPM every 1 s: exit 0, no FAIL (other encoders' bytes, both versions).
for vec in "$v2" "$v1"; do
  n=$(basename "$vec" .uper)
  capture "$tmp/full.pcap" "$vec" $t0 $((t0 + 1)) $((t0 + 2)) $((t0 + 3)) $((t0 + 4))
  "$conform" "$tmp/full.pcap" >"$tmp/full.txt"
  check "$n every 1 s: exit 0" test $? = 0
  check "$n every 1 s: no FAIL" test "$(grep -c ' FAIL ' "$tmp/full.txt")" = 0
  check "$n every 1 s: the per-station summary" grep -q "5 generation events" "$tmp/full.txt"
done
cmp -s "$("$dump" --format uper "$v2" >"$tmp/re.uper"; echo "$tmp/re.uper")" "$v2"
check "the capture carries the other encoder's bytes" test $? = 0

# A 2.5 s silence: FAIL, exit 1 (no T_GenCpm allows more than 2 s).
capture "$tmp/silence.pcap" "$v2" $t0 $((t0 + 1)) $((t0 + 2)) $((t0 + 4)).5 $((t0 + 5)).5
check "2.5 s silence: exit 1" test "$(status "$conform" "$tmp/silence.pcap")" = 1
"$conform" "$tmp/silence.pcap" >"$tmp/silence.txt"
check "2.5 s silence: CPM2-TIM-002 FAIL" grep -q "CPM2-TIM-002 *FAIL .*2500 ms" "$tmp/silence.txt"
check "--lossy: the silence is INCONC, exit 0" test "$(status "$conform" --lossy "$tmp/silence.pcap")" = 0
# Two CPMs 40 ms apart: the vector's fixed generationDeltaTime is on no clock, so capture time is
# all there is, and DCC can bunch frames: WARN, exit 0. With generationDeltaTime on the
# TimestampIts clock (TAI ms since 2004 mod 65536) 40 ms apart: FAIL, exit 1, --lossy too.
capture "$tmp/close.pcap" "$v1" $t0 $((t0 + 1)) $((t0 + 1)).04 $((t0 + 2))
check "40 ms apart in capture time: exit 0" test "$(status "$conform" "$tmp/close.pcap")" = 0
"$conform" "$tmp/close.pcap" >"$tmp/close.txt"
check "40 ms apart in capture time: CPM1-TIM-001 WARN naming DCC" grep -q "CPM1-TIM-001 *WARN .*40.0 ms.*DCC" "$tmp/close.txt"
jer=$("$dump" --format jer "$v1")
for t in 0 1000 1040 2000; do
  gdt=$(( ((t0 - 1072915200 + 5) * 1000 + t) % 65536 ))
  printf '{"time":%s,"cpm":%s}\n' "$((t0 + t / 1000)).$(printf %03d $((t % 1000)))" "${jer/\"generationDeltaTime\":12345/\"generationDeltaTime\":$gdt}"
done >"$tmp/close.jsonl"
"$craft" --from jer --format pcap --output "$tmp/close2.pcap" "$tmp/close.jsonl"
check "generated 40 ms apart: exit 1" test "$(status "$conform" "$tmp/close2.pcap")" = 1
"$conform" "$tmp/close2.pcap" >"$tmp/close2.txt"
check "generated 40 ms apart: CPM1-TIM-001 FAIL" grep -q "CPM1-TIM-001 *FAIL .*generated 40 ms after" "$tmp/close2.txt"
check "--lossy does not excuse it" test "$(status "$conform" --lossy "$tmp/close2.pcap")" = 1

# A perceived object container listing more objects than numberOfPerceivedObjects.
"$dump" --format jer "$v2" | sed 's/"numberOfPerceivedObjects":2/"numberOfPerceivedObjects":1/' >"$tmp/n.jer"
grep -q '"numberOfPerceivedObjects":1' "$tmp/n.jer"
check "crafted: numberOfPerceivedObjects 1 of 2" test $? = 0
{
  printf '{"time":%s,"cpm":%s}\n' $t0 "$("$dump" --format jer "$v2")"
  printf '{"time":%s,"cpm":%s}\n' $((t0 + 1)) "$(cat "$tmp/n.jer")"
} >"$tmp/n.jsonl"
"$craft" --from jer --format pcap --output "$tmp/n.pcap" "$tmp/n.jsonl" 2>/dev/null
check "too few numberOfPerceivedObjects: exit 1" test "$(status "$conform" "$tmp/n.pcap")" = 1
"$conform" --format json "$tmp/n.pcap" >"$tmp/n.json"
python3 - "$tmp/n.json" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
assert set(j) == {"capture", "stations", "verdicts"}, j.keys()
assert j["stations"][0]["station"] == 4294967295 and j["stations"][0]["version"] == 2
v = {x["id"]: x for x in j["verdicts"]}
assert all(set(x) == {"id", "clause", "station", "verdict", "count", "first_frame", "evidence"} for x in j["verdicts"])
f = v["CPM2-FMT-006"]
assert f["verdict"] == "FAIL" and f["first_frame"] == 2 and f["count"] == 1, f
assert "numberOfPerceivedObjects 1" in f["evidence"], f
assert v["CPM2-TIM-001"]["verdict"] == "PASS"
EOF
check "json: the FAIL with its frame and evidence" test $? = 0

# CPM v2 in CDD 4.x (vanetza, Artery, Wireshark >= 4.4): a station at 10 Hz whose first object is a
# 4.x pedestrian (it decodes only in 4.x), sensor information every 1 s; crafted with --cdd 2.4.1.
# mk_cdd OUT CLASS...: 50 lines, 100 ms apart; the first object's pedestrian SUBPROFILE:CONFIDENCE
# per line, the CLASSes in turn.
mk_cdd() {
  local out=$1 jer
  shift
  jer=$("$dump" --format jer "$v2")
  python3 - "$t0" "$jer" "$@" >"$out" <<'PY'
import json, sys
t0, jer, classes = int(sys.argv[1]), json.loads(sys.argv[2]), sys.argv[3:]
for k in range(50):
    m = json.loads(json.dumps(jer))
    t = t0 + k / 10
    m["payload"]["managementContainer"]["referenceTime"] = round((t - 1072915200 + 5) * 1000)
    cs = [c for c in m["payload"]["cpmContainers"] if c["containerId"] != 3 or k % 10 == 0]
    for c in cs:
        if c["containerId"] == 5:
            sub, conf = classes[k % len(classes)].split(":")
            c["containerData"]["perceivedObjects"][0]["classification"] = [
                {"objectClass": {"vruSubClass": {"pedestrian": int(sub) if sub.isdigit() else sub}}, "confidence": int(conf)}]
    m["payload"]["cpmContainers"] = cs
    print(json.dumps({"time": t, "cpm": m}))
PY
}
mk_cdd "$tmp/cdd4.jsonl" 1:100
"$craft" --cdd 2.4.1 --from jer --format pcap --output "$tmp/cdd4.pcap" "$tmp/cdd4.jsonl"
check "crafted: a CDD 4.x station at 10 Hz" test $? = 0
check "the 4.x capture's CPMs decode only in 4.x" test "$("$dump" --format jer "$tmp/cdd4.pcap" | grep -c '"cdd":"4.x"')" = 50
"$conform" "$tmp/cdd4.pcap" >"$tmp/cdd4.txt"
check "CDD 4.x station at 10 Hz: exit 0" test $? = 0
check "CDD 4.x station: the summary says 4.x" grep -q "; CDD 4.x$" "$tmp/cdd4.txt"
check "CDD 4.x station: CPM2-FMT-012 PASS" grep -q "CPM2-FMT-012 *PASS" "$tmp/cdd4.txt"
check "CDD 4.x station: TIM-001/002 PASS" test "$(grep -c 'CPM2-TIM-00[12] *PASS' "$tmp/cdd4.txt")" = 2
"$conform" --format json "$tmp/cdd4.pcap" | python3 -c "import json,sys; s=json.load(sys.stdin)['stations'][0]; assert s['cdd']=='4.x' and s['cdd_ambiguous']==0, s"
check "CDD 4.x station: json cdd" test $? = 0
check "--cdd 2.1.1 on the 4.x capture: exit 1 (it does not decode in 3.1)" test "$(status "$conform" --cdd 2.1.1 "$tmp/cdd4.pcap")" = 1
check "--cdd 2.4.1 on it: exit 0" test "$(status "$conform" --cdd 2.4.1 "$tmp/cdd4.pcap")" = 0
check "bad --cdd: exit 2" test "$(status "$conform" --cdd 3.1 "$tmp/cdd4.pcap")" = 2
# A 3.1 road-worker (confidence 60: CDD 4.x reads 120) in every other message: the station mixes dialects.
mk_cdd "$tmp/mixed.jsonl" 1:100 road-worker:60
"$craft" --from jer --format pcap --output "$tmp/mixed.pcap" "$tmp/mixed.jsonl"
check "crafted: 4.x and 3.1 messages" test $? = 0
"$conform" "$tmp/mixed.pcap" >"$tmp/mixed.txt"
check "mixed dialects: exit 1" test $? = 1
check "mixed dialects: CPM2-FMT-012 FAIL naming both frames" grep -q "CPM2-FMT-012 *FAIL *frame 2: decodes only in CDD 3.1, but frame 1 decodes only in CDD 4.x" "$tmp/mixed.txt"
check "mixed dialects: the summary says so" grep -q "; CDD mixed$" "$tmp/mixed.txt"

# --only, --version
"$conform" --only 'CPM2-TIM-*' --format json "$tmp/silence.pcap" >"$tmp/only.json"
python3 -c "import json,sys; ids=[v['id'] for v in json.load(open(sys.argv[1]))['verdicts']]; assert ids and all(i.startswith('CPM2-TIM-') for i in ids), ids" "$tmp/only.json"
check "--only selects test purposes" test $? = 0
check "--only that matches nothing: exit 2" test "$(status "$conform" --only 'XYZ-*' "$tmp/full.pcap")" = 2
"$conform" --version 1 "$tmp/full.pcap" >"$tmp/forced.txt"
check "--version 1 on v1 CPMs: judged as v1" grep -q "(CPM v1)" "$tmp/forced.txt"
capture "$tmp/v2.pcap" "$v2" $t0 $((t0 + 1))
check "--version 1 on v2 CPMs: FAIL (they do not decode as v1)" test "$(status "$conform" --version 1 "$tmp/v2.pcap")" = 1

# Interop quirk: messageID 255 (a commercial v1 encoder) is a finding, not a crash or a FAIL.
q=$vectors/vanetza_cpm_v1_one_object.uper
capture "$tmp/q.pcap" "$q" $t0 $((t0 + 1))
"$conform" --only 'CPM1-FMT-001' "$tmp/q.pcap" >"$tmp/q.txt"
check "messageID 255: WARN naming it" grep -q "CPM1-FMT-001 *WARN .*messageID 255" "$tmp/q.txt"

# Several captures are judged as one, frames numbered across them.
capture "$tmp/a.pcap" "$v2" $t0 $((t0 + 1))
capture "$tmp/b.pcap" "$v2" $((t0 + 2)) $((t0 + 3))
"$conform" "$tmp/a.pcap" "$tmp/b.pcap" >"$tmp/ab.txt"
check "two captures: one station, 4 events, frames 1..4" grep -q "4 generation events (0 segmented), frames 1..4" "$tmp/ab.txt"
check "standard input" test "$("$conform" - <"$tmp/a.pcap" | grep -c 'station 4294967295')" = 1

# Usage and I/O errors: exit 2, nothing judged.
check "--help: exit 0" test "$(status "$conform" --help)" = 0
check "no capture: exit 2" test "$(status "$conform")" = 2
check "missing file: exit 2" test "$(status "$conform" "$tmp/none.pcap")" = 2
check "not a capture: exit 2" test "$(status "$conform" "$v2")" = 2
check "bad --format: exit 2" test "$(status "$conform" --format xml "$tmp/a.pcap")" = 2
"$conform" "$tmp/none.pcap" >"$tmp/none.out" 2>"$tmp/none.err"
check "missing file: message names it, nothing on stdout" test -s "$tmp/none.err" -a ! -s "$tmp/none.out"

# A damaged capture: judged up to the damage, the damage noted.
head -c $(($(wc -c <"$tmp/full.pcap") - 7)) "$tmp/full.pcap" >"$tmp/cut.pcap"
"$conform" "$tmp/cut.pcap" >"$tmp/cut.txt"
check "truncated capture: exit 0 (no FAIL in what was read)" test $? = 0
check "truncated capture: noted" grep -q "note: .*truncated" "$tmp/cut.txt"

# Malformed captures (the fuzz corpus: truncated, bit-flipped, out-of-range CPMs): verdicts, no crash.
for f in "$corpus"/*; do
  rc=$(status "$conform" "$f")
  case $rc in 0 | 1 | 2) pass=$((pass + 1)) ;; *) fail=$((fail + 1)); echo "FAIL: $(basename "$f"): exit $rc" ;; esac
done

# The catalogue: --list in three formats; docs/conformance.md is its markdown.
check "--list text" test "$("$conform" --list | grep -c '^CPM[12]-')" -ge 50
"$conform" --list --format json | python3 -c "import json,sys; l=json.load(sys.stdin); assert len(l) >= 50 and all({'id','clause','requirement','observation','verdicts'} <= set(x) for x in l)"
check "--list json" test $? = 0
"$conform" --list --format markdown >"$tmp/c.md"
check "docs/conformance.md is --list --format markdown" cmp -s "$tmp/c.md" "$doc"

echo "cpm-conform CLI: $pass passed, $fail failed"
[ "$fail" = 0 ]
